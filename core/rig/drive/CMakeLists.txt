# deltapick_rig_drive: the simulated Kinco FD422 (register server, DS402, speed loop, alarms), its motor
# and gearbox parameters, and the single-joint test-bench plant. Plain C++20 + pthreads, no Qt.
find_package(Threads REQUIRED)
deltapick_add_core_library(rig_drive
  SOURCES
    drive_train_params.h drive_train_params.cpp
    speed_loop.h speed_loop.cpp
    motion_profile.h motion_profile.cpp
    gear_backlash.h gear_backlash.cpp
    drive_alarms.h drive_alarms.cpp
    ds402_state_machine.h ds402_state_machine.cpp
    simulated_kinco_drive_config.h
    simulated_kinco_drive.h simulated_kinco_drive.cpp simulated_kinco_drive_registers.cpp
    single_joint_plant.h single_joint_plant.cpp
    drive_bench.h drive_bench.cpp
  LINKS deltapick::modbus deltapick::drives deltapick::platform Threads::Threads)
