#include "ui/cell_view/calibration_preparation.h"

#include "core/files/atomic_file.h"
#include "core/rig/camera/cell_layout.h"
#include "core/rig/camera/rig_calibration.h"

#include <QStandardPaths>

namespace deltapick::ui {

QString calibrationDirectoryFor(const headless::VirtualCellOptions &options)
{
    if (!options.calibrationDirectory.isEmpty())
        return options.calibrationDirectory;
    return files::userDataDirectory() + QStringLiteral("/virtual-cell-calibration");
}

CalibrationPreparation prepareCalibration(const headless::VirtualCellOptions &options)
{
    CalibrationPreparation p;
    p.directory = calibrationDirectoryFor(options);
    // The camera and cell VirtualCell::open() builds for these options.
    rig::RigCameraSettings camera = rig::defaultRigCamera();
    camera.seed = options.seed;
    if (rig::loadCellCalibration(p.directory, rig::cameraConfigHash(camera)).ok) {
        p.ok = true;
        return p;
    }
    rig::CellParams cell = rig::virtualCellLayout();
    cell.spawner.rate = options.partRate;
    cell.spawner.seed = options.seed;
    cell.spawner.maxParts = options.parts;
    const rig::RigCalibrationResult r = rig::commissionVirtualCell(cell, camera, p.directory, options.seed);
    p.ok = r.ok;
    p.commissioned = r.ok;
    p.error = r.error;
    return p;
}

} // namespace deltapick::ui
