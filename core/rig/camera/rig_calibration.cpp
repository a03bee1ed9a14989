#include "core/rig/camera/rig_calibration.h"

#include "core/vision/scene_renderer.h"

#include <QCryptographicHash>
#include <QDir>
#include <QElapsedTimer>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace deltapick::rig {

namespace {

/// Standard normal variate from the generator's raw output (Box-Muller), identical on every platform.
double standardNormal(std::mt19937_64 &rng)
{
    constexpr double unit = 1.0 / 9007199254740992.0; // 2⁻⁵³
    const double u1 = (double(rng() >> 11) + 1.0) * unit; // (0, 1]
    const double u2 = double(rng() >> 11) * unit;         // [0, 1)
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

/// True when the board with its white margin lies inside the image (5 px in) at its pose.
bool boardInView(const vision::CameraModel &camera, const vision::ChessboardTarget &board)
{
    const double m = (1.0 + board.margin) * board.squareSize;
    const double w = (board.innerCorners.width - 1) * board.squareSize;
    const double h = (board.innerCorners.height - 1) * board.squareSize;
    std::vector<cv::Point3d> outline;
    for (const cv::Point3d &c : {cv::Point3d(-m, -m, 0), cv::Point3d(w + m, -m, 0), cv::Point3d(-m, h + m, 0),
                                 cv::Point3d(w + m, h + m, 0)})
        outline.push_back(board.toBelt(c));
    for (const cv::Point2d &p : camera.project(outline))
        if (!(p.x > 5 && p.y > 5 && p.x < camera.imageSize.width - 6 && p.y < camera.imageSize.height - 6))
            return false;
    return true;
}

QString settingsProblem(const CellParams &cell, const CommissioningSettings &s, int minViews)
{
    const ConveyorEncoderParams &encoder = cell.conveyor.encoder;
    if (!encoder.fitted)
        return QStringLiteral("cell.conveyor.encoder.fitted is false: the registration carries marks by encoder counts");
    if (!std::isfinite(encoder.countsPerMetre) || encoder.countsPerMetre <= 0.0)
        return QStringLiteral("cell.conveyor.encoder.countsPerMetre = %1: must be finite and > 0").arg(encoder.countsPerMetre);
    if (s.intrinsicsViews < minViews || s.intrinsicsViews > 60)
        return QStringLiteral("intrinsicsViews = %1: must be %2..60").arg(s.intrinsicsViews).arg(minViews);
    for (const auto *b : {&s.handBoard, &s.beltBoard})
        if (b->innerCorners.width < 4 || b->innerCorners.height < 3 || !(b->squareSize > 0.0) || !std::isfinite(b->squareSize))
            return QStringLiteral("chessboard %1×%2 corners, square %3 m: needs ≥ 4×3 corners and a square > 0")
                .arg(b->innerCorners.width).arg(b->innerCorners.height).arg(b->squareSize);
    if (!std::isfinite(s.travel) || s.travel < 0.05 || s.travel > 1.0)
        return QStringLiteral("travel = %1 m: must be 0.05..1 m").arg(s.travel);
    if (!std::isfinite(s.beltBoardYaw) || std::abs(s.beltBoardYaw) > 0.5)
        return QStringLiteral("beltBoardYaw = %1 rad: must be within ±0.5 rad").arg(s.beltBoardYaw);
    if (!std::isfinite(s.stopOffset) || s.stopOffset < 0.0 || s.stopOffset > 0.2)
        return QStringLiteral("stopOffset = %1 m: must be 0..0.2 m").arg(s.stopOffset);
    if (!std::isfinite(s.touchNoise) || s.touchNoise < 0.0 || s.touchNoise > 0.01)
        return QStringLiteral("touchNoise = %1 m: must be 0..0.01 m").arg(s.touchNoise);
    if (!std::isfinite(s.maxRegistrationResidual) || s.maxRegistrationResidual <= 0.0)
        return QStringLiteral("maxRegistrationResidual = %1 m: must be > 0").arg(s.maxRegistrationResidual);
    return {};
}

/// A physical mark: an inner corner (column, row) of the belt board, touched at belt stop 0 or 1.
struct Mark
{
    int col = 0;
    int row = 0;
    int stop = 0;
};

/// Eight marks, alternating between the two stops and spread over the board: the first five are fitted,
/// the last three validate.
std::array<Mark, 8> touchPlan(cv::Size corners)
{
    const int c = corners.width - 1, r = corners.height - 1;
    return {{{0, 0, 0}, {c / 2, 0, 1}, {c, r, 0}, {c / 2, r, 1}, {c, 0, 0}, {1, r / 2 + 1, 1}, {0, r, 0}, {c - 1, r / 2, 1}}};
}

} // namespace

QString cameraConfigHash(const RigCameraSettings &camera)
{
    const vision::CameraModel &m = camera.camera;
    QByteArray bytes;
    const auto add = [&bytes](double v) { bytes += QByteArray::number(v, 'g', 17) + ';'; };
    add(m.imageSize.width);
    add(m.imageSize.height);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            add(m.cameraMatrix(i, j));
            add(m.rotation(i, j));
        }
    for (int i = 0; i < 5; ++i)
        add(m.distortion[i]);
    for (int i = 0; i < 3; ++i)
        add(m.translation[i]);
    const QByteArray digest = QCryptographicHash::hash(bytes, QCryptographicHash::Sha256).toHex().left(16);
    return QStringLiteral("rigcam-%1x%2-%3").arg(m.imageSize.width).arg(m.imageSize.height).arg(QString::fromLatin1(digest));
}

