#include "core/vision/calibration/belt_plane.h"

#include <opencv2/calib3d.hpp>

#include <cmath>

namespace deltapick::vision {

namespace {

struct Pose
{
    cv::Matx33d rotation;
    cv::Vec3d translation;
};

bool solveBoardPose(const IntrinsicsCalibration &in, const std::vector<cv::Point3f> &object,
                    const std::vector<cv::Point2f> &image, Pose &pose)
{
    cv::Vec3d rvec, tvec;
    if (!cv::solvePnP(object, image, in.cameraMatrix, in.distortion, rvec, tvec, false, cv::SOLVEPNP_IPPE))
        return false;
    cv::solvePnPRefineLM(object, image, in.cameraMatrix, in.distortion, rvec, tvec);
    cv::Matx33d r;
    cv::Rodrigues(rvec, r);
    pose = {r, tvec};
    return true;
}

/// Board-frame point [m] seen at a normalised image point, on the board plane of `pose`.
cv::Point2d onBoard(const Pose &pose, const cv::Point2d &normalised)
{
    const cv::Vec3d ray(normalised.x, normalised.y, 1.0);
    const cv::Vec3d n(pose.rotation(0, 2), pose.rotation(1, 2), pose.rotation(2, 2));
    const double lambda = n.dot(pose.translation) / n.dot(ray);
    const cv::Vec3d local = pose.rotation.t() * (lambda * ray - pose.translation);
    return {local[0], local[1]};
}

std::vector<double> mappingErrors(const Pose &pose, const std::vector<cv::Point2d> &normalised,
                                  const std::vector<cv::Point3f> &object, const std::vector<std::size_t> &which)
{
    std::vector<double> errors;
    for (std::size_t i : which) {
        const cv::Point2d p = onBoard(pose, normalised[i]);
        errors.push_back(std::hypot(p.x - double(object[i].x), p.y - double(object[i].y)));
    }
    return errors;
}

} // namespace

std::vector<cv::Point2d> normalisePixels(const IntrinsicsCalibration &intrinsics, const std::vector<cv::Point2d> &pixels)
{
    std::vector<cv::Point2d> normalised;
    if (pixels.empty())
        return normalised;
    cv::undistortPoints(pixels, normalised, intrinsics.cameraMatrix, intrinsics.distortion, cv::noArray(), cv::noArray(),
                        cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 50, 1e-12));
    return normalised;
}

cv::Vec3d BeltPlaneCalibration::intersect(const cv::Point2d &normalised, double heightAboveBelt) const
{
    const cv::Vec3d ray(normalised.x, normalised.y, 1.0);
    // Plane: points X with upNormal·X = upNormal·beltOrigin + height.
    const double d = upNormal.dot(beltPoint({0, 0})) + heightAboveBelt;
    const double lambda = d / upNormal.dot(ray);
    return lambda * ray;
}

cv::Vec3d BeltPlaneCalibration::beltPoint(const cv::Point2d &boardXY) const
{
    return rotation * cv::Vec3d(boardXY.x, boardXY.y, 0.0) + translation - boardThickness * upNormal;
}

BeltPlaneResult calibrateBeltPlane(const IntrinsicsCalibration &intrinsics, const std::vector<cv::Point2f> &corners,
                                   const ChessboardSpec &board, double boardThickness, double maxResidual)
{
    BeltPlaneResult result;
    const std::vector<cv::Point3f> object = board.objectPoints();
    if (corners.size() != object.size()) {
        result.error = QStringLiteral("%1 corners given, the %2×%3 board has %4")
                           .arg(corners.size()).arg(board.innerCorners.width).arg(board.innerCorners.height)
                           .arg(object.size());
        return result;
    }
    if (intrinsics.imageSize.area() <= 0) {
        result.error = QStringLiteral("the intrinsics step is missing: calibrate the camera first");
        return result;
    }
    std::vector<cv::Point2d> pixels(corners.begin(), corners.end());
    const std::vector<cv::Point2d> normalised = normalisePixels(intrinsics, pixels);

    // Held-out validation: fit on one colour of the corner checkerboard, measure the other.
    std::vector<std::size_t> fitIdx, testIdx;
    const int cols = board.innerCorners.width;
    for (std::size_t i = 0; i < object.size(); ++i)
        ((int(i) % cols + int(i) / cols) % 2 == 0 ? fitIdx : testIdx).push_back(i);
    std::vector<cv::Point3f> fitObject;
    std::vector<cv::Point2f> fitImage;
    for (std::size_t i : fitIdx) {
        fitObject.push_back(object[i]);
        fitImage.push_back(corners[i]);
    }
    Pose partial, full;
    if (!solveBoardPose(intrinsics, fitObject, fitImage, partial) || !solveBoardPose(intrinsics, object, corners, full)) {
        result.error = QStringLiteral("solvePnP (IPPE) found no board pose: are the corners from this camera?");
        return result;
    }
    BeltPlaneCalibration &c = result.calibration;
    c.rotation = full.rotation;
    c.translation = full.translation;
    const cv::Vec3d n(full.rotation(0, 2), full.rotation(1, 2), full.rotation(2, 2));
    c.upNormal = n.dot(full.translation) < 0 ? n : -n; // the camera (origin) is on the upper side
    c.boardThickness = boardThickness;
    c.board = board;
    c.imagePoints = corners;
    c.heldOut = ValidationReport::fromErrors(mappingErrors(partial, normalised, object, testIdx));
    std::vector<std::size_t> all(object.size());
    for (std::size_t i = 0; i < all.size(); ++i)
        all[i] = i;
    c.residual = ValidationReport::fromErrors(mappingErrors(full, normalised, object, all));

    std::vector<cv::Point2f> reprojected;
    cv::Vec3d rvec;
    cv::Rodrigues(full.rotation, rvec);
    cv::projectPoints(object, rvec, full.translation, intrinsics.cameraMatrix, intrinsics.distortion, reprojected);
    double sum2 = 0.0;
    for (std::size_t i = 0; i < corners.size(); ++i) {
        const cv::Point2f d = reprojected[i] - corners[i];
        sum2 += double(d.x * d.x + d.y * d.y);
    }
    c.reprojectionRms = std::sqrt(sum2 / double(corners.size()));
    if (c.heldOut.rms > maxResidual) {
        result.error = QStringLiteral("belt plane validation error %1 exceeds %2 mm: board not flat, or the "
                                      "intrinsics do not match this camera")
                           .arg(c.heldOut.summaryMm())
                           .arg(maxResidual * 1e3, 0, 'f', 2);
        return result;
    }
    result.ok = true;
    return result;
}

} // namespace deltapick::vision
