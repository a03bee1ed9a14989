deltapick_add_test(NAME test_app_config SOURCES test_app_config.cpp LIBS deltapick::config LABELS unit)
deltapick_add_test(NAME test_config_buses SOURCES test_config_buses.cpp LIBS deltapick::config LABELS unit TIMEOUT 60)
deltapick_add_test(NAME test_config_files SOURCES test_config_files.cpp LIBS deltapick::config LABELS unit TIMEOUT 60)
deltapick_add_test(NAME test_config_sections SOURCES test_config_sections.cpp LIBS deltapick::config LABELS unit TIMEOUT 30)
