deltapick_add_core_library(config
  SOURCES
    app_config.h app_config.cpp
    config_file.cpp
    config_migration.h config_migration.cpp
    bus_config_json.h bus_config_json.cpp
    device_sections.h device_sections.cpp
    cell_sections.h cell_sections.cpp
    json_fields.h json_fields.cpp
  LINKS deltapick::files deltapick::kinematics deltapick::control deltapick::drivebus Qt6::Core)
