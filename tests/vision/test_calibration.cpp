// The calibration chain on rendered boards recovers the rig's true camera: intrinsics (K within 1 %,
// distortion roughly, RMS < 0.5 px), the belt plane (validation in mm on held-out corners), height-aware
// mapping, belt direction and conveyor scale, and the belt → robot registration with noisy touches. The
// store keeps each step with date, inputs and residuals, refuses missing, corrupt, old or outdated steps.
#include "file_size_limit.h"
#include "vision_test_support.h"

#include "core/vision/calibration/calibration_json.h"
#include "core/vision/calibration/calibration_store.h"
#include "core/vision/calibration/registration.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonObject>
#include <QJsonDocument>
#include <QStandardPaths>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>

#include <random>

using namespace deltapick::vision;
using namespace deltapick::vision::testing;

namespace {

const QString kConfig = QStringLiteral("cam0-1280x720");

} // namespace

class TestCalibration : public QObject
{
    Q_OBJECT

    SceneRenderer m_renderer{CameraModel::rigDefault({1280, 720})};
    VirtualCalibration m_chain;

    static Eigen::Isometry3d trueRobotFromBelt()
    {
        // Robot base 0.9 m downstream, 0.6 m above the belt, rotated 90° about z and slightly tilted.
        Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
        t.rotate(Eigen::AngleAxisd(0.5 * std::numbers::pi, Eigen::Vector3d::UnitZ()));
        t.rotate(Eigen::AngleAxisd(0.004, Eigen::Vector3d::UnitX()));
        t.pretranslate(Eigen::Vector3d(0.05, -0.9, -0.6));
        return t;
    }

