# The settings dialog (ui/settings): drive buses, mechanism, drive train, gains, camera and the live
# colour-class tuning. Included by ui/CMakeLists.txt.
target_sources(deltapick_ui PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/field_errors.h ${CMAKE_CURRENT_LIST_DIR}/field_errors.cpp
  ${CMAKE_CURRENT_LIST_DIR}/form_page.h ${CMAKE_CURRENT_LIST_DIR}/form_page.cpp
  ${CMAKE_CURRENT_LIST_DIR}/settings_pages.h ${CMAKE_CURRENT_LIST_DIR}/settings_pages.cpp
  ${CMAKE_CURRENT_LIST_DIR}/hsv_preview.h ${CMAKE_CURRENT_LIST_DIR}/hsv_preview.cpp
  ${CMAKE_CURRENT_LIST_DIR}/hsv_tuning_widget.h ${CMAKE_CURRENT_LIST_DIR}/hsv_tuning_widget.cpp
  ${CMAKE_CURRENT_LIST_DIR}/settings_dialog.h ${CMAKE_CURRENT_LIST_DIR}/settings_dialog.cpp)
