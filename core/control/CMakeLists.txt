deltapick_add_core_library(control
  SOURCES
    joint_controller.h joint_controller.cpp
    joint_limiter.h joint_limiter.cpp
    telemetry_ring.h
  LINKS Eigen3::Eigen)
