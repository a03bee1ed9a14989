#pragma once
/// Detections (pixels) → part observations in the belt frame, with each class's part height used in
/// the height-aware mapping (a part's top face is where the camera sees it).

#include "core/vision/calibration/belt_mapping.h"
#include "core/vision/detection_types.h"

#include <Eigen/Geometry>

#include <opencv2/core.hpp>

#include <vector>

namespace deltapick::vision {

struct PartObservation
{
    int classIndex = -1;
    cv::Point2d position;     ///< [m] top-face centre in the belt frame (x, y)
    double height = 0.0;      ///< [m] top face above the belt (from the class)
    double angle = 0.0;       ///< [rad] long axis in the belt frame, (−π/2, π/2]
    double aspect = 0.0;      ///< long / short side (≈ 1: the angle is meaningless, e.g. a disc)
    std::size_t detection = 0; ///< index of the detection it came from
};

/// Detections of a class with a nominal size (ColourClass::partLength) whose rectangle on the belt is
/// larger than it allows are left out and counted in `oversize` (two parts of one colour touching).
[[nodiscard]] std::vector<PartObservation> locateParts(const BeltMapping &mapping,
                                                       const std::vector<Detection> &detections,
                                                       const DetectorParams &params, std::size_t *oversize = nullptr);

/// A belt-frame point [m] in the robot base frame [m], with the registration's transform.
[[nodiscard]] Eigen::Vector3d beltToRobot(const Eigen::Isometry3d &robotFromBelt, const cv::Point2d &belt, double height);

} // namespace deltapick::vision
