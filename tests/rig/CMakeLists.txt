# tests of rig

# --- virtual drives and buses (core/modbus, core/drives, core/rig/drive, core/rig/bus) ---------------
if(TARGET deltapick_rig_drive AND TARGET deltapick_rig_bus)
  # unit: pure codec, register table, drive logic stepped by hand
  deltapick_add_test(NAME test_modbus_codec SOURCES test_modbus_codec.cpp
    LIBS deltapick::modbus LABELS unit TIMEOUT 30)
  deltapick_add_test(NAME test_kinco_registers SOURCES test_kinco_registers.cpp
    LIBS deltapick::drives LABELS unit TIMEOUT 30)
  deltapick_add_test(NAME test_simulated_drive SOURCES test_simulated_drive.cpp
    LIBS deltapick::rig_drive LABELS unit TIMEOUT 60)
  # integration: real clients over pseudo-terminals and loopback TCP
  set(_virtual_drive_libs deltapick::rig_bus deltapick::rig_drive Qt6::SerialBus Qt6::SerialPort Qt6::Network)
  deltapick_add_test(NAME test_rtu_bus_pty SOURCES test_rtu_bus_pty.cpp rig_test_support.h
    LIBS ${_virtual_drive_libs} LABELS integration TIMEOUT 60)
  deltapick_add_test(NAME test_bus_timing SOURCES test_bus_timing.cpp rig_test_support.h
    LIBS ${_virtual_drive_libs} LABELS integration TIMEOUT 60)
  deltapick_add_test(NAME test_modbus_tcp SOURCES test_modbus_tcp.cpp rig_test_support.h
    LIBS ${_virtual_drive_libs} LABELS integration TIMEOUT 60)
  deltapick_add_test(NAME test_mbpoll SOURCES test_mbpoll.cpp
    LIBS deltapick::rig_bus deltapick::rig_drive LABELS integration TIMEOUT 60)
endif()

# --- virtual rig mechanism and cell (core/rig/mechanism, core/rig/cell) -------------------------------
if(TARGET deltapick_rig_mechanism)
  deltapick_add_test(NAME test_delta_dynamics SOURCES test_delta_dynamics.cpp independent_energy.h
    LIBS deltapick::rig_mechanism LABELS unit TIMEOUT 30)
  # ~0.3 s optimised; Debug + sanitisers runs Eigen unoptimised (~40 s): hence the longer timeout.
  deltapick_add_test(NAME test_mechanism_sim SOURCES test_mechanism_sim.cpp independent_energy.h
    LIBS deltapick::rig_mechanism LABELS unit TIMEOUT 120)
  deltapick_add_test(NAME test_paced_runner SOURCES test_paced_runner.cpp
    LIBS deltapick::rig_mechanism LABELS unit TIMEOUT 30)
endif()
if(TARGET deltapick_rig_cell)
  deltapick_add_test(NAME test_conveyor SOURCES test_conveyor.cpp LIBS deltapick::rig_cell LABELS unit TIMEOUT 30)
  deltapick_add_test(NAME test_parts SOURCES test_parts.cpp LIBS deltapick::rig_cell LABELS unit TIMEOUT 120)
  deltapick_add_test(NAME test_suction SOURCES test_suction.cpp LIBS deltapick::rig_cell LABELS unit TIMEOUT 30)
  deltapick_add_test(NAME test_cell_world SOURCES test_cell_world.cpp LIBS deltapick::rig_cell LABELS unit TIMEOUT 30)
endif()
