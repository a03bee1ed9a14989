# The jog panel (manual operation): hold-to-jog and step jog, soft limits shown before they are hit,
# enter manual, valve and conveyor by hand.
target_sources(deltapick_ui PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/jog_limits.h ${CMAKE_CURRENT_LIST_DIR}/jog_limits.cpp
  ${CMAKE_CURRENT_LIST_DIR}/jog_command.h ${CMAKE_CURRENT_LIST_DIR}/jog_command.cpp
  ${CMAKE_CURRENT_LIST_DIR}/limit_bar.h ${CMAKE_CURRENT_LIST_DIR}/limit_bar.cpp
  ${CMAKE_CURRENT_LIST_DIR}/jog_axis_row.h ${CMAKE_CURRENT_LIST_DIR}/jog_axis_row.cpp
  ${CMAKE_CURRENT_LIST_DIR}/manual_io_controls.h ${CMAKE_CURRENT_LIST_DIR}/manual_io_controls.cpp
  ${CMAKE_CURRENT_LIST_DIR}/jog_panel.h ${CMAKE_CURRENT_LIST_DIR}/jog_panel.cpp)
