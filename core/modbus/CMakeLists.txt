# deltapick_modbus: Modbus protocol pieces shared by the simulated drives, the bus servers and the
# hardware driver. Plain C++20, no Qt, no I/O.
deltapick_add_core_library(modbus
  SOURCES
    crc16.h crc16.cpp
    pdu.h pdu.cpp
    rtu_frame.h rtu_frame.cpp
    rtu_frame_assembler.h rtu_frame_assembler.cpp
    mbap_frame.h mbap_frame.cpp
    wire_timing.h wire_timing.cpp
    slave_device.h
    register_server.h register_server.cpp)
