# The jog panel: its limit and command math without widgets, the panel without a cell, and the
# panel driving a real VirtualCell (which needs the IO board's firmware, simavr).
deltapick_add_test(NAME test_jog_limits SOURCES test_jog_limits.cpp LIBS deltapick::ui LABELS unit TIMEOUT 30)
deltapick_add_test(NAME test_jog_panel SOURCES test_jog_panel.cpp LIBS deltapick::ui LABELS gui TIMEOUT 30)
include(${PROJECT_SOURCE_DIR}/packaging/firmware/io-board-toolchain.cmake)
if(DELTAPICK_IO_FIRMWARE_AVAILABLE)
  deltapick_add_test(NAME test_jog_panel_on_cell SOURCES test_jog_panel_on_cell.cpp
                     LIBS deltapick::ui LABELS gui integration TIMEOUT 90)
  add_dependencies(test_jog_panel_on_cell io_board_firmware)
  # libsimavr 1.6 leaks its IRQ pool on avr_terminate() (see tests/io).
  set_property(TEST test_jog_panel_on_cell APPEND PROPERTY ENVIRONMENT
    "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/io/lsan-simavr.supp")
endif()
