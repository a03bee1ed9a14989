# Finds what the IO-board firmware and its simulation need: avr-gcc with the Arduino AVR core
# (Debian: gcc-avr avr-libc arduino-core-avr) and libsimavr (libsimavr-dev). Included by every
# folder that builds or runs the firmware, so each sees the same result:
#   DELTAPICK_IO_FIRMWARE_AVAILABLE  TRUE when the firmware can be built and simulated
#   DELTAPICK_IO_BOARD_ELF           where packaging/firmware puts io-board.elf
#   DELTAPICK_SIMAVR_INCLUDE_DIR, DELTAPICK_SIMAVR_LIBRARY
# With DELTAPICK_REQUIRE_FIRMWARE (the default, and what CI uses) a missing piece stops the
# configuration; a developer may switch it off to build without the firmware and its tests.

option(DELTAPICK_REQUIRE_FIRMWARE
  "Fail the configuration when the AVR toolchain, the Arduino core or libsimavr is missing" ON)

find_program(DELTAPICK_AVR_GCC avr-gcc)
find_program(DELTAPICK_AVR_GXX avr-g++)
find_program(DELTAPICK_AVR_GCC_AR avr-gcc-ar)
find_program(DELTAPICK_AVR_OBJCOPY avr-objcopy)
find_program(DELTAPICK_AVR_SIZE avr-size)
find_path(DELTAPICK_ARDUINO_AVR_DIR cores/arduino/Arduino.h
  PATHS /usr/share/arduino/hardware/arduino/avr
  DOC "Arduino AVR core: the folder holding cores/arduino and variants/standard")
find_path(DELTAPICK_SIMAVR_INCLUDE_DIR sim_avr.h PATH_SUFFIXES simavr)
find_library(DELTAPICK_SIMAVR_LIBRARY simavr)

set(DELTAPICK_IO_BOARD_ELF ${PROJECT_BINARY_DIR}/packaging/firmware/io-board.elf)

set(_deltapick_io_missing "")
foreach(_var DELTAPICK_AVR_GCC DELTAPICK_AVR_GXX DELTAPICK_AVR_GCC_AR DELTAPICK_AVR_OBJCOPY
             DELTAPICK_AVR_SIZE DELTAPICK_ARDUINO_AVR_DIR DELTAPICK_SIMAVR_INCLUDE_DIR
             DELTAPICK_SIMAVR_LIBRARY)
  if(NOT ${_var} OR NOT EXISTS "${${_var}}")
    list(APPEND _deltapick_io_missing ${_var})
  endif()
endforeach()

if(_deltapick_io_missing)
  set(DELTAPICK_IO_FIRMWARE_AVAILABLE FALSE)
  string(REPLACE ";" ", " _deltapick_io_missing "${_deltapick_io_missing}")
  string(CONCAT _deltapick_io_message
    "IO-board firmware: not found: ${_deltapick_io_missing}. Install gcc-avr avr-libc arduino-core-avr "
    "libsimavr-dev (bash packaging/install-deps.sh).")
  if(DELTAPICK_REQUIRE_FIRMWARE)
    message(FATAL_ERROR "${_deltapick_io_message} Or configure with -DDELTAPICK_REQUIRE_FIRMWARE=OFF "
      "to skip the firmware, the simulated IO board and their tests (never in CI).")
  endif()
  get_property(_deltapick_io_told GLOBAL PROPERTY DELTAPICK_IO_FIRMWARE_TOLD)
  if(NOT _deltapick_io_told)
    message(WARNING "${_deltapick_io_message} SKIPPING the firmware build, the simulated IO board and "
      "the firmware-in-the-loop tests (DELTAPICK_REQUIRE_FIRMWARE=OFF).")
    set_property(GLOBAL PROPERTY DELTAPICK_IO_FIRMWARE_TOLD TRUE)
  endif()
else()
  set(DELTAPICK_IO_FIRMWARE_AVAILABLE TRUE)
endif()
