# The calibration wizard: the chain pixel → belt → robot, one page per step, each run in a worker thread.
target_sources(deltapick_ui PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/calibration_steps.h ${CMAKE_CURRENT_LIST_DIR}/calibration_steps.cpp
  ${CMAKE_CURRENT_LIST_DIR}/calibration_step_text.h ${CMAKE_CURRENT_LIST_DIR}/calibration_step_text.cpp
  ${CMAKE_CURRENT_LIST_DIR}/calibration_step_page.h ${CMAKE_CURRENT_LIST_DIR}/calibration_step_page.cpp
  ${CMAKE_CURRENT_LIST_DIR}/calibration_wizard.h ${CMAKE_CURRENT_LIST_DIR}/calibration_wizard.cpp)
