#include "core/vision/calibration/belt_motion.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace deltapick::vision {

namespace {

std::vector<cv::Vec3d> onBelt(const IntrinsicsCalibration &intrinsics, const BeltPlaneCalibration &plane,
                              const std::vector<cv::Point2f> &corners)
{
    const std::vector<cv::Point2d> pixels(corners.begin(), corners.end());
    std::vector<cv::Vec3d> points;
    for (const cv::Point2d &n : normalisePixels(intrinsics, pixels))
        points.push_back(plane.intersect(n, plane.boardThickness));
    return points;
}

cv::Vec3d mean(const std::vector<cv::Vec3d> &points)
{
    cv::Vec3d m(0, 0, 0);
    for (const cv::Vec3d &p : points)
        m += p;
    return m / double(points.size());
}

double displacementResidual(const std::vector<cv::Vec3d> &a, const std::vector<cv::Vec3d> &b, const cv::Vec3d &d)
{
    double sum2 = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        const cv::Vec3d e = (b[i] - a[i]) - d;
        sum2 += e.dot(e);
    }
    return std::sqrt(sum2 / double(a.size()));
}

} // namespace

BeltMotionResult calibrateBeltMotion(const IntrinsicsCalibration &intrinsics, const BeltPlaneCalibration &plane,
                                     const std::vector<BeltShot> &shots, double minTravel)
{
    BeltMotionResult result;
    if (shots.size() < 2) {
        result.error = QStringLiteral("%1 shot(s): two shots of the board at two conveyor positions are needed")
                           .arg(shots.size());
        return result;
    }
    const std::size_t perShot = std::size_t(plane.board.innerCorners.area());
    std::vector<std::vector<cv::Vec3d>> points;
    for (std::size_t k = 0; k < shots.size(); ++k) {
        if (shots[k].corners.size() != perShot) {
            result.error = QStringLiteral("shot %1 has %2 corners, the board has %3").arg(k).arg(shots[k].corners.size()).arg(perShot);
            return result;
        }
        points.push_back(onBelt(intrinsics, plane, shots[k].corners));
    }
    BeltMotionCalibration &c = result.calibration;
    c.shots = shots;
    cv::Vec3d direction(0, 0, 0);
    double residual2 = 0.0;
    const int cols = plane.board.innerCorners.width;
    for (std::size_t k = 0; k + 1 < shots.size(); ++k) {
        const double dE = shots[k + 1].counts - shots[k].counts;
        if (dE == 0.0) {
            result.error = QStringLiteral("shots %1 and %2 have the same encoder count %3").arg(k).arg(k + 1).arg(shots[k].counts);
            return result;
        }
        const cv::Vec3d d = mean(points[k + 1]) - mean(points[k]);
        const double travel = cv::norm(d);
        if (travel < minTravel) {
            result.error = QStringLiteral("the board moved %1 mm between shots %2 and %3; move the belt at least %4 mm")
                               .arg(travel * 1e3, 0, 'f', 1).arg(k).arg(k + 1).arg(minTravel * 1e3, 0, 'f', 0);
            return result;
        }
        c.pairScales.push_back(travel / std::abs(dE));
        direction += d * (1.0 / dE); // weight by travel per count, sign: direction of increasing counts
        // Per-corner displacements; a board seen turned half-way lists its corners in reverse.
        std::vector<cv::Vec3d> reversed(points[k + 1].rbegin(), points[k + 1].rend());
        const double straight = displacementResidual(points[k], points[k + 1], d);
        const double flipped = displacementResidual(points[k], reversed, d);
        const std::vector<cv::Vec3d> &next = flipped < straight ? reversed : points[k + 1];
        residual2 += std::pow(std::min(straight, flipped), 2);
        const cv::Vec3d axisA = points[k][std::size_t(cols - 1)] - points[k][0];
        const cv::Vec3d axisB = next[std::size_t(cols - 1)] - next[0];
        const double cosine = axisA.dot(axisB) / (cv::norm(axisA) * cv::norm(axisB));
        c.rotation = std::max(c.rotation, std::acos(std::clamp(cosine, -1.0, 1.0)));
    }
    // Keep the direction in the belt plane.
    direction -= direction.dot(plane.upNormal) * plane.upNormal;
    c.direction = direction / cv::norm(direction);
    double sum = 0.0;
    for (double s : c.pairScales)
        sum += s;
    c.scale = sum / double(c.pairScales.size());
    double var = 0.0;
    for (double s : c.pairScales)
        var += (s - c.scale) * (s - c.scale);
    c.scaleSpread = c.pairScales.size() > 1 ? std::sqrt(var / double(c.pairScales.size() - 1)) / c.scale : 0.0;
    c.residual = std::sqrt(residual2 / double(shots.size() - 1));
    if (c.rotation > std::numbers::pi / 180.0)
        result.warnings << QStringLiteral("the board turned %1° between shots: it slid on the belt; repeat")
                               .arg(c.rotation * 180.0 / std::numbers::pi, 0, 'f', 2);
    if (c.scaleSpread > 0.005)
        result.warnings << QStringLiteral("conveyor scale varies by %1 % between shots: belt slip or encoder "
                                          "slip on the drive roller")
                               .arg(100.0 * c.scaleSpread, 0, 'f', 2);
    if (c.residual > 0.002) {
        result.error = QStringLiteral("corner displacements disagree by %1 mm RMS: the board slid or the shots "
                                      "do not show the same board")
                           .arg(c.residual * 1e3, 0, 'f', 2);
        return result;
    }
    result.ok = true;
    return result;
}

} // namespace deltapick::vision