CommissioningPlan planCommissioning(const CellParams &cell, const RigCameraSettings &camera,
                                    const CommissioningSettings &settings)
{
    CommissioningPlan plan;
    if (const QStringList problems = validateRigCameraSettings(camera); !problems.isEmpty()) {
        plan.error = QStringLiteral("camera: %1").arg(problems.join(QStringLiteral("; ")));
        return plan;
    }
    if (const QString problem = settingsProblem(cell, settings, 0); !problem.isEmpty()) {
        plan.error = problem;
        return plan;
    }
    // The board goes where the optical axis meets the belt, the two shots straddling it.
    const vision::CameraModel &truth = camera.camera;
    const cv::Point3d middle = truth.pixelToPlane({truth.cameraMatrix(0, 2), truth.cameraMatrix(1, 2)}, 0.0);
    vision::VirtualCalibrationSettings &vs = plan.boards;
    vs.handBoard = settings.handBoard;
    vs.views = settings.intrinsicsViews;
    vs.beltBoard = settings.beltBoard;
    vs.beltBoardCentre = {middle.x - 0.5 * settings.travel, middle.y};
    vs.beltBoardYaw = settings.beltBoardYaw;
    vs.travel = settings.travel;
    vs.scale = 1.0 / cell.conveyor.encoder.countsPerMetre;
    const vision::ChessboardTarget board =
        vision::boardOnBelt(vs.beltBoard, vs.beltBoardCentre.x, vs.beltBoardCentre.y, vs.beltBoardYaw);
    const vision::ChessboardTarget moved =
        vision::boardOnBelt(vs.beltBoard, vs.beltBoardCentre.x + vs.travel, vs.beltBoardCentre.y, vs.beltBoardYaw);
    if (!boardInView(truth, board) || !boardInView(truth, moved)) {
        plan.error = QStringLiteral("the belt board (%1×%2 corners, %3 mm squares) does not fit the camera view at both "
                                    "shots %4 m apart: use a smaller board or less travel")
                         .arg(vs.beltBoard.innerCorners.width).arg(vs.beltBoard.innerCorners.height)
                         .arg(vs.beltBoard.squareSize * 1e3).arg(vs.travel);
        return plan;
    }
    plan.ok = true;
    return plan;
}

