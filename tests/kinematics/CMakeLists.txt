foreach(name arm_solver paper_equations kinematics_properties kinematics_bad_input workspace)
  deltapick_add_test(NAME test_${name} SOURCES test_${name}.cpp LIBS deltapick::kinematics LABELS unit)
endforeach()
