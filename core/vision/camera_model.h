#pragma once
/// A pinhole camera with OpenCV's 5-coefficient lens distortion, placed in the belt frame.
///
/// Belt frame (used by the whole vision core): fixed to the conveyor structure (it does not move with the
/// belt), origin on the belt surface, x along the direction of travel, z up, y = z × x (to the left when
/// looking downstream). Units: metres and radians. The camera frame is OpenCV's: x right, y down in the
/// image, z along the optical axis. Pixel coordinates: origin at the centre of the top-left pixel.

#include <opencv2/core.hpp>

#include <vector>

namespace deltapick::vision {

struct CameraModel
{
    cv::Size imageSize{1280, 720};          ///< [px]
    cv::Matx33d cameraMatrix = cv::Matx33d::eye(); ///< K: fx, fy, cx, cy [px]
    cv::Vec<double, 5> distortion{0, 0, 0, 0, 0}; ///< k1, k2, p1, p2, k3 (OpenCV model)
    cv::Matx33d rotation = cv::Matx33d::eye(); ///< R_cb: belt → camera
    cv::Vec3d translation{0, 0, 1};          ///< t_cb [m]: belt origin in camera coordinates

    /// A camera above the belt looking down: image +x along belt +x (travel to the right), image +y
    /// along belt −y. `position` is the optical centre in the belt frame [m]; the view is then rotated
    /// about the belt x axis by `tiltAcross`, about the belt y axis by `tiltAlong` and about z by `yaw` [rad].
    [[nodiscard]] static CameraModel lookingDown(cv::Size imageSize, double fx, double fy, cv::Point2d principal,
                                                 const cv::Vec<double, 5> &distortion, const cv::Vec3d &position,
                                                 double tiltAcross, double tiltAlong, double yaw);

    /// The virtual rig's reference camera for an image size: 0.9 m above the belt centre line, tilted
    /// 6° across and 3° along the belt, focal length 0.98 × width [px], moderate barrel distortion.
    /// About 0.72 mm/px at 1280×720 and 1.44 mm/px at 640×480.
    [[nodiscard]] static CameraModel rigDefault(cv::Size imageSize);

    [[nodiscard]] cv::Vec3d position() const;   ///< optical centre in the belt frame [m]
    [[nodiscard]] cv::Vec3d rvec() const;       ///< Rodrigues vector of `rotation`

    /// Belt-frame points [m] → distorted pixel coordinates [px].
    [[nodiscard]] std::vector<cv::Point2d> project(const std::vector<cv::Point3d> &beltPoints) const;
    [[nodiscard]] cv::Point2d project(const cv::Point3d &beltPoint) const;

    /// The belt-frame point [m] at height `z` [m] seen at pixel `pixel` (distortion removed, ray
    /// intersected with the plane z = const). Returns NaNs for a ray parallel to the plane.
    [[nodiscard]] cv::Point3d pixelToPlane(const cv::Point2d &pixel, double z) const;
};

} // namespace deltapick::vision
