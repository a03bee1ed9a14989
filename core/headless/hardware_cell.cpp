#include "core/headless/hardware_cell.h"

#include "core/files/atomic_file.h"

#include "core/vision/detector_params_io.h"
#include "core/vision/opencv_camera.h"

#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>

#include <chrono>

namespace deltapick::headless {
namespace {

kinematics::Pose poseOf(const std::array<double, 4> &p) { return {p[0], p[1], p[2], p[3]}; }

/// The OpenCV source for the configured camera: a stream URL, a video file (replayed at the configured
/// rate: rehearsals and tests), else a V4L2 device by path or index.
vision::OpenCvCameraSettings cameraSettingsFor(const config::CameraConfig &c)
{
    vision::OpenCvCameraSettings s;
    s.deviceIndex = c.deviceIndex;
    s.location = c.devicePath;
    s.width = c.width;
    s.height = c.height;
    s.fps = c.fps;
    if (c.devicePath.contains(QLatin1String("://")))
        s.kind = vision::OpenCvCameraSettings::Kind::Url;
    else if (!c.devicePath.isEmpty() && QFileInfo(c.devicePath).isFile())
        s.kind = vision::OpenCvCameraSettings::Kind::File;
    return s;
}

} // namespace

QString hardwareCameraConfigHash(const config::CameraConfig &camera)
{
    const QString device = camera.devicePath.isEmpty() ? QStringLiteral("index%1").arg(camera.deviceIndex) : camera.devicePath;
    return QStringLiteral("camera-%1-%2x%3").arg(device).arg(camera.width).arg(camera.height);
}

QString hardwareCalibrationDirectory(const config::AppConfig &config)
{
    if (!config.cell.calibrationDirectory.isEmpty())
        return config.cell.calibrationDirectory;
    return files::userDataDirectory() + QStringLiteral("/calibration");
}

HardwareCell::HardwareCell(HardwareCellOptions options, QObject *parent) : CellAssembly(parent), m_options(std::move(options)) {}

HardwareCell::~HardwareCell() { close(); }

bool HardwareCell::open(QString *error)
{
    const config::AppConfig &cfg = m_options.config;
    const auto fail = [&](const QString &why) {
        if (error)
            *error = why;
        close();
        return false;
    };
    if (cfg.buses.isEmpty())
        return fail(QStringLiteral("the configuration lists no drive bus (driveBuses)"));
    m_problems.clear();

    // Colour classes and the calibration: production needs both, manual operation neither.
    const QString paramsPath = config::resolveDetectorParamsPath(m_options.configPath, cfg.detectorParamsFile);
    const vision::ParamsLoadResult params = vision::loadParams(paramsPath);
    if (params.ok) {
        m_detector = std::make_shared<vision::DetectorSettings>(params.params);
        for (const auto &c : params.params.classes)
            m_classNames.push_back(c.name);
    } else {
        m_problems << QStringLiteral("colour classes %1: %2").arg(paramsPath, params.errors.join(QStringLiteral("; ")));
    }
    m_calibration = rig::loadCellCalibration(hardwareCalibrationDirectory(cfg), hardwareCameraConfigHash(cfg.camera));
    if (!m_calibration.ok)
        m_problems << m_calibration.error;
    m_imageSize = m_calibration.ok ? m_calibration.intrinsics.imageSize : cv::Size(cfg.camera.width, cfg.camera.height);

    control::MotionConfig mc;
    mc.geometry = cfg.geometry;
    mc.driveTrain = cfg.driveTrain;
    mc.gains = cfg.gains;
    mc.buses = cfg.buses;
    m_motionConfig = mc;
    m_motion = std::make_unique<control::MotionThread>(mc);
    m_motion->start();

    io::SerialIoBoardSettings ios;
    ios.portName = cfg.ioBoard.portName;
    ios.baudRate = cfg.ioBoard.baud;
    ios.statusPeriod = std::chrono::milliseconds(cfg.ioBoard.statusPeriodMs);
    m_io = std::make_unique<io::SerialIoBoard>(ios);
    m_io->open();

    m_clock = std::make_shared<cell::ConveyorClock>();
    vision::CaptureSettings cs;
    cs.frameRate = cfg.camera.fps;
    cs.alwaysUseClock = true; // the IO board's encoder is the belt clock
    m_capture = std::make_unique<vision::CaptureWorker>(std::make_unique<vision::OpenCvCamera>(cameraSettingsFor(cfg.camera)), cs);
    m_capture->setConveyorClock([clock = m_clock](double t) { return clock->countsAt(t); });
    if (m_detector && m_calibration.ok)
        m_vision = std::make_unique<vision::VisionWorker>(*m_capture, m_detector, *m_calibration.mapping, m_options.keepImages);

    cell::CellConfig cc = cellConfig();
    const kinematics::DeltaKinematics kin(cfg.geometry);
    const auto reach = [&](const QString &what, const kinematics::Pose &p) {
        if (const kinematics::IkResult ik = kin.inverseChecked(p); !ik.ok())
            m_problems << QStringLiteral("%1 is out of reach: %2").arg(what, QString::fromStdString(ik.message()));
    };
    reach(QStringLiteral("cell.waitPose"), cc.waitPose);
    for (const cell::Bin &b : cc.bins)
        reach(QStringLiteral("bin \"%1\"").arg(b.name), b.place);
    if (m_vision) // without the calibration the tracker fields are unset: that is already the reason
        for (const QString &p : cc.validate())
            m_problems << p;
    QString missing;
    if (!m_problems.isEmpty())
        missing = QStringLiteral("production is not possible yet: %1").arg(m_problems.join(QStringLiteral("; ")));
    // Without vision start() refuses with `missing`; manual operation needs only the drives and the board.
    cell::CellDevices devices{m_motion.get(), m_io.get(), m_capture.get(), m_vision.get(), m_clock, missing};
    m_cell = std::make_unique<cell::CellController>(cc, devices, kin,
                                                    motion::JointLimits::from(cfg.driveTrain));
    startFaultRecorder(QString());
    raiseMotionStalls();
    const QJsonObject settings{{QStringLiteral("beltSpeed"), cfg.cell.beltSpeed},
                               {QStringLiteral("rig"), QStringLiteral("hardware")},
                               {QStringLiteral("devices"), devicesDescription()}};
    QString dbError;
    if (!openDatabase(m_options.databasePath, QStringLiteral("hardware cell"), settings, &dbError))
        return fail(dbError);
    m_capture->start();
    if (m_vision)
        m_vision->start();
    return true;
}

void HardwareCell::close()
{
    closeDevices();
    closeDatabase();
}

QString HardwareCell::devicesDescription() const
{
    const config::AppConfig &cfg = m_options.config;
    QStringList buses;
    for (const auto &b : cfg.buses)
        buses << (b.transport == drivebus::BusTransport::RtuSerial ? b.portName : QStringLiteral("%1:%2").arg(b.host).arg(b.tcpPort));
    const QString camera = cfg.camera.devicePath.isEmpty() ? QStringLiteral("/dev/video%1").arg(cfg.camera.deviceIndex) : cfg.camera.devicePath;
    return QStringLiteral("hardware: drives on %1, IO board on %2, camera %3")
        .arg(buses.join(QStringLiteral(", ")), cfg.ioBoard.portName, camera);
}

double HardwareCell::beltWidth() const
{
    return m_options.config.cell.beltWidth; // drawn only; the cell plans from the calibration
}

cell::CellConfig HardwareCell::cellConfig() const
{
    const config::CellSiteConfig &site = m_options.config.cell;
    cell::CellConfig c;
    for (const config::BinConfig &b : site.bins)
        c.bins.push_back({b.name, poseOf(b.pose)});
    c.waitPose = poseOf(site.waitPose);
    c.homePose = c.waitPose; // not used to reference: the drives' zero offsets are the reference
    c.referenceAtHome = false;
    c.beltSpeed = site.beltSpeed;
    c.fullScaleBeltSpeed = site.fullScaleBeltSpeed;
    c.vacuumSwitchFitted = site.vacuumSwitchFitted;
    c.classNames = m_classNames;
    c.tracker.framePeriod = 1.0 / m_options.config.camera.fps;
    if (m_calibration.ok) {
        c.conveyorScale = m_calibration.motion.scale;
        c.robotFromBelt = m_calibration.registration.robotFromBelt;
        c.tracker.scale = m_calibration.motion.scale;
        const auto [viewMin, viewMax] = rig::viewRangeAlongBelt(*m_calibration.mapping, m_imageSize, 0.02);
        c.tracker.viewMinX = viewMin;
        c.tracker.viewMaxX = viewMax;
    }
    return c;
}

} // namespace deltapick::headless
