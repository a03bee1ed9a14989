# The soak (docs/reliability.md "## Soak"): packaging/soak/run-soak.sh drives `deltapick --headless` for a
# fixed time at 150 mm/s with 1 % CRC-damaged drive replies and checks its JSON summary (exit code, unsafe
# events, recovery, memory growth). Here the short version, 60 s; label "soak". Needs the application
# (GUI build) and the IO-board firmware.
include(${PROJECT_SOURCE_DIR}/packaging/firmware/io-board-toolchain.cmake)
if(TARGET deltapick AND DELTAPICK_IO_FIRMWARE_AVAILABLE)
  find_program(DELTAPICK_PYTHON3 python3)
  if(DELTAPICK_PYTHON3)
    add_test(NAME soak_short
             COMMAND ${DELTAPICK_TEST_RUNNER} ${PROJECT_SOURCE_DIR}/packaging/soak/run-soak.sh $<TARGET_FILE:deltapick> 60
                     --seed 7 --calibration-dir ${CMAKE_CURRENT_BINARY_DIR}/calibration)
    set_tests_properties(soak_short PROPERTIES
      LABELS soak
      TIMEOUT 240
      ENVIRONMENT "DELTAPICK_RETRY_LOG=${DELTAPICK_RETRY_LOG};QT_QPA_PLATFORM=offscreen;XDG_DATA_HOME=${CMAKE_CURRENT_BINARY_DIR}/data;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/config;LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/io/lsan-simavr.supp")
  endif()
endif()
