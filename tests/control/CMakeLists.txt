foreach(name joint_controller joint_limiter telemetry_ring)
  deltapick_add_test(NAME test_${name} SOURCES test_${name}.cpp LIBS deltapick::control LABELS unit)
endforeach()
