#include "core/vision/camera_model.h"

#include <opencv2/calib3d.hpp>

#include <cmath>
#include <limits>

namespace deltapick::vision {

namespace {

cv::Matx33d rotX(double a)
{
    const double c = std::cos(a), s = std::sin(a);
    return {1, 0, 0, 0, c, -s, 0, s, c};
}
cv::Matx33d rotY(double a)
{
    const double c = std::cos(a), s = std::sin(a);
    return {c, 0, s, 0, 1, 0, -s, 0, c};
}
cv::Matx33d rotZ(double a)
{
    const double c = std::cos(a), s = std::sin(a);
    return {c, -s, 0, s, c, 0, 0, 0, 1};
}

} // namespace

CameraModel CameraModel::lookingDown(cv::Size imageSize, double fx, double fy, cv::Point2d principal,
                                     const cv::Vec<double, 5> &distortion, const cv::Vec3d &position,
                                     double tiltAcross, double tiltAlong, double yaw)
{
    // Columns: camera x, y, z axes in belt coordinates for a camera looking straight down.
    const cv::Matx33d straightDown{1, 0, 0, 0, -1, 0, 0, 0, -1};
    const cv::Matx33d beltFromCamera = rotZ(yaw) * rotY(tiltAlong) * rotX(tiltAcross) * straightDown;
    CameraModel m;
    m.imageSize = imageSize;
    m.cameraMatrix = cv::Matx33d(fx, 0, principal.x, 0, fy, principal.y, 0, 0, 1);
    m.distortion = distortion;
    m.rotation = beltFromCamera.t();
    m.translation = -(m.rotation * position);
    return m;
}

CameraModel CameraModel::rigDefault(cv::Size imageSize)
{
    const double scale = imageSize.width / 1280.0;
    const double f = 0.98 * imageSize.width;
    const cv::Point2d principal{(imageSize.width - 1) / 2.0 + 6.0 * scale, (imageSize.height - 1) / 2.0 - 4.0 * scale};
    const double degree = CV_PI / 180.0;
    return lookingDown(imageSize, f, f * 1.001, principal, {-0.12, 0.05, 4e-4, -3e-4, 0.0}, {0.0, 0.02, 0.9},
                       6.0 * degree, 3.0 * degree, 0.5 * degree);
}

cv::Vec3d CameraModel::position() const { return -(rotation.t() * translation); }

cv::Vec3d CameraModel::rvec() const
{
    cv::Vec3d r;
    cv::Rodrigues(rotation, r);
    return r;
}

std::vector<cv::Point2d> CameraModel::project(const std::vector<cv::Point3d> &beltPoints) const
{
    std::vector<cv::Point2d> pixels;
    if (beltPoints.empty())
        return pixels;
    cv::projectPoints(beltPoints, rvec(), translation, cameraMatrix, distortion, pixels);
    return pixels;
}

cv::Point2d CameraModel::project(const cv::Point3d &beltPoint) const { return project(std::vector{beltPoint}).front(); }

cv::Point3d CameraModel::pixelToPlane(const cv::Point2d &pixel, double z) const
{
    std::vector<cv::Point2d> in{pixel}, normalised;
    cv::undistortPoints(in, normalised, cameraMatrix, distortion, cv::noArray(), cv::noArray(),
                        cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 50, 1e-12));
    const cv::Vec3d ray = rotation.t() * cv::Vec3d(normalised[0].x, normalised[0].y, 1.0);
    const cv::Vec3d centre = position();
    if (std::abs(ray[2]) < 1e-12) {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        return {nan, nan, nan};
    }
    const double lambda = (z - centre[2]) / ray[2];
    const cv::Vec3d p = centre + lambda * ray;
    return {p[0], p[1], p[2]};
}

} // namespace deltapick::vision
