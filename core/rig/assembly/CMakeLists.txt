# deltapick_rig: the assembled virtual cell (drives + buses + mechanism + conveyor/parts/suction).
deltapick_add_core_library(rig
  SOURCES
    virtual_rig.h virtual_rig.cpp
    fault_options.h fault_options.cpp
  LINKS deltapick::rig_drive deltapick::rig_bus deltapick::rig_mechanism deltapick::rig_cell
        deltapick::drivebus deltapick::kinematics Qt6::Core)
