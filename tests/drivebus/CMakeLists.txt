deltapick_add_test(NAME test_drivebus_requests SOURCES test_drivebus_requests.cpp LIBS deltapick::drivebus LABELS unit)
