deltapick_add_test(NAME test_motion_on_rig SOURCES test_motion_on_rig.cpp rig_fixture.h
  LIBS deltapick::control deltapick::rig deltapick::motion LABELS integration TIMEOUT 240)
deltapick_add_test(NAME test_rig_process SOURCES test_rig_process.cpp LIBS Qt6::Core Qt6::SerialPort LABELS integration TIMEOUT 60)
add_dependencies(test_rig_process deltapick-rig)
deltapick_add_test(NAME test_drive_bus_late_replies SOURCES test_drive_bus_late_replies.cpp
  LIBS deltapick::control deltapick::drivebus deltapick::rig LABELS integration TIMEOUT 120)
deltapick_add_test(NAME test_drive_bus_stalls SOURCES test_drive_bus_stalls.cpp
  LIBS deltapick::control deltapick::drivebus deltapick::rig Qt6::SerialPort LABELS integration TIMEOUT 60)
deltapick_add_test(NAME test_rig_clock SOURCES test_rig_clock.cpp LIBS deltapick::rig LABELS integration TIMEOUT 60)