RegistrationTouches simulateRegistrationTouches(const CellParams &cell, const RigCameraSettings &camera,
                                                const vision::VirtualCalibrationSettings &vs,
                                                const vision::BeltPlaneCalibration &plane,
                                                const vision::BeltMapping &mapping, std::uint64_t seed,
                                                const CommissioningSettings &settings)
{
    RegistrationTouches touches;
    const BeltGeometry &belt = cell.conveyor.geometry;
    const double trueScale = vs.scale;
    const vision::ChessboardTarget board =
        vision::boardOnBelt(vs.beltBoard, vs.beltBoardCentre.x, vs.beltBoardCentre.y, vs.beltBoardYaw);
    // Which detected corner is which physical corner: the nearest true corner's image.
    const std::vector<cv::Point3f> objects = board.objectPoints();
    std::vector<cv::Point3d> trueCorners;
    for (const cv::Point3f &o : objects)
        trueCorners.push_back(board.toBelt(cv::Point3d(o.x, o.y, o.z)));
    const std::vector<cv::Point2d> trueImages = camera.camera.project(trueCorners);
    std::vector<int> detectedOf(trueCorners.size(), -1);
    for (std::size_t i = 0; i < plane.imagePoints.size(); ++i) {
        const cv::Point2d px(plane.imagePoints[i]);
        std::size_t best = 0;
        for (std::size_t j = 1; j < trueImages.size(); ++j)
            if (cv::norm(trueImages[j] - px) < cv::norm(trueImages[best] - px))
                best = j;
        if (cv::norm(trueImages[best] - px) < 1.5)
            detectedOf[best] = int(i);
    }
    const Vec3 axis = belt.toBelt(Vec3::Zero());
    const std::array<double, 2> stopX{axis.x() - settings.stopOffset, axis.x() + settings.stopOffset};
    std::mt19937_64 rng(seed ^ 0x7265676973746572ULL); // "register"
    const std::array<Mark, 8> plan = touchPlan(vs.beltBoard.innerCorners);
    for (std::size_t k = 0; k < plan.size(); ++k) {
        const Mark &m = plan[k];
        const std::size_t index = std::size_t(m.row * vs.beltBoard.innerCorners.width + m.col);
        if (index >= detectedOf.size() || detectedOf[index] < 0) {
            touches.error = QStringLiteral("board corner (%1, %2) was not located in the belt-plane image").arg(m.col).arg(m.row);
            return touches;
        }
        const double deltaE = std::round((stopX[std::size_t(m.stop)] - vs.beltBoardCentre.x) / trueScale);
        const Vec3 truePoint(trueCorners[index].x + trueScale * deltaE, trueCorners[index].y, trueCorners[index].z);
        if (!belt.overBelt(truePoint) || std::abs(truePoint.x() - axis.x()) > 0.25 || std::abs(truePoint.y() - axis.y()) > 0.1) {
            touches.error = QStringLiteral("mark (%1, %2) carried %3 counts lands at belt (%4, %5) m, outside the robot's reach "
                                           "(±0.25 m along and ±0.1 m across the belt from the robot axis at x = %6 m)")
                                .arg(m.col).arg(m.row).arg(deltaE, 0, 'f', 0).arg(truePoint.x(), 0, 'f', 3)
                                .arg(truePoint.y(), 0, 'f', 3).arg(axis.x(), 0, 'f', 3);
            return touches;
        }
        const cv::Point2d located = mapping.pixelToBelt(cv::Point2d(plane.imagePoints[std::size_t(detectedOf[index])]), 0.0);
        vision::PointPair pair;
        pair.belt = Eigen::Vector3d(located.x + mapping.conveyorScale() * deltaE, located.y, 0.0);
        pair.robot = belt.toRobot(truePoint);
        for (int a = 0; a < 3; ++a)
            pair.robot[a] += settings.touchNoise * standardNormal(rng);
        (k < 5 ? touches.fit : touches.validation).push_back(pair);
    }
    touches.ok = true;
    return touches;
}

