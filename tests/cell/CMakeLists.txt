# Cell tests: the pick planner and the conveyor clock (pure), the cell on the virtual rig (integration).
deltapick_add_test(NAME test_pick_planner SOURCES test_pick_planner.cpp LIBS deltapick::cell LABELS unit TIMEOUT 60)
deltapick_add_test(NAME test_conveyor_clock SOURCES test_conveyor_clock.cpp LIBS deltapick::cell LABELS unit TIMEOUT 30)
include(${PROJECT_SOURCE_DIR}/packaging/firmware/io-board-toolchain.cmake)
if(TARGET deltapick_headless AND DELTAPICK_IO_FIRMWARE_AVAILABLE)
  deltapick_add_test(NAME test_cell_on_rig SOURCES test_cell_on_rig.cpp LIBS deltapick::headless LABELS integration TIMEOUT 300)
  add_dependencies(test_cell_on_rig io_board_firmware)
  # libsimavr 1.6 leaks its IRQ pool on avr_terminate() (see tests/io).
  set_property(TEST test_cell_on_rig APPEND PROPERTY ENVIRONMENT
    "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/io/lsan-simavr.supp")
endif()
if(TARGET deltapick_headless AND DELTAPICK_IO_FIRMWARE_AVAILABLE)
  # Manual operation (jog, checked moves, valve and conveyor by hand) on the virtual cell.
  deltapick_add_test(NAME test_cell_manual SOURCES test_cell_manual.cpp cell_test_util.h LIBS deltapick::headless LABELS integration TIMEOUT 120)
  add_dependencies(test_cell_manual io_board_firmware)
  set_property(TEST test_cell_manual APPEND PROPERTY ENVIRONMENT
    "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/io/lsan-simavr.supp")
endif()
if(TARGET deltapick_headless AND DELTAPICK_IO_FIRMWARE_AVAILABLE)
  deltapick_add_test(NAME test_cell_recovery SOURCES test_cell_recovery.cpp cell_test_util.h LIBS deltapick::headless LABELS integration TIMEOUT 120)
  add_dependencies(test_cell_recovery io_board_firmware)
  set_property(TEST test_cell_recovery APPEND PROPERTY ENVIRONMENT
    "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/io/lsan-simavr.supp")
endif()
if(TARGET deltapick_headless AND DELTAPICK_IO_FIRMWARE_AVAILABLE)
  # The hardware assembly (devices: hardware) on the virtual rig's pseudo-terminals.
  deltapick_add_test(NAME test_hardware_cell SOURCES test_hardware_cell.cpp cell_test_util.h LIBS deltapick::headless LABELS integration TIMEOUT 120)
  add_dependencies(test_hardware_cell io_board_firmware)
  set_property(TEST test_hardware_cell APPEND PROPERTY ENVIRONMENT
    "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/io/lsan-simavr.supp")
endif()
if(TARGET deltapick_headless)
  # The rig's machine-stall report on a real stall of this process (SIGSTOP / SIGCONT).
  deltapick_add_test(NAME test_machine_stall SOURCES test_machine_stall.cpp cell_test_util.h LIBS deltapick::headless LABELS integration TIMEOUT 240)
endif()
