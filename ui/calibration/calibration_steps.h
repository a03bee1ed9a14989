#pragma once
/// The calibration wizard's work, one call per step of the chain pixel → belt → robot, run in a worker
/// thread (no widgets, no shared Qt objects). The code path is the one a real camera takes: frames in,
/// chessboard corners found in each, then the solve. On the virtual rig the boards are placed, the
/// frames rendered and the tool touches simulated by core/rig/camera/rig_calibration.h and
/// core/vision/calibration/virtual_calibration.h; with the seed of an attempt the steps give exactly
/// what rig::commissionVirtualCell gives for that seed.

#include "core/rig/camera/rig_calibration.h"
#include "core/rig/camera/rig_camera.h"
#include "core/rig/cell/cell_world.h"
#include "core/vision/calibration/belt_motion.h"
#include "core/vision/calibration/belt_plane.h"
#include "core/vision/calibration/intrinsics.h"
#include "core/vision/calibration/registration.h"

#include <QString>
#include <QStringList>

#include <cstdint>
#include <functional>

namespace deltapick::ui {

/// The wizard's pages, in chain order.
enum class WizardStep { Intrinsics, BeltPlane, BeltMotion, Registration, EndToEnd };
inline constexpr int kWizardStepCount = 5;

/// [m] held-out corner RMS that fails the belt-plane step (vision::calibrateBeltPlane's limit).
inline constexpr double kBeltPlaneLimit = 0.001;
/// [m] corner-displacement RMS that fails the belt-motion step (vision::calibrateBeltMotion's limit).
inline constexpr double kBeltMotionLimit = 0.002;

/// What the wizard calibrates, and the limits it judges by.
struct CalibrationSetup
{
    rig::CellParams cell;                ///< the cell: conveyor encoder and geometry
    rig::RigCameraSettings camera;       ///< the camera being calibrated
    rig::CommissioningSettings settings; ///< boards, view count, travel, touch noise, registration limit [m]
    std::uint64_t seed = 1;              ///< board placement and image noise of the first attempt of each step
    double maxEndToEndError = 0.002;     ///< [m] limit for every checked corner at the robot's axis
};

/// The chain's results up to and including a step.
struct CalibrationChain
{
    rig::CommissioningPlan plan;          ///< boards placed for the virtual rig (step 1 makes it)
    int viewsPlanned = 0;                 ///< hand-held views taken
    int viewsFound = 0;                   ///< of them, with the board found
    vision::IntrinsicsResult intrinsics;
    vision::BeltPlaneResult plane;
    vision::BeltMotionResult motion;
    double nominalFullSpeed = 0.0;        ///< [m/s] belt speed at full set-point by the conveyor's rating
    double measuredFullSpeed = 0.0;       ///< [m/s] the same speed as read from the encoder with the calibrated scale
    vision::RegistrationResult registration;
    rig::EndToEndCheck endToEnd;
};

/// Progress reports and cancellation requests between a step's worker and its page.
struct StepControl
{
    std::function<void(int done, int total)> progress; ///< called from the worker thread
    std::function<bool()> cancelled;                   ///< polled between frames
};

struct StepRun
{
    bool passed = false;     ///< the step's result is inside its limits
    bool cancelled = false;  ///< stopped on request (nothing to show)
    QString error;           ///< why it failed (empty when passed)
    QStringList warnings;    ///< e.g. fewer views than recommended, views without a board
    CalibrationChain chain;  ///< the input chain with this step's result filled in
};

/// Runs one step on `chain` (the results of the steps before it), with the noise `seed` of this attempt.
/// Never throws; a missing upstream step or bad input gives passed false and a message.
[[nodiscard]] StepRun runWizardStep(WizardStep step, const CalibrationSetup &setup, CalibrationChain chain,
                                    std::uint64_t seed, const StepControl &control);

/// Writes the four steps of a passed chain into the calibration store `directory` (created if
/// missing). First into a staging store inside it, which must load back for production
/// (rig::loadCellCalibration); only then into `directory` itself, one atomic file per step (earlier
/// files move to its history/). Returns an empty string on success, else the reason.
[[nodiscard]] QString saveCalibrationChain(const CalibrationSetup &setup, const CalibrationChain &chain,
                                           const QString &directory);

} // namespace deltapick::ui
