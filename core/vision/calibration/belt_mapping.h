#pragma once
/// Pixel ↔ belt frame, from the calibration chain (intrinsics + belt plane [+ belt motion]).
///
/// Belt frame as everywhere in core/vision: fixed to the conveyor; origin on the belt surface at the
/// centre of the chessboard as it lay for the belt-plane step; z up (towards the camera); x along the
/// direction of travel found by the belt-motion step (without it: along the board's rows, a 180°
/// ambiguity); y = z × x. Units: metres.
///
/// Height-aware mapping: a point at height h above the belt maps through
///   H_h = K [r₁ r₂ (t + h r₃)]   (belt (X, Y, 1) → undistorted pixel),
/// where [r₁ r₂ r₃] and t are the belt frame's axes and origin in camera coordinates. Using H₀ for a part
/// of height h misplaces it by r·h / (Z_c − h) (r = distance off the optical axis).

#include "core/vision/calibration/belt_motion.h"
#include "core/vision/calibration/belt_plane.h"
#include "core/vision/calibration/intrinsics.h"
#include "core/vision/camera_model.h"

#include <opencv2/core.hpp>

#include <optional>
#include <vector>

namespace deltapick::vision {

class BeltMapping
{
public:
    BeltMapping(const IntrinsicsCalibration &intrinsics, const BeltPlaneCalibration &plane,
                const std::optional<BeltMotionCalibration> &motion = std::nullopt);

    /// Belt-frame (x, y) [m] of the point at height `height` [m] seen at pixel `pixel` (distorted).
    [[nodiscard]] cv::Point2d pixelToBelt(const cv::Point2d &pixel, double height) const;
    [[nodiscard]] std::vector<cv::Point2d> pixelsToBelt(const std::vector<cv::Point2d> &pixels, double height) const;
    /// Belt-frame point [m] → distorted pixel.
    [[nodiscard]] cv::Point2d beltToPixel(const cv::Point3d &belt) const;
    /// Direction [rad] in the belt frame of an image direction `imageAngle` [rad] at `pixel`, for a
    /// part top at `height`, normalised to (−π/2, π/2] (a part's long axis has no sign).
    [[nodiscard]] double imageAngleToBelt(const cv::Point2d &pixel, double imageAngle, double height) const;

    /// H_h (see above), belt metres → undistorted pixels.
    [[nodiscard]] cv::Matx33d homography(double height) const;
    /// The calibrated camera expressed as a CameraModel in this belt frame.
    [[nodiscard]] const CameraModel &camera() const { return m_camera; }
    /// [m/count], 0 without the belt-motion step.
    [[nodiscard]] double conveyorScale() const { return m_scale; }

private:
    CameraModel m_camera;
    double m_scale = 0.0;
};

} // namespace deltapick::vision
