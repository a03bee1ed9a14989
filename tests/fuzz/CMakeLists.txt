# libFuzzer targets for the IO-board protocol parsers. Only with clang and -DDELTAPICK_FUZZ=ON, in a
# build directory of their own:
#   CC=clang CXX=clang++ cmake -S . -B build/fuzz -G Ninja -DDELTAPICK_FUZZ=ON -DDELTAPICK_BUILD_GUI=OFF
#   cmake --build build/fuzz --target fuzz_io_protocol fuzz_io_firmware
#   build/fuzz/tests/fuzz/fuzz_io_protocol -max_total_time=60
# Each target is also registered as a short ctest run (label "fuzz").
option(DELTAPICK_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
if(NOT DELTAPICK_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "DELTAPICK_FUZZ needs clang (libFuzzer); this build uses ${CMAKE_CXX_COMPILER_ID}")
endif()

set(_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)

add_executable(fuzz_io_protocol fuzz_io_protocol.cpp)
target_link_libraries(fuzz_io_protocol PRIVATE deltapick::io deltapick::defaults)
target_compile_options(fuzz_io_protocol PRIVATE ${_fuzz_flags})
target_link_options(fuzz_io_protocol PRIVATE ${_fuzz_flags})

# The firmware's parser and state machine, compiled for the host from its own sources.
set(_fw_dir ${PROJECT_SOURCE_DIR}/packaging/firmware/io-board)
add_executable(fuzz_io_firmware fuzz_io_firmware.cpp
  ${_fw_dir}/fw_crc16.cpp ${_fw_dir}/fw_line_reader.cpp ${_fw_dir}/fw_line_writer.cpp
  ${_fw_dir}/io_protocol_fw.cpp ${_fw_dir}/io_board_logic.cpp)
target_include_directories(fuzz_io_firmware PRIVATE ${_fw_dir})
target_link_libraries(fuzz_io_firmware PRIVATE deltapick::defaults)
target_compile_options(fuzz_io_firmware PRIVATE ${_fuzz_flags})
target_link_options(fuzz_io_firmware PRIVATE ${_fuzz_flags})

foreach(_target fuzz_io_protocol fuzz_io_firmware)
  add_test(NAME ${_target} COMMAND ${_target} -runs=200000 -max_len=512 -seed=1)
  set_tests_properties(${_target} PROPERTIES LABELS fuzz TIMEOUT 120)
endforeach()
