# ui/alarms: the alarms panel over the production database (or memory, without one).
target_sources(deltapick_ui PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/alarm_table_model.h ${CMAKE_CURRENT_LIST_DIR}/alarm_table_model.cpp
  ${CMAKE_CURRENT_LIST_DIR}/session_alarms.h ${CMAKE_CURRENT_LIST_DIR}/session_alarms.cpp
  ${CMAKE_CURRENT_LIST_DIR}/alarms_panel.h ${CMAKE_CURRENT_LIST_DIR}/alarms_panel.cpp)
