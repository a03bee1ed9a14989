# ui/: the Qt Widgets layer on top of core. One folder per part, one class per file; no main() here
# (app/ holds it), so every widget can be built and tested without the executable.

configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/ui/version.h @ONLY)

add_library(deltapick_ui STATIC
  common/status_colors.h common/status_colors.cpp
  robot_model/pose_bounds.h robot_model/pose_bounds.cpp
  robot_model/pose_assessment.h robot_model/pose_assessment.cpp
  robot_model/robot_model.h robot_model/robot_model.cpp
  robot_view/view_projection.h robot_view/view_projection.cpp
  robot_view/robot_scene.h robot_view/robot_scene.cpp
  robot_view/paint_helpers.h robot_view/view_plane.h
  robot_view/robot_painter.h robot_view/robot_painter.cpp
  robot_view/overlay_painter.h robot_view/overlay_painter.cpp
  robot_view/robot_view.h robot_view/robot_view.cpp
  explorer/platform_text.h explorer/platform_text.cpp
  explorer/axis_control.h explorer/axis_control.cpp
  explorer/explorer_panel.h explorer/explorer_panel.cpp
  cell_view/cell_commands.h cell_view/cell_commands.cpp
  cell_view/cell_control_bar.h cell_view/cell_control_bar.cpp
  cell_view/production_counters.h cell_view/production_counters.cpp
  cell_view/device_status.h cell_view/device_status.cpp
  cell_view/robot_readout.h cell_view/robot_readout.cpp
  cell_view/track_labels.h cell_view/track_labels.cpp
  cell_view/camera_view.h cell_view/camera_view.cpp
  cell_view/cell_status_panel.h cell_view/cell_status_panel.cpp
  cell_view/calibration_preparation.h cell_view/calibration_preparation.cpp
  cell_view/cell_page.h cell_view/cell_page.cpp
  main_window/command_line.h main_window/command_line.cpp
  main_window/startup_config.h main_window/startup_config.cpp
  main_window/operator_pages.h main_window/operator_pages.cpp
  main_window/main_window.h main_window/main_window.cpp main_window/main_window_dialogs.cpp
  version.h.in)
add_library(deltapick::ui ALIAS deltapick_ui)

# Panels in their own folders list their files in <folder>/sources.cmake (target_sources on
# deltapick_ui), so each part of the window is added or removed in one place.
foreach(part jog teach plots settings alarms calibration cell_scene i18n)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/sources.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${part}/sources.cmake)
  endif()
endforeach()

target_include_directories(deltapick_ui PUBLIC ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(deltapick_ui PUBLIC deltapick::core Qt6::Widgets Qt6::Charts PRIVATE deltapick::defaults)

# The window icon. SVG icons load through Qt's SVG icon engine plugin (Debian: qt6-svg-plugins /
# libqt6svg6), so the application renders it at every size from one file.
qt_add_resources(deltapick_ui deltapick_ui_resources
  PREFIX "/"
  BASE ${PROJECT_SOURCE_DIR}/resources
  FILES ${PROJECT_SOURCE_DIR}/resources/icons/deltapick.svg)