EndToEndCheck checkEndToEnd(const CellParams &cell, const RigCameraSettings &camera, const vision::BeltMapping &mapping,
                            const vision::RegistrationCalibration &registration, std::uint64_t seed,
                            const CommissioningSettings &settings, double maxError)
{
    EndToEndCheck check;
    const CommissioningPlan plan = planCommissioning(cell, camera, settings);
    if (!plan.ok) {
        check.error = plan.error;
        return check;
    }
    if (!std::isfinite(maxError) || maxError <= 0.0) {
        check.error = QStringLiteral("maxError = %1 m: must be > 0").arg(maxError);
        return check;
    }
    const vision::CameraModel &truth = camera.camera;
    const BeltGeometry &belt = cell.conveyor.geometry;
    const cv::Point3d middle = truth.pixelToPlane({truth.cameraMatrix(0, 2), truth.cameraMatrix(1, 2)}, 0.0);
    const vision::ChessboardTarget board = vision::boardOnBelt(plan.boards.beltBoard, middle.x, middle.y, -plan.boards.beltBoardYaw);
    if (!boardInView(truth, board)) {
        check.error = QStringLiteral("the belt board does not fit the camera view under the optical axis");
        return check;
    }
    const double trueScale = plan.boards.scale;
    const Vec3 axis = belt.toBelt(Vec3::Zero());
    check.deltaCounts = std::round((axis.x() - middle.x) / trueScale);
    if (check.deltaCounts < 0.0) {
        check.error = QStringLiteral("the robot's axis (belt x = %1 m) is upstream of the camera's view (x = %2 m)")
                          .arg(axis.x(), 0, 'f', 3).arg(middle.x, 0, 'f', 3);
        return check;
    }
    vision::RenderScene scene;
    scene.noiseSigma = 1.5;
    const cv::Mat image = vision::SceneRenderer(truth).render(scene, seed + 3, board);
    const vision::CornerDetection found = vision::findChessboard(image, plan.boards.beltBoard);
    if (!found.found) {
        check.error = QStringLiteral("end-to-end board not found: %1").arg(found.error);
        return check;
    }
    std::vector<cv::Point3d> trueCorners;
    for (const cv::Point3f &o : board.objectPoints())
        trueCorners.push_back(board.toBelt(cv::Point3d(o.x, o.y, o.z)));
    const std::vector<cv::Point2d> trueImages = truth.project(trueCorners);
    std::vector<double> errors;
    for (const cv::Point2f &corner : found.corners) {
        const cv::Point2d px(corner);
        std::size_t best = 0;
        for (std::size_t j = 1; j < trueImages.size(); ++j)
            if (cv::norm(trueImages[j] - px) < cv::norm(trueImages[best] - px))
                best = j;
        const cv::Point2d located = mapping.pixelToBelt(px, 0.0);
        const Eigen::Vector3d predicted =
            registration.robotFromBelt * Eigen::Vector3d(located.x + mapping.conveyorScale() * check.deltaCounts, located.y, 0.0);
        const Vec3 actual = belt.toRobot(Vec3(trueCorners[best].x + trueScale * check.deltaCounts, trueCorners[best].y,
                                              trueCorners[best].z));
        errors.push_back((predicted - actual).norm());
    }
    const vision::ValidationReport report = vision::ValidationReport::fromErrors(errors);
    check.points = report.count;
    check.rmsMm = report.rms * 1e3;
    check.maxMm = report.max * 1e3;
    if (report.max > maxError) {
        check.error = QStringLiteral("a corner is %1 mm off at the robot's axis, more than the %2 mm limit")
                          .arg(check.maxMm, 0, 'f', 2).arg(maxError * 1e3, 0, 'f', 2);
        return check;
    }
    check.ok = true;
    return check;
}

RigCalibrationResult commissionVirtualCell(const CellParams &cell, const RigCameraSettings &camera,
                                           const QString &storeDirectory, std::uint64_t seed,
                                           const CommissioningSettings &settings)
{
    QElapsedTimer timer;
    timer.start();
    RigCalibrationResult r;
    const auto fail = [&](const QString &message) {
        r.ok = false;
        r.error = QStringLiteral("commissioning: %1").arg(message);
        r.mapping.reset();
        r.seconds = double(timer.nsecsElapsed()) * 1e-9;
        return r;
    };
    if (const QStringList problems = validateRigCameraSettings(camera); !problems.isEmpty())
        return fail(QStringLiteral("camera: %1").arg(problems.join(QStringLiteral("; "))));
    if (const QString problem = settingsProblem(cell, settings, 10); !problem.isEmpty())
        return fail(problem);
    if (storeDirectory.isEmpty())
        return fail(QStringLiteral("storeDirectory is empty"));
    if (!QDir().mkpath(storeDirectory))
        return fail(QStringLiteral("storeDirectory %1 cannot be created").arg(storeDirectory));

    // Steps 1-3.
    const CommissioningPlan plan = planCommissioning(cell, camera, settings);
    if (!plan.ok)
        return fail(plan.error);
    const vision::SceneRenderer renderer(camera.camera);
    const vision::VirtualCalibration chain = vision::calibrateVirtualRig(renderer, seed, plan.boards);
    if (!chain.ok())
        return fail(chain.error());
    r.intrinsics = chain.intrinsics.calibration;
    r.plane = chain.plane.calibration;
    r.motion = chain.motion.calibration;
    r.warnings << chain.intrinsics.warnings << chain.motion.warnings;
    r.intrinsicsRmsPx = r.intrinsics.rms;
    r.beltPlaneRmsMm = r.plane.heldOut.rms * 1e3;
    r.configHash = cameraConfigHash(camera);
    vision::CalibrationStore store(storeDirectory);
    for (const QString &e : {store.save(r.intrinsics, r.configHash), store.save(r.plane, r.configHash),
                             store.save(r.motion, r.configHash)})
        if (!e.isEmpty())
            return fail(e);
    const vision::BeltMapping mapping(r.intrinsics, r.plane, r.motion);

    // Step 4.
    const RegistrationTouches touches = simulateRegistrationTouches(cell, camera, plan.boards, r.plane, mapping, seed, settings);
    if (!touches.ok)
        return fail(touches.error);
    const vision::RegistrationResult reg =
        vision::registerBeltToRobot(touches.fit, touches.validation, settings.maxRegistrationResidual);
    if (!reg.ok)
        return fail(QStringLiteral("registration: %1").arg(reg.error));
    r.registration = reg.calibration;
    if (const QString e = store.save(r.registration, r.configHash); !e.isEmpty())
        return fail(e);
    r.registrationRmsMm = r.registration.residual.rms * 1e3;
    r.leaveOneOutRmsMm = r.registration.leaveOneOut.rms * 1e3;
    r.validationRmsMm = r.registration.validation.rms * 1e3;
    r.mapping = mapping;
    r.ok = true;
    r.seconds = double(timer.nsecsElapsed()) * 1e-9;
    return r;
}

