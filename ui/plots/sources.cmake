# ui/plots: live telemetry plots (Qt Charts) of the motion controller.
target_sources(deltapick_ui PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/telemetry_window.h ${CMAKE_CURRENT_LIST_DIR}/telemetry_window.cpp
  ${CMAKE_CURRENT_LIST_DIR}/plot_chart.h ${CMAKE_CURRENT_LIST_DIR}/plot_chart.cpp
  ${CMAKE_CURRENT_LIST_DIR}/telemetry_plot_panel.h ${CMAKE_CURRENT_LIST_DIR}/telemetry_plot_panel.cpp)
