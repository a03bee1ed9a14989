# deltapick_rig: the assembled virtual cell (drives + buses + mechanism + conveyor/parts/suction).
deltapick_add_core_library(rig
  SOURCES
    virtual_rig.h virtual_rig.cpp
    fault_options.h fault_options.cpp
  LINKS deltapick::rig_drive deltapick::rig_bus deltapick::rig_mechanism deltapick::rig_cell
        deltapick::drivebus deltapick::kinematics Qt6::Core)
# The IO board joins when this build can run its firmware (the avr toolchain and libsimavr exist).
if(TARGET deltapick_rig_ioboard)
  target_link_libraries(deltapick_rig PUBLIC deltapick::rig_ioboard)
  target_compile_definitions(deltapick_rig PRIVATE DELTAPICK_HAVE_IO_BOARD=1)
else()
  target_compile_definitions(deltapick_rig PRIVATE DELTAPICK_HAVE_IO_BOARD=0)
endif()
