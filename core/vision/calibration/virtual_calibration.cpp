#include "core/vision/calibration/virtual_calibration.h"

#include <opencv2/calib3d.hpp>

#include <cmath>
#include <numbers>
#include <random>

namespace deltapick::vision {

cv::Matx33d rotationXYZ(double rx, double ry, double rz)
{
    cv::Matx33d x, y, z;
    cv::Rodrigues(cv::Vec3d(rx, 0, 0), x);
    cv::Rodrigues(cv::Vec3d(0, ry, 0), y);
    cv::Rodrigues(cv::Vec3d(0, 0, rz), z);
    return z * y * x;
}

ChessboardTarget boardInFrontOfCamera(const CameraModel &camera, const ChessboardSpec &spec,
                                      const cv::Matx33d &boardToCamera, const cv::Vec3d &centreInCamera)
{
    ChessboardTarget t;
    t.innerCorners = spec.innerCorners;
    t.squareSize = spec.squareSize;
    const cv::Vec3d centreBoard(spec.centre().x, spec.centre().y, 0.0);
    const cv::Vec3d originInCamera = centreInCamera - boardToCamera * centreBoard;
    const cv::Matx33d beltFromCamera = camera.rotation.t();
    t.rotation = beltFromCamera * boardToCamera;
    t.translation = beltFromCamera * (originInCamera - camera.translation);
    return t;
}

ChessboardTarget boardOnBelt(const ChessboardSpec &spec, double x, double y, double yaw, double thickness)
{
    ChessboardTarget t;
    t.innerCorners = spec.innerCorners;
    t.squareSize = spec.squareSize;
    t.rotation = rotationXYZ(0, 0, yaw);
    const cv::Vec3d centre(spec.centre().x, spec.centre().y, 0.0);
    t.translation = cv::Vec3d(x, y, thickness) - t.rotation * centre;
    return t;
}

std::vector<CalibrationView> planCalibrationViews(const CameraModel &cam, const ChessboardSpec &spec, int count,
                                                 std::uint64_t seed)
{
    constexpr double degree = std::numbers::pi / 180.0;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::vector<CalibrationView> views;
    const double fx = cam.cameraMatrix(0, 0), fy = cam.cameraMatrix(1, 1);
    const double cx = cam.cameraMatrix(0, 2), cy = cam.cameraMatrix(1, 2);
    for (int i = 0; i < count * 10 && int(views.size()) < count; ++i) {
        const double z = 0.6 + 0.1 * unit(rng);
        const int cell = i % 9;
        const double u = cx + (double(cell % 3) - 1.0) * 0.28 * cam.imageSize.width + 20.0 * unit(rng);
        const double v = cy + (double(cell / 3) - 1.0) * 0.24 * cam.imageSize.height + 20.0 * unit(rng);
        const cv::Vec3d centre((u - cx) / fx * z, (v - cy) / fy * z, z);
        const cv::Matx33d r = rotationXYZ(35 * degree * unit(rng), 35 * degree * unit(rng), 15 * degree * unit(rng));
        const ChessboardTarget board = boardInFrontOfCamera(cam, spec, r, centre);
        // Every corner and the white margin in view, as an operator makes sure.
        const double m = 1.8 * spec.squareSize;
        const double w = (spec.innerCorners.width - 1) * spec.squareSize;
        const double h = (spec.innerCorners.height - 1) * spec.squareSize;
        std::vector<cv::Point3d> corners;
        for (const cv::Point3d &c : {cv::Point3d(-m, -m, 0), cv::Point3d(w + m, -m, 0), cv::Point3d(-m, h + m, 0),
                                     cv::Point3d(w + m, h + m, 0)})
            corners.push_back(board.toBelt(c));
        bool inside = true;
        for (const cv::Point2d &p : cam.project(corners))
            inside = inside && p.x > 5 && p.y > 5 && p.x < cam.imageSize.width - 6 && p.y < cam.imageSize.height - 6;
        if (inside)
            views.push_back({board, seed * 1000 + std::uint64_t(i)});
    }
    return views;
}

cv::Mat renderCalibrationView(const SceneRenderer &renderer, const CalibrationView &view)
{
    RenderScene background;
    background.noiseSigma = 1.5;
    return renderer.render(background, view.renderSeed, view.board);
}

std::vector<cv::Mat> renderCalibrationViews(const SceneRenderer &renderer, const ChessboardSpec &spec, int count,
                                            std::uint64_t seed)
{
    std::vector<cv::Mat> images;
    for (const CalibrationView &view : planCalibrationViews(renderer.camera(), spec, count, seed))
        images.push_back(renderCalibrationView(renderer, view));
    return images;
}

cv::Mat renderBeltShot(const SceneRenderer &renderer, std::uint64_t seed, const VirtualCalibrationSettings &s, int shot)
{
    RenderScene belt;
    belt.noiseSigma = 1.5;
    return renderer.render(belt, seed + 1 + std::uint64_t(shot),
                           boardOnBelt(s.beltBoard, s.beltBoardCentre.x + shot * s.travel, s.beltBoardCentre.y,
                                       s.beltBoardYaw));
}

double beltShotCounts(const VirtualCalibrationSettings &s, int shot)
{
    return shot == 0 ? s.firstCounts : s.firstCounts + shot * s.travel / s.scale;
}

QString VirtualCalibration::error() const
{
    if (!intrinsics.ok)
        return QStringLiteral("intrinsics: %1").arg(intrinsics.error);
    if (!plane.ok)
        return QStringLiteral("belt plane: %1").arg(plane.error);
    if (!motion.ok)
        return QStringLiteral("belt motion: %1").arg(motion.error);
    return {};
}

VirtualCalibration calibrateVirtualRig(const SceneRenderer &renderer, std::uint64_t seed,
                                       const VirtualCalibrationSettings &s)
{
    VirtualCalibration r;
    r.boardCentre = s.beltBoardCentre;
    r.intrinsics = calibrateIntrinsicsFromImages(renderCalibrationViews(renderer, s.handBoard, s.views, seed), s.handBoard);
    if (!r.intrinsics.ok)
        return r;
    const cv::Mat first = renderBeltShot(renderer, seed, s, 0);
    const cv::Mat second = renderBeltShot(renderer, seed, s, 1);
    const CornerDetection c1 = findChessboard(first, s.beltBoard), c2 = findChessboard(second, s.beltBoard);
    if (!c1.found || !c2.found) {
        r.plane.error = c1.found ? c2.error : c1.error;
        return r;
    }
    r.plane = calibrateBeltPlane(r.intrinsics.calibration, c1.corners, s.beltBoard);
    if (!r.plane.ok)
        return r;
    r.motion = calibrateBeltMotion(r.intrinsics.calibration, r.plane.calibration,
                                   {{beltShotCounts(s, 0), c1.corners}, {beltShotCounts(s, 1), c2.corners}});
    return r;
}

} // namespace deltapick::vision