    static std::vector<PointPair> touches(int n, double noise, std::uint64_t seed)
    {
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> x(0.6, 1.2), y(-0.18, 0.18);
        std::normal_distribution<double> e(0.0, noise);
        std::vector<PointPair> pairs;
        const Eigen::Isometry3d truth = trueRobotFromBelt();
        for (int i = 0; i < n; ++i) {
            PointPair p;
            p.belt = Eigen::Vector3d(x(rng), y(rng), 0.0);
            p.robot = truth * p.belt + Eigen::Vector3d(e(rng), e(rng), e(rng));
            pairs.push_back(p);
        }
        return pairs;
    }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        m_chain = calibrateVirtualRig(m_renderer, 2024);
    }

    void intrinsics_recoverTheRigCamera()
    {
        const IntrinsicsResult &r = m_chain.intrinsics;
        QVERIFY2(r.ok, qPrintable(r.error));
        const IntrinsicsCalibration &c = r.calibration;
        const CameraModel &truth = m_renderer.camera();
        QVERIFY(c.imagePoints.size() >= 12);
        QVERIFY2(c.rms < 0.5, qPrintable(QString::number(c.rms)));
        for (auto [i, j] : {std::pair{0, 0}, std::pair{1, 1}}) {
            const double rel = std::abs(c.cameraMatrix(i, j) / truth.cameraMatrix(i, j) - 1.0);
            QVERIFY2(rel < 0.01, qPrintable(QStringLiteral("f %1 vs %2").arg(c.cameraMatrix(i, j)).arg(truth.cameraMatrix(i, j))));
        }
        // Principal point within 1 % of the image size.
        QVERIFY(std::abs(c.cameraMatrix(0, 2) - truth.cameraMatrix(0, 2)) < 12.8);
        QVERIFY(std::abs(c.cameraMatrix(1, 2) - truth.cameraMatrix(1, 2)) < 7.2);
        QVERIFY2(std::abs(c.distortion[0] - truth.distortion[0]) < 0.02, qPrintable(QString::number(c.distortion[0])));
        QVERIFY2(std::abs(c.distortion[1] - truth.distortion[1]) < 0.06, qPrintable(QString::number(c.distortion[1])));
        qInfo("intrinsics: %d views, RMS %.3f px, fx %.2f (true %.2f), fy %.2f (true %.2f), k1 %.4f (true %.4f), k2 %.4f (true %.4f)",
              int(c.imagePoints.size()), c.rms, c.cameraMatrix(0, 0), truth.cameraMatrix(0, 0), c.cameraMatrix(1, 1),
              truth.cameraMatrix(1, 1), c.distortion[0], truth.distortion[0], c.distortion[1], truth.distortion[1]);
    }

    void intrinsics_refuseTooFewViews()
    {
        const ChessboardSpec spec{{9, 6}, 0.03};
        const IntrinsicsResult r = calibrateIntrinsics(std::vector<std::vector<cv::Point2f>>(4), spec, {1280, 720});
        QVERIFY(!r.ok);
        QVERIFY(r.error.contains(QStringLiteral("at least 10")));
    }

    void beltPlane_validatesToAFractionOfAMillimetre()
    {
        QVERIFY2(m_chain.plane.ok, qPrintable(m_chain.plane.error));
        const BeltPlaneCalibration &p = m_chain.plane.calibration;
        QVERIFY2(p.heldOut.rms < 0.3e-3, qPrintable(p.heldOut.summaryMm()));
        QVERIFY(p.heldOut.count == 27);
        QVERIFY(p.reprojectionRms < 0.3);
        // The belt normal in camera coordinates is the true camera's belt z axis.
        const cv::Matx33d &r = m_renderer.camera().rotation;
        const cv::Vec3d trueUp(r(0, 2), r(1, 2), r(2, 2));
        const double tilt = std::acos(std::min(1.0, p.upNormal.dot(trueUp)));
        QVERIFY2(tilt < 0.5 * kDegree, qPrintable(QString::number(tilt / kDegree)));
        qInfo("belt plane: held-out %s, reprojection RMS %.3f px, normal off by %.3f deg", qPrintable(p.heldOut.summaryMm()),
              p.reprojectionRms, tilt / kDegree);
    }

    void beltMotion_recoversDirectionAndScale()
    {
        QVERIFY2(m_chain.motion.ok, qPrintable(m_chain.motion.error));
        const BeltMotionCalibration &m = m_chain.motion.calibration;
        QVERIFY2(std::abs(m.scale / kTrueScale - 1.0) < 0.002, qPrintable(QString::number(m.scale)));
        const cv::Matx33d &r = m_renderer.camera().rotation;
        const cv::Vec3d trueX(r(0, 0), r(1, 0), r(2, 0));
        const double off = std::acos(std::min(1.0, m.direction.dot(trueX)));
        QVERIFY2(off < 0.5 * kDegree, qPrintable(QString::number(off / kDegree)));
        QVERIFY(m.rotation < 0.2 * kDegree);
        QVERIFY(m.residual < 0.3e-3);
        qInfo("belt motion: scale %.4f um/count (true %.4f), direction off by %.3f deg, residual %.3f mm", m.scale * 1e6,
              kTrueScale * 1e6, off / kDegree, m.residual * 1e3);
        // Too little travel, or one shot, is refused.
        const auto &shot = m.shots.front();
        QVERIFY(!calibrateBeltMotion(m_chain.intrinsics.calibration, m_chain.plane.calibration, {shot}).ok);
        BeltShot same = shot;
        same.counts += 100;
        const BeltMotionResult none = calibrateBeltMotion(m_chain.intrinsics.calibration, m_chain.plane.calibration, {shot, same});
        QVERIFY(!none.ok);
        QVERIFY(none.error.contains(QStringLiteral("move the belt")));
    }

    void heightAwareMapping_placesRaisedPointsCorrectly()
    {
        QVERIFY(m_chain.motion.ok);
        const BeltMapping mapping(m_chain.intrinsics.calibration, m_chain.plane.calibration, m_chain.motion.calibration);
        const CameraModel &cam = m_renderer.camera();
        const double h = 0.03;
        double worstAware = 0, worstFlat = 0, worstPredicted = 0;
        for (double x : {-0.3, 0.0, 0.3})
            for (double y : {-0.15, 0.0, 0.15}) {
                const cv::Point2d px = cam.project(cv::Point3d(x, y, h));
                const cv::Point2d expected(x - m_chain.boardCentre.x, y - m_chain.boardCentre.y);
                const cv::Point2d aware = mapping.pixelToBelt(px, h);
                const cv::Point2d flat = mapping.pixelToBelt(px, 0.0);
                worstAware = std::max(worstAware, cv::norm(aware - expected));
                // Ignoring the height misplaces the point by r·h / (Z_c − h), r its distance off the camera axis.
                const cv::Vec3d c = cam.position();
                const double r = std::hypot(x - c[0], y - c[1]);
                const double predicted = r * h / (c[2] - h);
                worstFlat = std::max(worstFlat, cv::norm(flat - expected));
                worstPredicted = std::max(worstPredicted, predicted);
                QVERIFY(std::abs(cv::norm(flat - expected) - predicted) < 0.25 * predicted + 0.3e-3);
            }
        QVERIFY2(worstAware < 0.5e-3, qPrintable(QString::number(worstAware)));
        qInfo("height 30 mm: H_h error %.3f mm; flat mapping error up to %.2f mm (r h / (Zc - h) predicts %.2f mm)",
              worstAware * 1e3, worstFlat * 1e3, worstPredicted * 1e3);
        // H_h maps belt metres to undistorted pixels: round trip through beltToPixel.
        const cv::Point2d b = mapping.pixelToBelt(mapping.beltToPixel({0.1, 0.05, h}), h);
        QVERIFY(cv::norm(b - cv::Point2d(0.1, 0.05)) < 1e-6);
    }

    void registration_recoversTheRobotFrameFromNoisyTouches()
    {
        const std::vector<PointPair> fit = touches(6, 0.0002, 3), held = touches(4, 0.0002, 4);
        const RegistrationResult r = registerBeltToRobot(fit, held);
        QVERIFY2(r.ok, qPrintable(r.error));
        const Eigen::Isometry3d truth = trueRobotFromBelt();
        const Eigen::Isometry3d &t = r.calibration.robotFromBelt;
        QVERIFY((t.translation() - truth.translation()).norm() < 1e-3);
        const double angle = Eigen::AngleAxisd(t.rotation().transpose() * truth.rotation()).angle();
        QVERIFY(angle < 0.1 * kDegree);
        QVERIFY(r.calibration.residual.rms < 0.5e-3);
        QCOMPARE(r.calibration.leaveOneOut.count, 6);
        QCOMPARE(r.calibration.validation.count, 4);
        QVERIFY2(r.calibration.validation.rms < 0.8e-3, qPrintable(r.calibration.validation.summaryMm()));
        qInfo("registration (0.2 mm touch noise): residual %s, leave-one-out %s, validation %s",
              qPrintable(r.calibration.residual.summaryMm()), qPrintable(r.calibration.leaveOneOut.summaryMm()),
              qPrintable(r.calibration.validation.summaryMm()));
    }

    void registration_refusesTooFewCollinearOrBadPoints()
    {
        QVERIFY(registerBeltToRobot(touches(2, 0, 1)).error.contains(QStringLiteral("at least 3")));
        std::vector<PointPair> line = touches(4, 0, 1);
        for (std::size_t i = 0; i < line.size(); ++i) {
            line[i].belt = Eigen::Vector3d(0.6 + 0.1 * double(i), 0.0, 0.0);
            line[i].robot = trueRobotFromBelt() * line[i].belt;
        }
        QVERIFY(registerBeltToRobot(line).error.contains(QStringLiteral("one line")));
        std::vector<PointPair> off = touches(5, 0, 2);
        off[2].robot.x() += 0.01; // touched 10 mm off its mark
        const RegistrationResult r = registerBeltToRobot(off);
        QVERIFY(!r.ok);
        QVERIFY(r.error.contains(QStringLiteral("residual")));
    }

    void store_keepsEveryStep_andAllowsProductionWhenCurrent()
    {
        QVERIFY(m_chain.motion.ok);
        QTemporaryDir dir;
        CalibrationStore store(dir.path());
        const RegistrationResult reg = registerBeltToRobot(touches(5, 0.0001, 9));
        QVERIFY(reg.ok);
        // Out of order: the belt plane needs the intrinsics first.
        QVERIFY(store.save(m_chain.plane.calibration, kConfig).contains(QStringLiteral("intrinsics")));
        QCOMPARE(store.save(m_chain.intrinsics.calibration, kConfig), QString());
        QCOMPARE(store.save(m_chain.plane.calibration, kConfig), QString());
        QCOMPARE(store.save(m_chain.motion.calibration, kConfig), QString());
        QCOMPARE(store.save(reg.calibration, kConfig), QString());
        QStringList problems;
        QVERIFY2(store.readyForProduction(kConfig, &problems), qPrintable(problems.join(QLatin1Char('\n'))));

        const auto intrinsics = store.loadIntrinsics();
        QVERIFY2(intrinsics.ok, qPrintable(intrinsics.error));
        QCOMPARE(intrinsics.data.cameraMatrix, m_chain.intrinsics.calibration.cameraMatrix);
        QCOMPARE(intrinsics.data.imagePoints.size(), m_chain.intrinsics.calibration.imagePoints.size());
        QCOMPARE(intrinsics.data.rms, m_chain.intrinsics.calibration.rms);
        QVERIFY(intrinsics.info.created.isValid());
        const auto registration = store.loadRegistration();
        QVERIFY(registration.ok);
        QVERIFY((registration.data.robotFromBelt.matrix() - reg.calibration.robotFromBelt.matrix()).norm() < 1e-12);
        QString error;
        const auto mapping = store.loadMapping(&error);
        QVERIFY2(mapping, qPrintable(error));
        const BeltMapping direct(m_chain.intrinsics.calibration, m_chain.plane.calibration, m_chain.motion.calibration);
        QVERIFY(cv::norm(mapping->pixelToBelt({500, 300}, 0.01) - direct.pixelToBelt({500, 300}, 0.01)) < 1e-12);

        // Saving the same result again changes nothing downstream...
        QCOMPARE(store.save(m_chain.intrinsics.calibration, kConfig), QString());
        QVERIFY(store.readyForProduction(kConfig));
        // ... re-doing the intrinsics (a different result) makes every later step outdated; the old files
        // are kept in history/.
        IntrinsicsCalibration redone = m_chain.intrinsics.calibration;
        redone.cameraMatrix(0, 0) += 0.5;
        QCOMPARE(store.save(redone, kConfig, QDateTime::currentDateTimeUtc().addSecs(5)), QString());
        QCOMPARE(QDir(dir.path() + QStringLiteral("/history")).entryList(QDir::Files).size(), 2);
        const auto checks = store.check(kConfig);
        QCOMPARE(checks[0].state, StepState::Ok);
        QCOMPARE(checks[1].state, StepState::UpstreamChanged);
        QCOMPARE(checks[2].state, StepState::UpstreamChanged);
        QCOMPARE(checks[3].state, StepState::UpstreamChanged);
        QVERIFY(!store.readyForProduction(kConfig));
    }

    void store_fullDisk_leavesNoTruncatedStep()
    {
        QTemporaryDir dir;
        CalibrationStore store(dir.path());
        QCOMPARE(store.save(m_chain.intrinsics.calibration, kConfig), QString());
        {
            // The belt-plane file is far larger than this: a full disk after a partial write. Before
            // the fix QSaveFile renamed the truncated file into the store.
            deltapick::testsupport::FileSizeLimit limit(256);
            QVERIFY(limit.ok());
            QVERIFY(!store.save(m_chain.plane.calibration, kConfig).isEmpty());
        }
        QVERIFY(!QFileInfo::exists(store.filePath(CalibrationStep::BeltPlane)));
        QCOMPARE(store.check(kConfig)[0].state, StepState::Ok);
        QCOMPARE(store.check(kConfig)[1].state, StepState::Missing);
    }

    void store_refusesMissingCorruptEditedOldOrForeignSteps()
    {
        QVERIFY(m_chain.plane.ok);
        QTemporaryDir dir;
        CalibrationStore store(dir.path());
        QStringList problems;
        QVERIFY(!store.readyForProduction(kConfig, &problems));
        QCOMPARE(problems.size(), 4);
        QVERIFY(problems[0].contains(QStringLiteral("intrinsics calibration missing")));
        QCOMPARE(store.check(kConfig)[0].state, StepState::Missing);

        const QDateTime old = QDateTime::currentDateTimeUtc().addDays(-400);
        QCOMPARE(store.save(m_chain.intrinsics.calibration, kConfig, old), QString());
        QCOMPARE(store.check(kConfig)[0].state, StepState::TooOld);
        QVERIFY(store.check(kConfig)[0].message.contains(QStringLiteral("days old")));
        QCOMPARE(store.save(m_chain.intrinsics.calibration, kConfig), QString());
        QCOMPARE(store.check(kConfig)[0].state, StepState::Ok);
        QCOMPARE(store.check(QStringLiteral("cam0-640x480"))[0].state, StepState::ConfigChanged);

        // Truncated file (a crash of another program, a full disk).
        const QString path = store.filePath(CalibrationStep::Intrinsics);
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QByteArray good = file.readAll();
        file.close();
        QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
        file.write(good.left(good.size() / 2));
        file.close();
        auto loaded = store.loadIntrinsics();
        QVERIFY(!loaded.ok);
        QVERIFY2(loaded.error.contains(QStringLiteral("corrupt")), qPrintable(loaded.error));
        QCOMPARE(store.check(kConfig)[0].state, StepState::Corrupt);
        QString error;
        QVERIFY(!store.loadMapping(&error));
        QVERIFY(!error.isEmpty());

        // Edited by hand: valid JSON, changed number.
        QJsonObject o = QJsonDocument::fromJson(good).object();
        QJsonObject result = o.value(QStringLiteral("result")).toObject();
        result.insert(QStringLiteral("distortion"), QJsonArray{0.0, 0.0, 0.0, 0.0, 0.0});
        o.insert(QStringLiteral("result"), result);
        QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
        file.write(QJsonDocument(o).toJson());
        file.close();
        loaded = store.loadIntrinsics();
        QVERIFY(!loaded.ok);
        QVERIFY(loaded.error.contains(QStringLiteral("edited by hand")));

        // A future format version is refused, not misread.
        o = QJsonDocument::fromJson(good).object();
        o.insert(QStringLiteral("version"), 2);
        QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
        file.write(QJsonDocument(o).toJson());
        file.close();
        QVERIFY(store.loadIntrinsics().error.contains(QStringLiteral("version 2")));
    }

    void imagePointBeyondFloat_isRefused()
    {
        // Found by fuzz_calibration: a view point of 4e104 px was accepted, stored as float (inf) and
        // written back as null, so the file did not survive its own round trip.
        StepJson j;
        j.inputs = QJsonObject{{QStringLiteral("board"), QJsonObject{{QStringLiteral("cols"), 9}, {QStringLiteral("rows"), 6},
                                                                      {QStringLiteral("squareSize"), 0.02}}},
                               {QStringLiteral("imageSize"), QJsonArray{640, 480}},
                               {QStringLiteral("views"), QJsonArray{QJsonArray{QJsonArray{4e104, 124.4}, QJsonArray{10.0, 20.0}}}}};
        j.result = QJsonObject{{QStringLiteral("cameraMatrix"), QJsonArray{QJsonArray{627.4, 0, 324.3}, QJsonArray{0, 628.1, 237.9}, QJsonArray{0, 0, 1}}},
                               {QStringLiteral("distortion"), QJsonArray{-0.12, 0.048, 0.0004, 0.0003, 0}}};
        j.residuals = QJsonObject{{QStringLiteral("coverage"), 0.6}, {QStringLiteral("perViewRms"), QJsonArray{0.07}}, {QStringLiteral("rms"), 0.07}};
        IntrinsicsCalibration c{};
        QStringList errors;
        QVERIFY(!fromJson(j, c, errors));
        QVERIFY2(errors.join(QLatin1Char('\n')).contains(QStringLiteral("inputs.views[0][0]")), qPrintable(errors.join(QLatin1Char('\n'))));
    }

    void fractionalOrHugeCounts_areRefused_data()
    {
        QTest::addColumn<QString>("field");
        QTest::addColumn<QJsonValue>("value");
        QTest::addColumn<QString>("expected");
        // Found by fuzz_calibration (CI, 10 s): cols 0.5 passed "> 0", was stored as int 0 and the
        // written file no longer read. A count beyond int would have been undefined behaviour.
        QTest::newRow("cols 0.5") << QStringLiteral("cols") << QJsonValue(0.5) << QStringLiteral("inputs.board.cols");
        QTest::newRow("rows 2.5") << QStringLiteral("rows") << QJsonValue(2.5) << QStringLiteral("inputs.board.rows");
        QTest::newRow("cols 1e10") << QStringLiteral("cols") << QJsonValue(1e10) << QStringLiteral("inputs.board.cols");
        QTest::newRow("image width 640.5") << QStringLiteral("width") << QJsonValue(640.5) << QStringLiteral("inputs.imageSize");
        QTest::newRow("image width 1e12") << QStringLiteral("width") << QJsonValue(1e12) << QStringLiteral("inputs.imageSize");
        QTest::newRow("image width 70000") << QStringLiteral("width") << QJsonValue(70000) << QStringLiteral("inputs.imageSize");
    }

    void fractionalOrHugeCounts_areRefused()
    {
        QFETCH(QString, field);
        QFETCH(QJsonValue, value);
        QFETCH(QString, expected);
        QJsonObject board{{QStringLiteral("cols"), 9}, {QStringLiteral("rows"), 6}, {QStringLiteral("squareSize"), 0.02}};
        QJsonArray size{640, 480};
        if (field == QLatin1String("width"))
            size = QJsonArray{value, 480};
        else
            board.insert(field, value);
        StepJson j;
        j.inputs = QJsonObject{{QStringLiteral("board"), board}, {QStringLiteral("imageSize"), size},
                               {QStringLiteral("views"), QJsonArray{}}};
        j.result = QJsonObject{{QStringLiteral("cameraMatrix"), QJsonArray{QJsonArray{627.4, 0, 324.3}, QJsonArray{0, 628.1, 237.9}, QJsonArray{0, 0, 1}}},
                               {QStringLiteral("distortion"), QJsonArray{-0.12, 0.048, 0.0004, 0.0003, 0}}};
        j.residuals = QJsonObject{{QStringLiteral("coverage"), 0.6}, {QStringLiteral("perViewRms"), QJsonArray{}}, {QStringLiteral("rms"), 0.07}};
        IntrinsicsCalibration c{};
        QStringList errors;
        QVERIFY(!fromJson(j, c, errors));
        QVERIFY2(errors.join(QLatin1Char('\n')).contains(expected), qPrintable(errors.join(QLatin1Char('\n'))));
    }

    void fractionalReportCount_isRefused()
    {
        // The same for a validation report's point count (belt plane, registration).
        const auto reportWith = [](const QJsonValue &count) {
            return QJsonObject{{QStringLiteral("count"), count}, {QStringLiteral("rms"), 0.0001}, {QStringLiteral("mean"), 0.0001},
                               {QStringLiteral("max"), 0.0002}, {QStringLiteral("errors"), QJsonArray{0.0001, 0.0001}}};
        };
        RegistrationCalibration good{};
        good.robotFromBelt.setIdentity();
        StepJson j = toJson(good);
        {
            RegistrationCalibration c{};
            QStringList errors;
            QVERIFY2(fromJson(j, c, errors), qPrintable(errors.join(QLatin1Char('\n'))));
        }
        for (const QJsonValue &count : {QJsonValue(2.5), QJsonValue(-1), QJsonValue(3e9)}) {
            j.residuals.insert(QStringLiteral("validation"), reportWith(count));
            RegistrationCalibration c{};
            QStringList errors;
            QVERIFY2(!fromJson(j, c, errors), qPrintable(QString::number(count.toDouble())));
            QVERIFY2(errors.join(QLatin1Char('\n')).contains(QStringLiteral("residuals.validation.count")),
                     qPrintable(errors.join(QLatin1Char('\n'))));
        }
    }
};

QTEST_GUILESS_MAIN(TestCalibration)
#include "test_calibration.moc"
