# libFuzzer targets for DeltaPick's parsers of untrusted bytes: the IO-board protocol (both ends), the
# configuration file, the calibration store's steps, the detector parameters and (once core/teach
# exists) the teach points. Only with clang and -DDELTAPICK_FUZZ=ON, in a build directory of their own:
#   CC=clang CXX=clang++ cmake -S . -B build/fuzz -G Ninja -DDELTAPICK_FUZZ=ON -DDELTAPICK_BUILD_GUI=OFF \
#         -DDELTAPICK_TEST_AREAS=fuzz
#   cmake --build build/fuzz --target deltapick_fuzz_targets
#   packaging/fuzz/run-fuzz.sh build/fuzz 60          (or one: build/fuzz/tests/fuzz/fuzz_config CORPUS_DIR)
# packaging/ci-fuzz.sh does all of it. Seed corpora: corpus/<target>/ (valid files, compact JSON).
# Each target is also registered as a short ctest run over its seeds (label "fuzz"). docs/reliability.md.
option(DELTAPICK_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
if(NOT DELTAPICK_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "DELTAPICK_FUZZ needs clang (libFuzzer); this build uses ${CMAKE_CXX_COMPILER_ID}")
endif()

set(_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
# The parsers' own libraries get coverage instrumentation and the sanitizers too (this build directory is
# for fuzzing only), so that libFuzzer sees their branches and ASan their memory.
set(_fuzz_lib_flags -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
foreach(_lib deltapick_io deltapick_config)
  target_compile_options(${_lib} PRIVATE ${_fuzz_lib_flags})
endforeach()

# The vision parsers without the rest of the vision library (cameras, detectors, tracking): a small
# instrumented library of just the files they need.
set(_vision_dir ${PROJECT_SOURCE_DIR}/core/vision)
add_library(fuzz_vision_parsers STATIC
  ${_vision_dir}/calibration/calibration_json.cpp
  ${_vision_dir}/detector_params_io.cpp
  ${_vision_dir}/detection_types.cpp)
target_include_directories(fuzz_vision_parsers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fuzz_vision_parsers PUBLIC opencv_core Eigen3::Eigen deltapick::files Qt6::Core PRIVATE deltapick::defaults)
target_compile_options(fuzz_vision_parsers PRIVATE ${_fuzz_lib_flags})

add_custom_target(deltapick_fuzz_targets)
set(_fuzz_targets "")

# deltapick_add_fuzzer(NAME name SOURCES ... LIBS ... [MAX_LEN bytes])
function(deltapick_add_fuzzer)
  cmake_parse_arguments(ARG "" "NAME;MAX_LEN" "SOURCES;LIBS" ${ARGN})
  if(NOT ARG_MAX_LEN)
    set(ARG_MAX_LEN 4096)
  endif()
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_LIBS} deltapick::defaults)
  # Warnings are errors in the fuzz targets' own code whatever DELTAPICK_WERROR says (packaging/ci-fuzz.sh
  # turns it off for the libraries, which are only warning-free under gcc).
  target_compile_options(${ARG_NAME} PRIVATE ${_fuzz_flags} -Werror)
  target_link_options(${ARG_NAME} PRIVATE ${_fuzz_flags})
  add_dependencies(deltapick_fuzz_targets ${ARG_NAME})
  # Read by packaging/fuzz/run-fuzz.sh: one line per target, "name max_len seed-corpus-dir".
  set(_corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${ARG_NAME})
  file(APPEND ${CMAKE_BINARY_DIR}/fuzz-targets.txt "${ARG_NAME} ${ARG_MAX_LEN} ${_corpus}\n")
  # A short deterministic run from the seeds; new inputs go to the build tree, never to the seeds.
  set(_work ${CMAKE_CURRENT_BINARY_DIR}/ctest-corpus/${ARG_NAME})
  file(MAKE_DIRECTORY ${_work})
  set(_seeds "")
  if(IS_DIRECTORY ${_corpus})
    set(_seeds ${_corpus})
  endif()
  add_test(NAME ${ARG_NAME}
           COMMAND $<TARGET_FILE:${ARG_NAME}> -runs=3000 -max_len=${ARG_MAX_LEN} -seed=1 ${_work} ${_seeds})
  set_tests_properties(${ARG_NAME} PROPERTIES LABELS fuzz TIMEOUT 120)
endfunction()

file(WRITE ${CMAKE_BINARY_DIR}/fuzz-targets.txt "")

deltapick_add_fuzzer(NAME fuzz_io_protocol SOURCES fuzz_io_protocol.cpp LIBS deltapick::io MAX_LEN 512)

# The firmware's parser and state machine, compiled for the host from its own sources.
set(_fw_dir ${PROJECT_SOURCE_DIR}/packaging/firmware/io-board)
deltapick_add_fuzzer(NAME fuzz_io_firmware MAX_LEN 512 SOURCES fuzz_io_firmware.cpp
  ${_fw_dir}/fw_crc16.cpp ${_fw_dir}/fw_line_reader.cpp ${_fw_dir}/fw_line_writer.cpp
  ${_fw_dir}/io_protocol_fw.cpp ${_fw_dir}/io_board_logic.cpp)
target_include_directories(fuzz_io_firmware PRIVATE ${_fw_dir})

deltapick_add_fuzzer(NAME fuzz_config SOURCES fuzz_config.cpp LIBS deltapick::config MAX_LEN 8192)
deltapick_add_fuzzer(NAME fuzz_calibration SOURCES fuzz_calibration.cpp LIBS fuzz_vision_parsers MAX_LEN 16384)
deltapick_add_fuzzer(NAME fuzz_detector_params SOURCES fuzz_detector_params.cpp LIBS fuzz_vision_parsers MAX_LEN 4096)

# The teach-point file (core/teach/teach_file.h, when it is in the tree): its reader and types only, not
# the runner and the cell the teach library also links.
set(_teach_dir ${PROJECT_SOURCE_DIR}/core/teach)
if(EXISTS ${_teach_dir}/teach_file.h)
  add_library(fuzz_teach_parsers STATIC
    ${_teach_dir}/teach_file.cpp ${_teach_dir}/teach_types.cpp ${PROJECT_SOURCE_DIR}/core/config/json_fields.cpp)
  target_include_directories(fuzz_teach_parsers PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(fuzz_teach_parsers PUBLIC deltapick::kinematics deltapick::files Qt6::Core PRIVATE deltapick::defaults)
  target_compile_options(fuzz_teach_parsers PRIVATE ${_fuzz_lib_flags})
  deltapick_add_fuzzer(NAME fuzz_teach_file SOURCES fuzz_teach_file.cpp LIBS fuzz_teach_parsers MAX_LEN 8192)
endif()
