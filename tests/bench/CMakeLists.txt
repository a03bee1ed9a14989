# deltapick-bench: one executable, one sub-command per area. Benchmarks measure; they assert nothing.
qt_add_executable(deltapick-bench
  bench_main.cpp bench_util.h bench_commands.h
  bench_kinematics.cpp
  bench_control.cpp
  bench_rig.cpp)
target_link_libraries(deltapick-bench PRIVATE deltapick::core Qt6::Core deltapick::defaults)
target_include_directories(deltapick-bench PRIVATE ${PROJECT_SOURCE_DIR})
install(TARGETS deltapick-bench RUNTIME DESTINATION bin)

# A smoke run in the test suite: the benchmark must run to completion and end with its JSON line.
add_test(NAME bench_kinematics_smoke COMMAND deltapick-bench kinematics --quick --repeats 1)
set_tests_properties(bench_kinematics_smoke PROPERTIES LABELS "bench" TIMEOUT 120
  PASS_REGULAR_EXPRESSION "\"ik_ns\"")

# deltapick-bench vision: the paper's pipeline in C++ and Python (paper_pipeline.py, found through this
# directory) against DeltaPick's fast detector.
target_sources(deltapick-bench PRIVATE bench_vision.cpp)
target_link_libraries(deltapick-bench PRIVATE deltapick::vision)
target_compile_definitions(deltapick-bench PRIVATE DELTAPICK_BENCH_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_test(NAME bench_vision_smoke COMMAND deltapick-bench vision --quick --repeats 1)
set_tests_properties(bench_vision_smoke PROPERTIES LABELS "bench" TIMEOUT 300
  PASS_REGULAR_EXPRESSION "\"benchmark\":\"vision\"")

add_test(NAME bench_rig_smoke COMMAND deltapick-bench rig --quick --repeats 1)
set_tests_properties(bench_rig_smoke PROPERTIES LABELS "bench" TIMEOUT 120
  PASS_REGULAR_EXPRESSION "\"full_plant_real_time_factor\"")

# deltapick-bench cycle: the pick-cycle goal post against the time-optimal (TOPP) bound of this robot.
target_sources(deltapick-bench PRIVATE bench_cycle.cpp)
add_test(NAME bench_cycle_smoke COMMAND deltapick-bench cycle --quick --repeats 1)
set_tests_properties(bench_cycle_smoke PROPERTIES LABELS "bench" TIMEOUT 60
  PASS_REGULAR_EXPRESSION "\"benchmark\":\"cycle\"")

# deltapick-bench cell: the whole virtual cell in production (real time, needs the IO-board firmware).
target_sources(deltapick-bench PRIVATE bench_cell.cpp)
target_link_libraries(deltapick-bench PRIVATE deltapick::headless)

# deltapick-bench-gui: the control loop's cycle jitter with the operator window hidden and drawing the
# camera (needs the GUI and the IO-board firmware).
include(${PROJECT_SOURCE_DIR}/packaging/firmware/io-board-toolchain.cmake)
if(DELTAPICK_BUILD_GUI AND TARGET deltapick_ui AND DELTAPICK_IO_FIRMWARE_AVAILABLE)
  qt_add_executable(deltapick-bench-gui bench_gui_jitter.cpp)
  target_link_libraries(deltapick-bench-gui PRIVATE deltapick::ui Qt6::Test deltapick::defaults)
  target_include_directories(deltapick-bench-gui PRIVATE ${PROJECT_SOURCE_DIR})
  add_dependencies(deltapick-bench-gui io_board_firmware)
  install(TARGETS deltapick-bench-gui RUNTIME DESTINATION bin)
  add_test(NAME bench_gui_jitter_smoke COMMAND deltapick-bench-gui --quick)
  set_tests_properties(bench_gui_jitter_smoke PROPERTIES LABELS "bench" TIMEOUT 120
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/io/lsan-simavr.supp"
    PASS_REGULAR_EXPRESSION "\"benchmark\":\"gui-jitter\",\"camera_fps\"")
endif()
