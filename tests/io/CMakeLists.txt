# tests of the IO board: the desktop protocol codec and command link (core/io), the firmware's own
# logic compiled for the host (packaging/firmware/io-board), and the desktop driver against the
# real firmware running in simavr (core/rig/ioboard).

# The firmware's protocol and state logic, built from the very sources avr-gcc compiles, for the PC.
set(_fw_dir ${PROJECT_SOURCE_DIR}/packaging/firmware/io-board)
add_library(deltapick_io_firmware_host STATIC
  ${_fw_dir}/fw_crc16.cpp
  ${_fw_dir}/fw_line_reader.cpp
  ${_fw_dir}/fw_line_writer.cpp
  ${_fw_dir}/io_protocol_fw.cpp
  ${_fw_dir}/io_board_logic.cpp)
target_include_directories(deltapick_io_firmware_host PUBLIC ${_fw_dir})
target_link_libraries(deltapick_io_firmware_host PRIVATE deltapick::defaults)
set_target_properties(deltapick_io_firmware_host PROPERTIES POSITION_INDEPENDENT_CODE ON)

deltapick_add_test(NAME test_io_protocol SOURCES test_io_protocol.cpp
  LIBS deltapick::io LABELS unit TIMEOUT 30)
deltapick_add_test(NAME test_io_command_link SOURCES test_io_command_link.cpp
  LIBS deltapick::io LABELS unit TIMEOUT 30)
deltapick_add_test(NAME test_firmware_logic_host SOURCES test_firmware_logic_host.cpp
  LIBS deltapick_io_firmware_host deltapick::io LABELS unit TIMEOUT 30)

# Firmware in the loop: needs the ELF from packaging/firmware and libsimavr.
include(${PROJECT_SOURCE_DIR}/packaging/firmware/io-board-toolchain.cmake)
if(DELTAPICK_IO_FIRMWARE_AVAILABLE AND TARGET deltapick_rig_ioboard)
  foreach(_test test_io_board_sim test_io_board_sim_faults)
    deltapick_add_test(NAME ${_test} SOURCES ${_test}.cpp io_sim_fixture.h raw_board_client.h
      LIBS deltapick::io deltapick::rig_ioboard Qt6::SerialPort LABELS integration TIMEOUT 40)
    add_dependencies(${_test} io_board_firmware)
  endforeach()
  set(_sim_tests test_io_board_sim test_io_board_sim_faults)
  if(TARGET deltapick_rig_cell)
    deltapick_add_test(NAME test_io_board_cell_link SOURCES test_io_board_cell_link.cpp io_sim_fixture.h
      LIBS deltapick::io deltapick::rig_ioboard deltapick::rig_cell LABELS integration TIMEOUT 40)
    add_dependencies(test_io_board_cell_link io_board_firmware)
    list(APPEND _sim_tests test_io_board_cell_link)
  endif()
  # libsimavr 1.6 leaks its IRQ pool on avr_terminate(); keep the asan preset's leak check for our code.
  set_property(TEST ${_sim_tests} APPEND PROPERTY ENVIRONMENT
    "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan-simavr.supp")
else()
  message(STATUS "IO board: firmware-in-the-loop tests skipped (no AVR toolchain or libsimavr)")
endif()
