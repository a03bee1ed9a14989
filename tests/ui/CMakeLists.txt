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
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_screenshot.cmake)
set_tests_properties(app_screenshot PROPERTIES LABELS "gui" TIMEOUT 60
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
add_test(NAME app_missing_config
  COMMAND deltapick --config ${CMAKE_CURRENT_BINARY_DIR}/does-not-exist.json
          --screenshot ${CMAKE_CURRENT_BINARY_DIR}/app_missing_config.png)
set_tests_properties(app_missing_config PROPERTIES LABELS "gui" TIMEOUT 60
  PASS_REGULAR_EXPRESSION "does-not-exist.json does not exist"
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
