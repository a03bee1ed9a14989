#pragma once
/// The one slow step of opening the virtual cell, done ahead in a worker thread: the first time the
/// virtual cell runs on this machine its calibration chain is commissioned (~4 s), which
/// VirtualCell::open() would otherwise do in the GUI thread. prepareCalibration() checks the store
/// exactly as open() does (same directory, camera and seed) and commissions it when it is not valid,
/// so the following open() only loads it. Pure computation on the calibration files: no Qt objects,
/// safe to run in any thread.

#include "core/headless/virtual_cell.h"

#include <QString>

namespace deltapick::ui {

struct CalibrationPreparation
{
    bool ok = false;
    bool commissioned = false; ///< true: commissioned now; false: the store was already valid
    QString directory;         ///< the store used
    QString error;             ///< why it failed (ok false)
};

/// The calibration store VirtualCell::open() reads for `options` (its calibrationDirectory, else
/// files::userDataDirectory()/virtual-cell-calibration).
[[nodiscard]] QString calibrationDirectoryFor(const headless::VirtualCellOptions &options);

/// Makes sure the store for `options` holds a valid commissioned calibration (see above).
[[nodiscard]] CalibrationPreparation prepareCalibration(const headless::VirtualCellOptions &options);

} // namespace deltapick::ui
