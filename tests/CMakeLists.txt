# QtTest executables, one per unit, registered with ctest. Every test runs offscreen and in Qt's
# test mode (QStandardPaths::setTestModeEnabled) so it never touches the user's files.
#
# deltapick_add_test(NAME name SOURCES a.cpp ... LIBS targets ... LABELS unit|integration|gui|slow
#                    [TIMEOUT seconds])
#
# Each test runs under run-retrying-machine-stalls.sh: a test that failed after the virtual rig reported a
# machine stall (the PC did not run its real-time threads for > 25 ms) runs its failed functions again, up
# to DELTAPICK_TEST_ATTEMPTS runs in all; every rerun is printed and counted in
# ${PROJECT_BINARY_DIR}/Testing/machine-stall-reruns.log. A failure without a stall fails at once.
set(DELTAPICK_TEST_ATTEMPTS 3 CACHE STRING "Runs of a test that failed after a machine stall (1 = no reruns)")
set(DELTAPICK_TEST_RUNNER bash ${CMAKE_CURRENT_SOURCE_DIR}/run-retrying-machine-stalls.sh ${DELTAPICK_TEST_ATTEMPTS})
set(DELTAPICK_RETRY_LOG ${PROJECT_BINARY_DIR}/Testing/machine-stall-reruns.log)
function(deltapick_add_test)
  cmake_parse_arguments(ARG "" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE Qt6::Test ${ARG_LIBS} deltapick::defaults)
  target_include_directories(${ARG_NAME} PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_FUNCTION_LIST_DIR})
  add_test(NAME ${ARG_NAME} COMMAND ${DELTAPICK_TEST_RUNNER} $<TARGET_FILE:${ARG_NAME}>)
  set_tests_properties(${ARG_NAME} PROPERTIES
    LABELS "${ARG_LABELS}"
    TIMEOUT ${ARG_TIMEOUT}
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;DELTAPICK_SOURCE_DIR=${PROJECT_SOURCE_DIR};DELTAPICK_BINARY_DIR=${PROJECT_BINARY_DIR};DELTAPICK_RETRY_LOG=${DELTAPICK_RETRY_LOG}")
endfunction()

# The rerun policy itself, on stand-in test commands.
add_test(NAME test_run_retrying_machine_stalls COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_run_retrying_machine_stalls.sh)
set_tests_properties(test_run_retrying_machine_stalls PROPERTIES LABELS unit TIMEOUT 60)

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
