deltapick_add_test(NAME test_motion_on_rig SOURCES test_motion_on_rig.cpp rig_fixture.h
  LIBS deltapick::control deltapick::rig deltapick::motion LABELS integration TIMEOUT 240)
deltapick_add_test(NAME test_rig_process SOURCES test_rig_process.cpp LIBS Qt6::Core Qt6::SerialPort LABELS integration TIMEOUT 60)
add_dependencies(test_rig_process deltapick-rig)
