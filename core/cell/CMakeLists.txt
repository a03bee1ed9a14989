# core/cell: the pick-and-place cell: intercept planning, belt-synchronous pick cycles, the pick scheduler
# and the cell's state machine over the motion controller, the IO board, vision and the tracker.
deltapick_add_core_library(cell
  SOURCES
    pick_trajectory.h pick_trajectory.cpp
    pick_planner.h pick_planner.cpp
    conveyor_clock.h conveyor_clock.cpp
    cell_types.h cell_types.cpp
    cell_controller.h cell_controller.cpp cell_picking.cpp cell_manual.cpp
  LINKS deltapick::motion deltapick::kinematics deltapick::control deltapick::io deltapick::vision Eigen3::Eigen Qt6::Core)
