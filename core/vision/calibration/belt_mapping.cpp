#include "core/vision/calibration/belt_mapping.h"

#include <opencv2/calib3d.hpp>

#include <cmath>
#include <numbers>

namespace deltapick::vision {

BeltMapping::BeltMapping(const IntrinsicsCalibration &intrinsics, const BeltPlaneCalibration &plane,
                         const std::optional<BeltMotionCalibration> &motion)
{
    const cv::Vec3d z = plane.upNormal;
    cv::Vec3d x = motion ? motion->direction : cv::Vec3d(plane.rotation(0, 0), plane.rotation(1, 0), plane.rotation(2, 0));
    x -= x.dot(z) * z;
    x /= cv::norm(x);
    const cv::Vec3d y = z.cross(x);
    const cv::Vec3d origin = plane.beltPoint(plane.board.centre());
    m_camera.imageSize = intrinsics.imageSize;
    m_camera.cameraMatrix = intrinsics.cameraMatrix;
    m_camera.distortion = intrinsics.distortion;
    m_camera.rotation = cv::Matx33d(x[0], y[0], z[0], x[1], y[1], z[1], x[2], y[2], z[2]); // belt → camera
    m_camera.translation = origin;
    m_scale = motion ? motion->scale : 0.0;
}

cv::Matx33d BeltMapping::homography(double height) const
{
    const cv::Matx33d &r = m_camera.rotation;
    const cv::Vec3d t = m_camera.translation + height * cv::Vec3d(r(0, 2), r(1, 2), r(2, 2));
    const cv::Matx33d m(r(0, 0), r(0, 1), t[0], r(1, 0), r(1, 1), t[1], r(2, 0), r(2, 1), t[2]);
    return m_camera.cameraMatrix * m;
}

std::vector<cv::Point2d> BeltMapping::pixelsToBelt(const std::vector<cv::Point2d> &pixels, double height) const
{
    std::vector<cv::Point2d> out;
    if (pixels.empty())
        return out;
    std::vector<cv::Point2d> undistorted;
    cv::undistortPoints(pixels, undistorted, m_camera.cameraMatrix, m_camera.distortion, cv::noArray(),
                        m_camera.cameraMatrix,
                        cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 50, 1e-12));
    const cv::Matx33d inverse = homography(height).inv();
    for (const cv::Point2d &u : undistorted) {
        const cv::Vec3d b = inverse * cv::Vec3d(u.x, u.y, 1.0);
        out.emplace_back(b[0] / b[2], b[1] / b[2]);
    }
    return out;
}

cv::Point2d BeltMapping::pixelToBelt(const cv::Point2d &pixel, double height) const
{
    return pixelsToBelt({pixel}, height).front();
}

cv::Point2d BeltMapping::beltToPixel(const cv::Point3d &belt) const { return m_camera.project(belt); }

double BeltMapping::imageAngleToBelt(const cv::Point2d &pixel, double imageAngle, double height) const
{
    constexpr double step = 5.0; // [px] along the axis: long enough to average noise, short for distortion
    const cv::Point2d d(std::cos(imageAngle) * step, std::sin(imageAngle) * step);
    const std::vector<cv::Point2d> b = pixelsToBelt({pixel - d, pixel + d}, height);
    double a = std::atan2(b[1].y - b[0].y, b[1].x - b[0].x);
    while (a > std::numbers::pi / 2)
        a -= std::numbers::pi;
    while (a <= -std::numbers::pi / 2)
        a += std::numbers::pi;
    return a;
}

} // namespace deltapick::vision
