# Virtual rig, IO board: the real IO-board firmware (packaging/firmware) running in libsimavr with
# its UART on a pseudo-terminal and its pins wired to the rig. Needs libsimavr (and, to have an
# ELF to run, avr-gcc): see packaging/firmware/io-board-toolchain.cmake.
include(${PROJECT_SOURCE_DIR}/packaging/firmware/io-board-toolchain.cmake)
if(NOT DELTAPICK_IO_FIRMWARE_AVAILABLE)
  return()
endif()

find_package(Threads REQUIRED)
deltapick_add_core_library(rig_ioboard
  SOURCES
    io_board_pins.h
    pwm_decoder.h pwm_decoder.cpp
    quadrature_generator.h quadrature_generator.cpp
    pty_endpoint.h pty_endpoint.cpp
    uart_bridge.h uart_bridge.cpp
    simulated_io_board.h simulated_io_board.cpp
  LINKS deltapick::platform Threads::Threads)
# libsimavr's headers include each other by bare name; as SYSTEM headers their C idioms do not
# trip our warning flags. They stay private: the public header hides simavr behind a pimpl.
target_include_directories(deltapick_rig_ioboard SYSTEM PRIVATE ${DELTAPICK_SIMAVR_INCLUDE_DIR})
target_link_libraries(deltapick_rig_ioboard PRIVATE ${DELTAPICK_SIMAVR_LIBRARY})
# The wiring to the cell's conveyor and suction models, when the cell library is part of the build.
if(TARGET deltapick_rig_cell)
  target_sources(deltapick_rig_ioboard PRIVATE io_board_cell_link.h io_board_cell_link.cpp)
  target_link_libraries(deltapick_rig_ioboard PUBLIC deltapick::rig_cell)
endif()
# Where packaging/firmware writes the ELF; SimulatedIoBoard::defaultFirmwarePath() falls back to it
# ($DELTAPICK_IO_BOARD_ELF overrides it at run time).
target_compile_definitions(deltapick_rig_ioboard PRIVATE
  DELTAPICK_IO_BOARD_ELF_PATH="${DELTAPICK_IO_BOARD_ELF}")
