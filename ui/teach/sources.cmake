# ui/teach: the teach panel (points, programs, undo, teach file) on core/teach.
target_sources(deltapick_ui PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/teach_editor.h ${CMAKE_CURRENT_LIST_DIR}/teach_editor.cpp
  ${CMAKE_CURRENT_LIST_DIR}/point_table_model.h ${CMAKE_CURRENT_LIST_DIR}/point_table_model.cpp
  ${CMAKE_CURRENT_LIST_DIR}/step_table_model.h ${CMAKE_CURRENT_LIST_DIR}/step_table_model.cpp
  ${CMAKE_CURRENT_LIST_DIR}/program_panel.h ${CMAKE_CURRENT_LIST_DIR}/program_panel.cpp
  ${CMAKE_CURRENT_LIST_DIR}/teach_panel.h ${CMAKE_CURRENT_LIST_DIR}/teach_panel.cpp)
