# Virtual rig, cell: conveyor, parts, suction, and the world that steps them. Plain C++/Eigen, no Qt.
deltapick_add_core_library(rig_cell
  SOURCES
    belt_geometry.h
    conveyor.h conveyor.cpp
    parts.h parts.cpp
    part_spawner.h part_spawner.cpp
    suction.h suction.cpp
    cell_world.h cell_world.cpp
  LINKS Eigen3::Eigen)