RigCalibrationResult loadCellCalibration(const QString &storeDirectory, const QString &configHash)
{
    QElapsedTimer timer;
    timer.start();
    RigCalibrationResult r;
    r.configHash = configHash;
    const vision::CalibrationStore store(storeDirectory);
    QStringList problems;
    for (const vision::StepCheck &c : store.check(configHash))
        if (c.state != vision::StepState::Ok)
            problems << c.message;
    if (!problems.isEmpty()) {
        r.error = QStringLiteral("calibration in %1 is not ready for production: %2")
                      .arg(storeDirectory, problems.join(QStringLiteral("; ")));
        return r;
    }
    const auto intrinsics = store.loadIntrinsics();
    const auto plane = store.loadBeltPlane();
    const auto motion = store.loadBeltMotion();
    const auto registration = store.loadRegistration();
    for (const QString *e : {&intrinsics.error, &plane.error, &motion.error, &registration.error})
        if (!e->isEmpty()) {
            r.error = *e;
            return r;
        }
    r.intrinsics = intrinsics.data;
    r.plane = plane.data;
    r.motion = motion.data;
    r.registration = registration.data;
    r.mapping.emplace(r.intrinsics, r.plane, r.motion);
    r.intrinsicsRmsPx = r.intrinsics.rms;
    r.beltPlaneRmsMm = r.plane.heldOut.rms * 1e3;
    r.registrationRmsMm = r.registration.residual.rms * 1e3;
    r.leaveOneOutRmsMm = r.registration.leaveOneOut.rms * 1e3;
    r.validationRmsMm = r.registration.validation.rms * 1e3;
    r.ok = true;
    r.seconds = double(timer.nsecsElapsed()) * 1e-9;
    return r;
}

std::pair<double, double> viewRangeAlongBelt(const vision::BeltMapping &mapping, cv::Size image, double height)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (image.width < 2 || image.height < 2 || !std::isfinite(height))
        return {nan, nan};
    constexpr int samples = 32;
    const double w = image.width - 1.0, h = image.height - 1.0;
    // The four image edges, each sampled along its length; travel enters by one and leaves by another.
    std::array<std::vector<cv::Point2d>, 4> edges;
    for (int i = 0; i <= samples; ++i) {
        const double t = double(i) / samples;
        edges[0].emplace_back(0.0, t * h);
        edges[1].emplace_back(w, t * h);
        edges[2].emplace_back(t * w, 0.0);
        edges[3].emplace_back(t * w, h);
    }
    std::array<std::vector<double>, 4> xs;
    std::array<double, 4> mean{};
    for (std::size_t e = 0; e < 4; ++e) {
        for (const cv::Point2d &p : mapping.pixelsToBelt(edges[e], height)) {
            xs[e].push_back(p.x);
            mean[e] += p.x / (samples + 1);
        }
    }
    std::size_t entry = 0, exit = 0;
    for (std::size_t e = 1; e < 4; ++e) {
        if (mean[e] < mean[entry])
            entry = e;
        if (mean[e] > mean[exit])
            exit = e;
    }
    return {*std::max_element(xs[entry].begin(), xs[entry].end()), *std::min_element(xs[exit].begin(), xs[exit].end())};
}

} // namespace deltapick::rig
