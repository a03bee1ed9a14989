# The robot/cell view of the Cell page: top and side view of the robot, belt, pick window, parts,
# trajectory and tool (reuses ui/robot_view's projection, scene and overlays).
target_sources(deltapick_ui PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/scene_parts.h ${CMAKE_CURRENT_LIST_DIR}/scene_parts.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cell_scene.h ${CMAKE_CURRENT_LIST_DIR}/cell_scene.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cell_scene_painter.h ${CMAKE_CURRENT_LIST_DIR}/cell_scene_painter.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cell_scene_view.h ${CMAKE_CURRENT_LIST_DIR}/cell_scene_view.cpp)
