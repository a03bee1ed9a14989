#pragma once
/// Commissioning the virtual cell as an integrator does it on a real one, and loading the result for
/// production.
///
/// commissionVirtualCell() runs the four steps of the calibration chain and writes them into a
/// vision::CalibrationStore directory:
///  1-3. intrinsics (a hand-held board in front of the camera), belt plane (a board lying on the belt
///       below the camera) and belt motion (the same board after the belt carried it `travel`), with
///       vision::calibrateVirtualRig on the true camera's renderer and the conveyor's true scale
///       1 / countsPerMetre;
///  4.   registration by simulated tool touches: inner corners of the belt board are located by the
///       camera (the belt-plane step's detected corners mapped into the calibrated belt frame), carried
///       by the belt into the robot's reach at two belt stops (ΔE counts; marks within ±0.25 m of the
///       robot axis along the belt and ±0.1 m across), and touched with the tool: calibrated side
///       p_cal + s_est·ΔE·x̂, robot side BeltGeometry::toRobot(p_true + s_true·ΔE·x̂) + a touch error
///       N(0, σ) per axis. Five touches are fitted (vision::registerBeltToRobot), three validate.
/// The calibrated belt frame (origin at the board centre as it lay for the belt-plane step, x along
/// travel as measured) differs from the rig's belt frame; the product only ever uses the calibrated one.
///
/// Run time on one core (640×480, 15 views): under 1 s, well under the 10 s limit; most of it is
/// rendering the hand-held views and finding their corners (measured by tests/rigcamera).

#include "core/rig/camera/rig_camera.h"
#include "core/rig/cell/cell_world.h"
#include "core/vision/calibration/belt_mapping.h"
#include "core/vision/calibration/calibration_store.h"
#include "core/vision/calibration/chessboard.h"
#include "core/vision/calibration/registration.h"
#include "core/vision/calibration/virtual_calibration.h"

#include <QString>
#include <QStringList>

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

