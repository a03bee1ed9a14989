deltapick_add_core_library(kinematics
  SOURCES
    types.h
    geometry.h geometry.cpp
    arm_solver.h arm_solver.cpp
    delta_kinematics.h delta_kinematics.cpp
    paper_equations.h paper_equations.cpp
    workspace.h workspace.cpp
  LINKS Eigen3::Eigen)
