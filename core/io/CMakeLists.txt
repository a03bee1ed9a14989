# deltapick_io: the IO-board driver (conveyor set-point, vacuum valve, lamp, inputs, link
# watchdog) over a serial port, and the line protocol it speaks with packaging/firmware/io-board.
# The protocol pieces (io_crc16, io_line_framer, io_protocol, io_command_link) are plain C++;
# the driver (serial_io_*) uses Qt Core and SerialPort, no Widgets.
deltapick_add_core_library(io
  SOURCES
    io_crc16.h io_crc16.cpp
    io_line_framer.h io_line_framer.cpp
    io_protocol.h io_protocol.cpp
    io_command_link.h io_command_link.cpp
    io_types.h
    io_board.h io_board.cpp
    io_logging.h io_logging.cpp
    serial_io_board_settings.h
    serial_io_worker.h serial_io_worker.cpp
    serial_io_board.h serial_io_board.cpp
  LINKS Qt6::Core Qt6::SerialPort)