namespace deltapick::rig {

struct CommissioningSettings
{
    int intrinsicsViews = 15;                          ///< hand-held board views (≥ 10, the intrinsics step's minimum)
    vision::ChessboardSpec handBoard{{9, 6}, 0.02};    ///< held in front of the camera
    vision::ChessboardSpec beltBoard{{9, 6}, 0.025};   ///< laid on the belt; must fit the view at both shots
    double beltBoardYaw = 0.07;                        ///< [rad] not square to the belt, as in practice
    double travel = 0.12;                              ///< [m] belt travel between the two belt shots (≥ 0.05)
    double stopOffset = 0.10;                          ///< [m] the board centre stops this far up- and downstream of the robot axis
    double touchNoise = 0.0002;                        ///< [m] standard deviation of a tool touch, per axis
    double maxRegistrationResidual = 0.001;            ///< [m] registration (and validation) RMS that fails the step
};

struct RigCalibrationResult
{
    bool ok = false;
    QString error;                  ///< why it failed (empty when ok)
    QStringList warnings;           ///< from the steps (e.g. fewer intrinsics views than recommended)
    QString configHash;             ///< camera configuration the steps were made for
    vision::IntrinsicsCalibration intrinsics;
    vision::BeltPlaneCalibration plane;
    vision::BeltMotionCalibration motion;
    std::optional<vision::BeltMapping> mapping;  ///< pixel ↔ calibrated belt frame (set when ok)
    vision::RegistrationCalibration registration; ///< calibrated belt frame → robot base frame
    double intrinsicsRmsPx = 0.0;   ///< [px] intrinsics reprojection RMS
    double beltPlaneRmsMm = 0.0;    ///< [mm] belt-plane held-out corners
    double registrationRmsMm = 0.0; ///< [mm] registration fit points
    double leaveOneOutRmsMm = 0.0;  ///< [mm] fit points each predicted without itself
    double validationRmsMm = 0.0;   ///< [mm] touched points kept out of the fit
    double seconds = 0.0;           ///< [s] wall time of the call
};

/// The camera-configuration hash the store keeps with each step for these settings: "rigcam-W×H-" and
/// the first 16 hex digits of a SHA-256 over the camera's geometry (image size, K, distortion, pose).
/// Frame rate, exposure, noise and lighting do not change the geometry and are not part of it.
[[nodiscard]] QString cameraConfigHash(const RigCameraSettings &camera);

/// Commissions the cell (see above) into `storeDirectory` (created if missing; earlier files move to
/// its history/). Deterministic for a seed. Fails with a message naming the problem: invalid camera
/// settings, no belt encoder, a board that does not fit the view, a robot the marks cannot reach, or a
/// calibration step that failed.
[[nodiscard]] RigCalibrationResult commissionVirtualCell(const CellParams &cell, const RigCameraSettings &camera,
                                                         const QString &storeDirectory, std::uint64_t seed,
                                                         const CommissioningSettings &settings = {});

// commissionVirtualCell's steps one at a time (the calibration wizard runs them so, in a worker thread).
// With the same seed and settings they give exactly its results:
//   plan = planCommissioning(cell, camera, settings); renderer = vision::SceneRenderer(camera.camera);
//   1. intrinsics: vision::planCalibrationViews(camera.camera, plan.boards.handBoard, plan.boards.views, seed),
//      each view rendered (vision::renderCalibrationView), its corners found, vision::calibrateIntrinsics;
//   2. belt plane: vision::renderBeltShot(renderer, seed, plan.boards, 0), corners, vision::calibrateBeltPlane;
//   3. belt motion: shot 1 likewise, vision::calibrateBeltMotion with vision::beltShotCounts;
//   4. registration: simulateRegistrationTouches, vision::registerBeltToRobot(fit, validation,
//      settings.maxRegistrationResidual).

/// The inputs checked and the boards placed for steps 1-3.
struct CommissioningPlan
{
    bool ok = false;
    QString error;                          ///< the problem, naming the field and value (empty when ok)
    vision::VirtualCalibrationSettings boards; ///< hand-held views, belt board, travel, true scale [m/count]
};

/// Checks the inputs as commissionVirtualCell does, except that any view count 0..60 is accepted (the
/// intrinsics step itself refuses fewer than it needs), and places the belt board under the camera.
[[nodiscard]] CommissioningPlan planCommissioning(const CellParams &cell, const RigCameraSettings &camera,
                                                  const CommissioningSettings &settings = {});

/// Step 4's simulated tool touches (see the top of this file).
struct RegistrationTouches
{
    bool ok = false;
    QString error;                          ///< a corner not located, or a mark the robot cannot reach
    std::vector<vision::PointPair> fit;        ///< five touches to fit
    std::vector<vision::PointPair> validation; ///< three touches kept out of the fit
};

/// The touches on the belt board of `boards` whose corners the belt-plane step found in `plane`
/// (imagePoints), located through `mapping` (intrinsics + plane + motion), the robot side from the true
/// cell with the touch noise of `settings`.
[[nodiscard]] RegistrationTouches simulateRegistrationTouches(const CellParams &cell, const RigCameraSettings &camera,
                                                              const vision::VirtualCalibrationSettings &boards,
                                                              const vision::BeltPlaneCalibration &plane,
                                                              const vision::BeltMapping &mapping, std::uint64_t seed,
                                                              const CommissioningSettings &settings = {});

/// The end-to-end check of a commissioned chain at the robot.
struct EndToEndCheck
{
    bool ok = false;          ///< ran and every corner's error ≤ the limit
    QString error;            ///< why not (empty when ok)
    int points = 0;           ///< corners checked
    double deltaCounts = 0.0; ///< [counts] encoder travel that carried the board to the robot's axis
    double rmsMm = 0.0;       ///< [mm] RMS error at the robot's axis
    double maxMm = 0.0;       ///< [mm] largest error at the robot's axis
};

/// The belt board laid somewhere new (centred under the optical axis, turned by −beltBoardYaw), its image
/// rendered (noise seed + 3) and its corners found; each corner is mapped into the calibrated belt frame,
/// carried by the encoder (the board's centre to the robot's axis) with the calibrated scale, and into
/// the robot frame with the registration, and compared with where that corner really is then. Fails
/// when an error exceeds `maxError` [m], the board is not found, or the robot's axis is upstream of it.
[[nodiscard]] EndToEndCheck checkEndToEnd(const CellParams &cell, const RigCameraSettings &camera,
                                          const vision::BeltMapping &mapping,
                                          const vision::RegistrationCalibration &registration, std::uint64_t seed,
                                          const CommissioningSettings &settings = {}, double maxError = 0.002);

/// Loads a commissioned cell for production: refuses (ok false, the store's messages in `error`) when
/// any step is missing, corrupt, too old, made for another camera configuration or built on another
/// upstream step (vision::CalibrationStore::check()).
[[nodiscard]] RigCalibrationResult loadCellCalibration(const QString &storeDirectory, const QString &cameraConfigHash);

/// The calibrated-belt-frame x range [m] (min, max) seen over the whole image height at `height` [m]
/// above the belt: from the image edge the belt enters by to the one it leaves by (the tracker's
/// viewMinX / viewMaxX). (NaN, NaN) for an empty image size.
[[nodiscard]] std::pair<double, double> viewRangeAlongBelt(const vision::BeltMapping &mapping, cv::Size image,
                                                           double height);

} // namespace deltapick::rig
