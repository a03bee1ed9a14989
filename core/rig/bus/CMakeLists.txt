# deltapick_rig_bus: the simulated RS485 buses (Modbus RTU over pseudo-terminals, with wire timing and
# fault injection) and the Modbus TCP gateway stand-in. POSIX + std::thread; no Qt event loop, so it
# never depends on a GUI thread. Qt links only for the deltapick-virtual-drives tool's argument parsing.
find_package(Threads REQUIRED)
deltapick_add_core_library(rig_bus
  SOURCES
    pseudo_terminal.h pseudo_terminal.cpp
    bus_faults.h bus_faults.cpp
    serial_transaction_queue.h serial_transaction_queue.cpp
    rtu_bus_server.h rtu_bus_server.cpp
    modbus_tcp_server.h modbus_tcp_server.cpp
    bus_topology.h bus_topology.cpp
  LINKS deltapick::modbus deltapick::platform Threads::Threads util)

# Stand-alone virtual drives ("drives only" rig): prints the device paths, serves until Ctrl-C.
qt_add_executable(deltapick-virtual-drives virtual_drives_main.cpp)
target_link_libraries(deltapick-virtual-drives PRIVATE deltapick::rig_bus deltapick::rig_drive Qt6::Core
  deltapick::defaults)
