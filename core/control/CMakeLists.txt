deltapick_add_core_library(control
  SOURCES
    joint_controller.h joint_controller.cpp
    joint_limiter.h joint_limiter.cpp
    telemetry_ring.h
    cycle_statistics.h cycle_statistics.cpp
    cycle_time_split.h cycle_time_split.cpp
    motion_types.h motion_types.cpp
    drive_commands.h drive_commands.cpp
    motion_controller.h motion_controller.cpp motion_controller_commands.cpp motion_controller_util.h
    motion_thread.h motion_thread.cpp
    telemetry_csv.h telemetry_csv.cpp
    fault_recorder.h fault_recorder.cpp
    emergency_frames.h emergency_frames.cpp
  LINKS deltapick::files deltapick::platform deltapick::kinematics deltapick::motion deltapick::drivebus Eigen3::Eigen Qt6::Core)
set_target_properties(deltapick_control PROPERTIES AUTOMOC ON)
