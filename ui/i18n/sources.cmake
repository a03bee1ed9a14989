# ui/i18n: the window's languages. The .ts files (resources/translations) are compiled by lrelease at
# build time into :/i18n/deltapick_<lang>.qm; `cmake --build <dir> --target update_translations` runs
# lupdate over ui/ and app/ to add new strings to them.
target_sources(deltapick_ui PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/language.h ${CMAKE_CURRENT_LIST_DIR}/language.cpp)
qt_add_translations(deltapick_ui
  TS_FILES
    ${PROJECT_SOURCE_DIR}/resources/translations/deltapick_en.ts
    ${PROJECT_SOURCE_DIR}/resources/translations/deltapick_fa.ts
  RESOURCE_PREFIX /i18n
  LUPDATE_OPTIONS -no-obsolete -locations none)
