deltapick_add_test(NAME test_app_config SOURCES test_app_config.cpp LIBS deltapick::config LABELS unit)
