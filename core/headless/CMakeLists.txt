# core/headless: the cell assembled on the virtual rig (VirtualCell) and the headless production run
# (`deltapick --headless`, `deltapick-bench cell`): table + JSON summary against the rig's ground truth.
deltapick_add_core_library(headless
  SOURCES
    cell_assembly.h cell_assembly.cpp
    virtual_cell.h virtual_cell.cpp
    rig_stall_watch.h rig_stall_watch.cpp
    hardware_cell.h hardware_cell.cpp
    rehearsal_config.h rehearsal_config.cpp
    hardware_run.h hardware_run.cpp
    headless_run.h headless_run.cpp
  LINKS deltapick::cell deltapick::production deltapick::rig_camera deltapick::rig deltapick::io deltapick::vision
        deltapick::control deltapick::config Qt6::Core)
