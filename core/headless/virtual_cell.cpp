#include "core/headless/virtual_cell.h"

#include "core/files/atomic_file.h"

#include "core/rig/camera/cell_layout.h"
#include "core/rig/camera/detector_params_for.h"

#include <QDir>
#include <QJsonObject>
#include <QStandardPaths>

#include <chrono>
#include <cmath>

namespace deltapick::headless {

VirtualCell::VirtualCell(VirtualCellOptions options, QObject *parent) : CellAssembly(parent), m_options(std::move(options)) {}

VirtualCell::~VirtualCell() { close(); }

bool VirtualCell::open(QString *error)
{
    const auto fail = [&](const QString &why) {
        if (error)
            *error = why;
        close();
        return false;
    };
    if (!rig::VirtualRig::hasIoBoard())
        return fail(QStringLiteral("this build has no IO-board firmware (configure with the AVR toolchain installed)"));
    if (!(std::isfinite(m_options.beltSpeed) && m_options.beltSpeed > 0.0))
        return fail(QStringLiteral("belt speed %1 m/s: must be > 0").arg(m_options.beltSpeed));

    rig::VirtualRigConfig rc;
    rc.cell = rig::virtualCellLayout();
    rc.cell.spawner.rate = m_options.partRate;
    rc.cell.spawner.seed = m_options.seed;
    rc.cell.spawner.maxParts = m_options.parts;
    rc.seed = m_options.seed;
    rc.topology = m_options.topology;
    rc.withCell = true;
    rc.withIoBoard = true;
    const double fullScale = rc.cell.conveyor.setPointFullScale * rc.cell.conveyor.mmPerSecondPerVolt * 1e-3;
    if (m_options.beltSpeed > fullScale + 1e-9)
        return fail(QStringLiteral("belt speed %1 m/s: the virtual conveyor runs at most %2 m/s").arg(m_options.beltSpeed).arg(fullScale));
    m_rig = std::make_unique<rig::VirtualRig>(rc);
    std::string why;
    if (!m_rig->start(&why))
        return fail(QString::fromStdString(why));
    m_machineStalls = 0;
    m_stallWatch = std::make_unique<RigStallWatch>(*m_rig);

    // Calibration: the stored chain if it is valid for this camera, else commission the virtual cell.
    m_cameraSettings = rig::defaultRigCamera();
    m_cameraSettings.seed = m_options.seed;
    if (m_options.cameraFps > 0.0)
        m_cameraSettings.fps = m_options.cameraFps;
    QString dir = m_options.calibrationDirectory;
    if (dir.isEmpty())
        dir = files::userDataDirectory() + QStringLiteral("/virtual-cell-calibration");
    m_calibration = rig::loadCellCalibration(dir, rig::cameraConfigHash(m_cameraSettings));
    if (!m_calibration.ok) {
        m_calibration = rig::commissionVirtualCell(rc.cell, m_cameraSettings, dir, m_options.seed);
        m_commissioned = true;
        if (!m_calibration.ok)
            return fail(QStringLiteral("commissioning the virtual cell failed: %1").arg(m_calibration.error));
    }
    for (const auto &c : rc.cell.classes)
        m_classNames.push_back(QString::fromStdString(c.name));

    // Devices, each in its own thread, connected as to real hardware.
    control::MotionConfig mc;
    mc.geometry = rc.geometry;
    // 50 ms reply timeout: the simulated drives, the IO board's MCU and the camera's renderer share
    // this PC with the product; on real RS485 adapters 30 ms is plenty (docs/control.md).
    mc.buses = m_rig->driveBusConfigs(50);
    m_motionConfig = mc;
    m_motion = std::make_unique<control::MotionThread>(mc);
    m_motion->start();

    io::SerialIoBoardSettings ios;
    ios.portName = QString::fromStdString(m_rig->ioBoardPortPath());
    ios.statusPeriod = std::chrono::milliseconds(20);
    m_io = std::make_unique<io::SerialIoBoard>(ios);
    m_io->open();

    m_clock = std::make_shared<cell::ConveyorClock>();
    QString cameraError;
    auto camera = rig::makeRigCamera(*m_rig, m_cameraSettings, &cameraError);
    if (!camera)
        return fail(QStringLiteral("camera: %1").arg(cameraError));
    m_camera = camera.get();
    vision::CaptureSettings cs;
    cs.frameRate = m_cameraSettings.fps;
    cs.exposure = m_cameraSettings.exposure;
    cs.alwaysUseClock = true; // as with a real camera: the IO board's encoder is the only belt clock
    m_capture = std::make_unique<vision::CaptureWorker>(std::move(camera), cs);
    m_capture->setConveyorClock([clock = m_clock](double t) { return clock->countsAt(t); });
    m_detector = std::make_shared<vision::DetectorSettings>(rig::detectorParamsFor(rc.cell.classes));
    m_vision = std::make_unique<vision::VisionWorker>(*m_capture, m_detector, *m_calibration.mapping, m_options.keepImages);

    cell::CellDevices devices{m_motion.get(), m_io.get(), m_capture.get(), m_vision.get(), m_clock, QString()};
    m_cell = std::make_unique<cell::CellController>(cellConfig(), devices, kinematics::DeltaKinematics(rc.geometry),
                                                    motion::JointLimits::from(mc.driveTrain));
    startFaultRecorder(m_options.faultRecordingDirectory);
    raiseMotionStalls();
    connect(m_stallWatch.get(), &RigStallWatch::stalled, m_cell.get(), [cell = m_cell.get()](std::uint64_t, double, const QString &message) {
        emit cell->alarm(QStringLiteral("virtual rig"), QStringLiteral("warning"), message);
    });
    const QJsonObject settings{{QStringLiteral("beltSpeed"), m_options.beltSpeed}, {QStringLiteral("partRate"), m_options.partRate},
                               {QStringLiteral("parts"), qint64(m_options.parts)}, {QStringLiteral("seed"), qint64(m_options.seed)},
                               {QStringLiteral("rig"), QStringLiteral("virtual (simulated)")}};
    QString dbError;
    if (!openDatabase(m_options.databasePath, QStringLiteral("virtual cell"), settings, &dbError))
        return fail(dbError);
    m_capture->start();
    m_vision->start();
    return true;
}

void VirtualCell::close()
{
    if (m_stallWatch)
        m_stallWatch->check(); // the stalls of a run that ends now (a test's failure) are in its log
    closeDevices();
    m_camera = nullptr;
    if (m_stallWatch) {
        m_stallWatch->check();
        m_machineStalls = m_stallWatch->reported();
    }
    m_stallWatch.reset();
    if (m_rig)
        m_rig->stop();
    m_rig.reset();
    closeDatabase();
}

QString VirtualCell::devicesDescription() const
{
    return QStringLiteral("virtual rig (simulated)");
}

double VirtualCell::beltWidth() const
{
    return m_rig ? m_rig->config().cell.conveyor.geometry.width : 0.0;
}

cell::CellConfig VirtualCell::cellConfig() const
{
    cell::CellConfig c;
    const auto &cellParams = m_rig->config().cell;
    const double beltTop = cellParams.conveyor.geometry.origin.z();
    // Bins beside the belt (robot frame), two per side; release 25 mm above the belt surface.
    const double zPlace = beltTop + 0.045;
    const double side = 0.5 * cellParams.conveyor.geometry.width + 0.07;
    c.bins = {{QStringLiteral("bin A (left, upstream)"), {-0.08, side, zPlace, 0.0}},
              {QStringLiteral("bin B (left, downstream)"), {0.08, side, zPlace, 0.0}},
              {QStringLiteral("bin C (right, upstream)"), {-0.08, -side, zPlace, 0.0}},
              {QStringLiteral("bin D (right, downstream)"), {0.08, -side, zPlace, 0.0}}};
    c.homePose = m_rig->initialPose();
    c.waitPose = {-0.15, 0.0, beltTop + 0.06, 0.0};
    c.beltSpeed = m_options.beltSpeed;
    c.fullScaleBeltSpeed = cellParams.conveyor.setPointFullScale * cellParams.conveyor.mmPerSecondPerVolt * 1e-3;
    c.vacuumSwitchFitted = cellParams.suction.switchFitted;
    c.conveyorScale = m_calibration.motion.scale;
    c.robotFromBelt = m_calibration.registration.robotFromBelt;
    c.classNames = m_classNames;
    c.tracker.scale = m_calibration.motion.scale;
    c.tracker.framePeriod = 1.0 / m_cameraSettings.fps;
    if (m_options.speedOverride > 0.0 && m_options.speedOverride < 1.0)
        c.planner.timeMargin /= m_options.speedOverride;
    const auto [viewMin, viewMax] = rig::viewRangeAlongBelt(*m_calibration.mapping, m_cameraSettings.camera.imageSize, 0.02);
    c.tracker.viewMinX = viewMin;
    c.tracker.viewMaxX = viewMax;
    if (m_options.tuneCell)
        m_options.tuneCell(c);
    return c;
}

} // namespace deltapick::headless
