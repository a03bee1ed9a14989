#pragma once
/// `deltapick --headless` on the devices of a hardware configuration ("devices": "hardware"): opens
/// the HardwareCell, starts production and runs until --duration elapses or SIGINT / SIGTERM arrives,
/// then stops the cell in a controlled way (drives disabled, conveyor and valve off). It prints every
/// state change and alarm as it happens, then a table of the cell's own counters and one JSON line
/// ({"benchmark":"cell-run","devices":"hardware",...}). There is no ground truth on hardware: the
/// figures are what the cell measured, and nothing is compared with the parts themselves.

#include "core/headless/hardware_cell.h"

#include <QTextStream>

namespace deltapick::headless {

struct HardwareRunOptions
{
    HardwareCellOptions cell;
    double duration = 0.0; ///< [s]; 0 = until SIGINT / SIGTERM
};

/// Blocking, with its own event loop. Returns the process exit code: 0 after a run that ended by time
/// or by signal in a safe state without fault, 1 when the cell could not open or start or ended in
/// Fault or EStop.
[[nodiscard]] int runHardwareHeadless(const HardwareRunOptions &options, QTextStream &out);

} // namespace deltapick::headless
