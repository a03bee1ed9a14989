# deltapick-bench: one executable, one sub-command per area. Benchmarks measure; they assert nothing.
qt_add_executable(deltapick-bench
  bench_main.cpp bench_util.h bench_commands.h
  bench_kinematics.cpp)
target_link_libraries(deltapick-bench PRIVATE deltapick::core Qt6::Core deltapick::defaults)
target_include_directories(deltapick-bench PRIVATE ${PROJECT_SOURCE_DIR})
install(TARGETS deltapick-bench RUNTIME DESTINATION bin)

# A smoke run in the test suite: the benchmark must run to completion and end with its JSON line.
add_test(NAME bench_kinematics_smoke COMMAND deltapick-bench kinematics --quick --repeats 1)
set_tests_properties(bench_kinematics_smoke PROPERTIES LABELS "bench" TIMEOUT 120
  PASS_REGULAR_EXPRESSION "\"ik_ns\"")
