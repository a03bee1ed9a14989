# deltapick_drives: hardware-neutral knowledge of the Kinco FD drives (register table, units, word
# order, DS402 device control). Used by the simulated drives and the hardware driver. Plain C++20.
deltapick_add_core_library(drives
  SOURCES
    kinco_registers.h kinco_registers.cpp
    kinco_units.h kinco_units.cpp
    ds402.h ds402.cpp)
