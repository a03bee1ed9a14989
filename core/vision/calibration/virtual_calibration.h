#pragma once
/// The calibration chain run on the virtual rig, as an integrator runs it on a real cell: chessboard views
/// held in front of the rendered camera (intrinsics), a board lying on the belt (belt plane), and the same
/// board after the belt moved it (belt direction and scale). Gives the virtual rig the calibration files
/// production needs, and the tests and benchmark a realistic pixel → belt mapping.

#include "core/vision/calibration/belt_motion.h"
#include "core/vision/calibration/belt_plane.h"
#include "core/vision/calibration/chessboard.h"
#include "core/vision/calibration/intrinsics.h"
#include "core/vision/render_scene.h"
#include "core/vision/scene_renderer.h"

#include <cstdint>
#include <vector>

namespace deltapick::vision {

/// Rotation R_z(rz) · R_y(ry) · R_x(rx).
[[nodiscard]] cv::Matx33d rotationXYZ(double rx, double ry, double rz);

/// A board whose centre sits at `centreInCamera` [m] with orientation `boardToCamera`, as a belt-frame target.
[[nodiscard]] ChessboardTarget boardInFrontOfCamera(const CameraModel &camera, const ChessboardSpec &spec,
                                                    const cv::Matx33d &boardToCamera, const cv::Vec3d &centreInCamera);

/// The board lying on the belt, printed side up: centre at belt (x, y) [m], turned `yaw` [rad] about z,
/// its surface `thickness` [m] above the belt.
[[nodiscard]] ChessboardTarget boardOnBelt(const ChessboardSpec &spec, double x, double y, double yaw,
                                           double thickness = 0.0);

/// `count` views of the board 0.5-0.7 m from the camera, tilted up to ±35°, spread over a 3 × 3 grid of
/// image regions, each wholly in view.
[[nodiscard]] std::vector<cv::Mat> renderCalibrationViews(const SceneRenderer &renderer, const ChessboardSpec &spec,
                                                          int count, std::uint64_t seed);

/// One hand-held view of renderCalibrationViews: where the board is held, and the image's noise seed.
struct CalibrationView
{
    ChessboardTarget board;        ///< pose in the belt frame
    std::uint64_t renderSeed = 0;  ///< sensor-noise seed of the view's image
};

/// The views renderCalibrationViews renders (same poses, same seeds), without rendering them; so a
/// caller can take them one at a time, as an operator holds the board.
[[nodiscard]] std::vector<CalibrationView> planCalibrationViews(const CameraModel &camera, const ChessboardSpec &spec,
                                                                int count, std::uint64_t seed);

/// The camera image (CV_8UC3) of one planned view, on the background renderCalibrationViews uses.
[[nodiscard]] cv::Mat renderCalibrationView(const SceneRenderer &renderer, const CalibrationView &view);

struct VirtualCalibrationSettings
{
    ChessboardSpec handBoard{{9, 6}, 0.02};  ///< held in front of the camera for the intrinsics
    int views = 15;
    ChessboardSpec beltBoard{{9, 6}, 0.035}; ///< laid on the belt
    cv::Point2d beltBoardCentre{-0.08, 0.01}; ///< [m] true belt position of the board centre in the first shot
    double beltBoardYaw = 0.07;               ///< [rad] not square to the belt, as in practice
    double travel = 0.16;                     ///< [m] belt travel between the two shots
    double scale = 2e-5;                      ///< [m/count] the rig's true conveyor scale
    double firstCounts = 10000.0;             ///< [counts] encoder at the first shot
};

struct VirtualCalibration
{
    IntrinsicsResult intrinsics;
    BeltPlaneResult plane;
    BeltMotionResult motion;
    cv::Point2d boardCentre;   ///< [m] true belt position of the calibrated belt frame's origin
    [[nodiscard]] bool ok() const { return intrinsics.ok && plane.ok && motion.ok; }
    [[nodiscard]] QString error() const;
};

/// Shot `shot` (0 or 1) of calibrateVirtualRig's belt board: the board at beltBoardCentre, carried
/// shot × travel [m] along the belt; the image calibrateVirtualRig takes with `seed`.
[[nodiscard]] cv::Mat renderBeltShot(const SceneRenderer &renderer, std::uint64_t seed,
                                     const VirtualCalibrationSettings &settings, int shot);
/// The encoder count [counts] at that shot: firstCounts + shot × travel / scale.
[[nodiscard]] double beltShotCounts(const VirtualCalibrationSettings &settings, int shot);

[[nodiscard]] VirtualCalibration calibrateVirtualRig(const SceneRenderer &renderer, std::uint64_t seed,
                                                     const VirtualCalibrationSettings &settings = {});

} // namespace deltapick::vision
