# core/teach: taught points and programs (move, vacuum, wait, conveyor), their file, the reach check,
# and the runner that plays a program through a host (the cell's manual mode).
deltapick_add_core_library(teach
  SOURCES
    teach_types.h teach_types.cpp
    teach_file.h teach_file.cpp
    reach_check.h reach_check.cpp
    program_host.h cell_program_host.h cell_program_host.cpp
    program_runner.h program_runner.cpp
  LINKS deltapick::files deltapick::kinematics deltapick::config deltapick::cell Qt6::Core)
