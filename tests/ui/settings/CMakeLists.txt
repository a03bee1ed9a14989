# The settings dialog (ui/settings): field validation next to each field, saving, ports, live HSV tuning.
deltapick_add_test(NAME test_settings_dialog SOURCES test_settings_dialog.cpp
                   LIBS deltapick::ui LABELS gui TIMEOUT 30)
deltapick_add_test(NAME test_hsv_tuning SOURCES test_hsv_tuning.cpp
                   LIBS deltapick::ui LABELS gui TIMEOUT 30)
