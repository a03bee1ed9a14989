# Tests of ui/: widgets built offscreen (QT_QPA_PLATFORM=offscreen from deltapick_add_test), in Qt's
# test mode, against the deltapick::ui library (never the executable).
deltapick_add_test(NAME test_robot_view SOURCES test_robot_view.cpp gui_test_util.h
                   LIBS deltapick::ui LABELS gui)
deltapick_add_test(NAME test_explorer SOURCES test_explorer.cpp gui_test_util.h
                   LIBS deltapick::ui LABELS gui)
deltapick_add_test(NAME test_main_window SOURCES test_main_window.cpp gui_test_util.h
                   LIBS deltapick::ui LABELS gui)

# The executable's command line, end to end: --version answers without a display, --screenshot writes
# a PNG, a missing --config file is reported and the defaults are used.
add_test(NAME app_version COMMAND deltapick --version)
set_tests_properties(app_version PROPERTIES LABELS "gui" TIMEOUT 30
  PASS_REGULAR_EXPRESSION "deltapick ${PROJECT_VERSION}"
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
add_test(NAME app_screenshot
  COMMAND ${CMAKE_COMMAND} -DAPP=$<TARGET_FILE:deltapick> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/app_screenshot.png
          -DPAGE=explorer -P ${CMAKE_CURRENT_SOURCE_DIR}/check_screenshot.cmake)
set_tests_properties(app_screenshot PROPERTIES LABELS "gui" TIMEOUT 60
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
add_test(NAME app_missing_config
  COMMAND deltapick --config ${CMAKE_CURRENT_BINARY_DIR}/does-not-exist.json --page explorer
          --screenshot ${CMAKE_CURRENT_BINARY_DIR}/app_missing_config.png)
set_tests_properties(app_missing_config PROPERTIES LABELS "gui" TIMEOUT 60
  PASS_REGULAR_EXPRESSION "does-not-exist.json does not exist"
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
add_test(NAME app_bad_page COMMAND deltapick --page nowhere --screenshot ${CMAKE_CURRENT_BINARY_DIR}/never.png)
set_tests_properties(app_bad_page PROPERTIES LABELS "gui" TIMEOUT 30
  PASS_REGULAR_EXPRESSION "--page nowhere: expected cell, manual, plots, alarms or explorer"
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

# The cell page: state → buttons and the e-stop keys, the readouts and the camera view without devices.
deltapick_add_test(NAME test_cell_controls SOURCES test_cell_controls.cpp gui_test_util.h
                   LIBS deltapick::ui LABELS gui TIMEOUT 30)
deltapick_add_test(NAME test_cell_readouts SOURCES test_cell_readouts.cpp
                   LIBS deltapick::ui LABELS unit TIMEOUT 30)
deltapick_add_test(NAME test_camera_view SOURCES test_camera_view.cpp gui_test_util.h
                   LIBS deltapick::ui LABELS gui TIMEOUT 30)
# … and on a real VirtualCell, which needs the IO board's firmware (simavr).
include(${PROJECT_SOURCE_DIR}/packaging/firmware/io-board-toolchain.cmake)
if(DELTAPICK_IO_FIRMWARE_AVAILABLE)
  deltapick_add_test(NAME test_cell_page_smoke SOURCES test_cell_page_smoke.cpp gui_test_util.h
                     LIBS deltapick::ui LABELS gui TIMEOUT 60)
  add_dependencies(test_cell_page_smoke io_board_firmware)
  # libsimavr 1.6 leaks its IRQ pool on avr_terminate() (see tests/io).
  set_property(TEST test_cell_page_smoke APPEND PROPERTY ENVIRONMENT
    "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/io/lsan-simavr.supp")
  deltapick_add_test(NAME test_cell_page_hardware SOURCES test_cell_page_hardware.cpp gui_test_util.h
                     LIBS deltapick::ui LABELS gui TIMEOUT 60)
  add_dependencies(test_cell_page_hardware io_board_firmware)
  set_property(TEST test_cell_page_hardware APPEND PROPERTY ENVIRONMENT
    "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/io/lsan-simavr.supp")
  # `deltapick --screenshot` of the Cell page on the running virtual cell (docs/images/cell.png is
  # made this way). Its calibration store goes under the build tree, not the user's data directory.
  add_test(NAME app_screenshot_cell
    COMMAND ${CMAKE_COMMAND} -DAPP=$<TARGET_FILE:deltapick> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/app_screenshot_cell.png
            -DPAGE=cell -P ${CMAKE_CURRENT_SOURCE_DIR}/check_screenshot.cmake)
  set_tests_properties(app_screenshot_cell PROPERTIES LABELS "gui" TIMEOUT 90
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_DATA_HOME=${CMAKE_CURRENT_BINARY_DIR}/app-data;LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/io/lsan-simavr.supp")
endif()

# Tests of the panels in their own folders (tests/ui/<part>/CMakeLists.txt).
foreach(part jog teach plots settings alarms calibration cell_scene i18n)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
