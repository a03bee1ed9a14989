deltapick_add_core_library(config
  SOURCES
    app_config.h app_config.cpp
    json_fields.h json_fields.cpp
  LINKS deltapick::kinematics Qt6::Core)
