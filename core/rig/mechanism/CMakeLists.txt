# Virtual rig, mechanism: Codourey-style dynamics of the delta arm, the plant that integrates it and a
# small paced thread runner. Plain C++/Eigen, no Qt.
find_package(Threads REQUIRED)
deltapick_add_core_library(rig_mechanism
  SOURCES
    mechanism_params.h mechanism_params.cpp
    delta_dynamics.h delta_dynamics.cpp
    holding_torque.h holding_torque.cpp
    mechanism_sim.h mechanism_sim.cpp
    paced_runner.h paced_runner.cpp
  LINKS deltapick::kinematics deltapick::platform Eigen3::Eigen Threads::Threads)
