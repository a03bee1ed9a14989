#pragma once
/// Step 4: belt frame → robot base frame, a rigid transform fitted with Eigen::umeyama (no scaling) to
/// points known in both: board corners (or marks) located by the camera in the belt frame, carried by
/// the belt into the robot's reach (their belt-frame position shifted by s·ΔE along x), and touched with
/// the tool. At least 3 non-collinear points; 4-6 spread over the pick area are better. The residual is
/// the registration accuracy; with 4 or more points a leave-one-out figure is also reported, and points
/// kept out of the fit are reported separately as the validation.

#include "core/vision/calibration/validation_report.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <QString>

#include <vector>

namespace deltapick::vision {

struct PointPair
{
    Eigen::Vector3d belt;   ///< [m] in the belt frame (at the encoder count of the touch)
    Eigen::Vector3d robot;  ///< [m] tool centre point in the robot base frame when touching it
};

struct RegistrationCalibration
{
    Eigen::Isometry3d robotFromBelt = Eigen::Isometry3d::Identity();
    ValidationReport residual;      ///< [m] fit points
    ValidationReport leaveOneOut;   ///< [m] each fit point predicted by a fit without it (≥ 4 points)
    ValidationReport validation;    ///< [m] held-out points, not used for fitting
    // Inputs
    std::vector<PointPair> fitPoints;
    std::vector<PointPair> validationPoints;
};

struct RegistrationResult
{
    bool ok = false;
    QString error;
    RegistrationCalibration calibration;
};

/// `maxResidual` [m]: a larger RMS on the fit (or validation) points fails the step.
[[nodiscard]] RegistrationResult registerBeltToRobot(const std::vector<PointPair> &fitPoints,
                                                     const std::vector<PointPair> &validationPoints = {},
                                                     double maxResidual = 0.001);

} // namespace deltapick::vision
