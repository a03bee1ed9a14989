# The teach panel: editing with undo / redo and the teach file (no devices), and on a real VirtualCell
# record, go to, run and stop a program (needs the IO board's firmware).
deltapick_add_test(NAME test_teach_panel SOURCES test_teach_panel.cpp LIBS deltapick::ui LABELS gui TIMEOUT 30)
include(${PROJECT_SOURCE_DIR}/packaging/firmware/io-board-toolchain.cmake)
if(DELTAPICK_IO_FIRMWARE_AVAILABLE)
  deltapick_add_test(NAME test_teach_on_cell SOURCES test_teach_on_cell.cpp LIBS deltapick::ui LABELS gui TIMEOUT 90)
  add_dependencies(test_teach_on_cell io_board_firmware)
  # libsimavr 1.6 leaks its IRQ pool on avr_terminate() (see tests/io).
  set_property(TEST test_teach_on_cell APPEND PROPERTY ENVIRONMENT
    "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/io/lsan-simavr.supp")
endif()
