# QtTest executables, one per unit, registered with ctest. Every test runs offscreen and in Qt's
# test mode (QStandardPaths::setTestModeEnabled) so it never touches the user's files.
#
# deltapick_add_test(NAME name SOURCES a.cpp ... LIBS targets ... LABELS unit|integration|gui|slow
#                    [TIMEOUT seconds])
function(deltapick_add_test)
  cmake_parse_arguments(ARG "" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE Qt6::Test ${ARG_LIBS} deltapick::defaults)
  target_include_directories(${ARG_NAME} PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_FUNCTION_LIST_DIR})
  add_test(NAME ${ARG_NAME} COMMAND ${ARG_NAME})
  set_tests_properties(${ARG_NAME} PROPERTIES
    LABELS "${ARG_LABELS}"
    TIMEOUT ${ARG_TIMEOUT}
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;DELTAPICK_SOURCE_DIR=${PROJECT_SOURCE_DIR};DELTAPICK_BINARY_DIR=${PROJECT_BINARY_DIR}")
endfunction()

set(DELTAPICK_TEST_AREAS "" CACHE STRING "Build only these test areas (semicolon list; empty = all)")
foreach(area platform kinematics motion config control drivebus rig integration ui bench io fuzz vision production rigcamera cell teach faults soak)
  if(area STREQUAL "ui" AND NOT DELTAPICK_BUILD_GUI)
    continue()
  endif()
  if(DELTAPICK_TEST_AREAS AND NOT area IN_LIST DELTAPICK_TEST_AREAS)
    continue()
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
