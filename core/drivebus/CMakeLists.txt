deltapick_add_core_library(drivebus
  SOURCES
    bus_config.h bus_config.cpp
    transaction.h
    reply_match.h reply_match.cpp
    kinco_requests.h kinco_requests.cpp
    drive_bus.h drive_bus.cpp
    serial_ports.h serial_ports.cpp
  LINKS deltapick::drives deltapick::modbus Qt6::Core Qt6::SerialBus Qt6::SerialPort)
set_target_properties(deltapick_drivebus PROPERTIES AUTOMOC ON)
