deltapick_add_test(NAME test_motion_on_rig SOURCES test_motion_on_rig.cpp rig_fixture.h
  LIBS deltapick::control deltapick::rig deltapick::motion LABELS integration TIMEOUT 240)
