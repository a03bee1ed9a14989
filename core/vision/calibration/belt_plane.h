#pragma once
/// Step 2: the belt plane, from one image of the chessboard lying flat on the belt. The board's pose
/// comes from solvePnP with SOLVEPNP_IPPE (the planar-target solver) on the undistorted corners, refined
/// by Levenberg-Marquardt. With it, every pixel maps to the belt at any height (belt_mapping.h).
/// The fit is validated on corners it did not use: a checkerboard half of the corners is fitted, the
/// other half measured in mm; the stored pose is then fitted on all corners.

#include "core/vision/calibration/chessboard.h"
#include "core/vision/calibration/intrinsics.h"
#include "core/vision/calibration/validation_report.h"

#include <opencv2/core.hpp>

#include <QString>

#include <vector>

namespace deltapick::vision {

struct BeltPlaneCalibration
{
    cv::Matx33d rotation = cv::Matx33d::eye(); ///< board → camera
    cv::Vec3d translation{0, 0, 1};            ///< [m] board origin (first corner) in camera coordinates
    cv::Vec3d upNormal{0, 0, -1};              ///< belt normal in camera coordinates, pointing at the camera
    double boardThickness = 0.0;               ///< [m] board surface above the belt
    double reprojectionRms = 0.0;              ///< [px] corners reprojected with the pose
    ValidationReport residual;                 ///< [m] all corners mapped onto the plane vs their true position
    ValidationReport heldOut;                  ///< [m] corners not used in the validation fit
    // Inputs
    ChessboardSpec board;
    std::vector<cv::Point2f> imagePoints;      ///< [px]

    /// The belt-plane point [m, camera coordinates] seen at an undistorted normalised image point.
    [[nodiscard]] cv::Vec3d intersect(const cv::Point2d &normalised, double heightAboveBelt) const;
    /// Origin of the board plane [m, camera coordinates] lowered by the board thickness onto the belt.
    [[nodiscard]] cv::Vec3d beltPoint(const cv::Point2d &boardXY) const;
};

struct BeltPlaneResult
{
    bool ok = false;
    QString error;
    BeltPlaneCalibration calibration;
};

/// `maxResidual` [m]: a larger RMS mapping error on the held-out corners fails the step.
[[nodiscard]] BeltPlaneResult calibrateBeltPlane(const IntrinsicsCalibration &intrinsics,
                                                 const std::vector<cv::Point2f> &corners, const ChessboardSpec &board,
                                                 double boardThickness = 0.0, double maxResidual = 0.001);

/// Undistorted normalised image coordinates of pixels (distortion removed, K⁻¹ applied).
[[nodiscard]] std::vector<cv::Point2d> normalisePixels(const IntrinsicsCalibration &intrinsics,
                                                       const std::vector<cv::Point2d> &pixels);

} // namespace deltapick::vision
