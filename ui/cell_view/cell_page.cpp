#include "ui/cell_view/cell_page.h"

#include "ui/cell_scene/cell_scene_view.h"
#include "ui/cell_scene/scene_parts.h"
#include "ui/cell_view/calibration_preparation.h"
#include "ui/cell_view/camera_view.h"
#include "ui/cell_view/cell_status_panel.h"
#include "ui/cell_view/device_status.h"
#include "ui/cell_view/track_labels.h"

#include "core/cell/cell_controller.h"
#include "core/kinematics/workspace.h"
#include "core/rig/camera/detector_params_for.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QLoggingCategory>
#include <QScrollArea>
#include <QVBoxLayout>

#include <cmath>

namespace deltapick::ui {

namespace {
Q_LOGGING_CATEGORY(lcCellPage, "deltapick.ui.cellpage", QtInfoMsg)

/// Results older than this do not count towards the displayed frame rate [s].
constexpr double kRateWindow = 1.0;
/// Telemetry samples read per refresh: 0.1 s at the fastest control cycle with room to spare.
constexpr std::size_t kMaxSamples = 512;
} // namespace

CellPage::CellPage(Options options, QWidget *parent) : QWidget(parent), m_options(std::move(options))
{
    setObjectName(QStringLiteral("cellPage"));
    m_options.cell.keepImages = true;

    if (m_options.hardware)
        m_banner = new QLabel(tr("<b>Hardware</b> — the cell runs on the drives, IO board and camera of the configuration "
                                 "(%1). The robot moves only after Start or a jog in manual operation. The e-stop "
                                 "button here is not a safety function: the hardware e-stop chain is.")
                                  .arg(m_options.hardware->configPath.toHtmlEscaped()),
                              this);
    else
        m_banner = new QLabel(tr("<b>Virtual rig (simulated)</b> — no hardware is configured, so the cell runs on the "
                                 "in-process virtual rig: drives, IO board, conveyor, parts and camera are simulated in "
                                 "real time. The robot moves only after Start."),
                              this);
    m_banner->setObjectName(QStringLiteral("rigBanner"));
    m_banner->setWordWrap(true);
    m_banner->setStyleSheet(QStringLiteral("QLabel { background: #e3f2fd; color: #0d47a1; border: 1px solid #90caf9;"
                                           " border-radius: 4px; padding: 6px; }"));

    m_camera = new CameraView(this);
    m_camera->setMessage(m_options.hardware ? tr("The hardware connects when this page is first shown.")
                                            : tr("The virtual rig (simulated) connects when this page is first shown."));
    m_panel = new CellStatusPanel(this);
    auto *scroll = new QScrollArea(this);
    scroll->setWidget(m_panel);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    scroll->setMinimumWidth(m_panel->minimumWidth() + 24);

    m_alarm = new QLabel(this);
    m_alarm->setObjectName(QStringLiteral("lastAlarm"));
    m_alarm->setWordWrap(true);
    m_alarm->setVisible(false);

    m_scene = new CellSceneView(this);
    m_scene->setObjectName(QStringLiteral("cellScene"));
    m_scene->setMinimumWidth(320);

    auto *centre = new QHBoxLayout;
    centre->addWidget(m_camera, 3);
    centre->addWidget(m_scene, 2);
    centre->addWidget(scroll);
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(m_banner);
    layout->addLayout(centre, 1);
    layout->addWidget(m_alarm);

    m_frameTimer.setSingleShot(true);
    connect(&m_frameTimer, &QTimer::timeout, this, &CellPage::showNewestFrame);
    m_readoutTimer.setInterval(kReadoutIntervalMs);
    connect(&m_readoutTimer, &QTimer::timeout, this, &CellPage::refreshReadouts);
    m_samples.reserve(kMaxSamples);
    m_panel->setDevices({tr("not connected"), Severity::Warning}, {tr("not connected"), Severity::Warning},
                        {tr("not connected"), Severity::Warning});
    m_panel->setProduction(m_counters, 0.0);
}

CellPage::~CellPage()
{
    joinPreparation();
    closeCell();
}

cell::CellController *CellPage::cellController() const { return m_vc ? m_vc->cell() : nullptr; }

std::optional<cell::CellState> CellPage::cellState() const
{
    if (const auto *c = cellController())
        return c->state();
    return std::nullopt;
}

void CellPage::showEvent(QShowEvent *event)
{
    QWidget::showEvent(event);
    if (!m_openTried && m_options.openWhenShown)
        beginOpen();
}

void CellPage::beginOpen()
{
    if (m_vc || m_preparation.joinable())
        return;
    m_openTried = true;
    m_awaitingPreparation = true;
    if (m_options.hardware) { // nothing slow to prepare: the serial ports open in their threads
        m_camera->setMessage(tr("Connecting to the hardware…"));
        emit cellUnavailable(tr("connecting to the hardware"));
        QMetaObject::invokeMethod(this, [this] { finishOpen(QString()); }, Qt::QueuedConnection);
        return;
    }
    m_camera->setMessage(tr("Connecting to the virtual rig (simulated)…"));
    emit cellUnavailable(tr("connecting to the virtual rig (simulated)"));
    m_preparation = std::thread([this, options = m_options.cell] {
        const CalibrationPreparation p = prepareCalibration(options);
        if (p.commissioned)
            qCInfo(lcCellPage).noquote() << "virtual cell calibration commissioned into" << p.directory;
        // Back in the GUI thread; should the page be gone by then, its destructor has joined this
        // thread and the queued call dies with the page.
        QMetaObject::invokeMethod(this, [this, error = p.ok ? QString() : p.error] { finishOpen(error); }, Qt::QueuedConnection);
    });
}

void CellPage::finishOpen(const QString &preparationError)
{
    joinPreparation();
    if (!m_awaitingPreparation)
        return; // opened or closed meanwhile by a direct call
    m_awaitingPreparation = false;
    if (!preparationError.isEmpty()) {
        m_openError = tr("commissioning the virtual cell failed: %1").arg(preparationError);
        m_camera->setMessage(tr("The virtual rig could not be started: %1").arg(m_openError), Severity::Error);
        emit cellUnavailable(m_openError);
        return;
    }
    openCell();
}

void CellPage::joinPreparation()
{
    if (m_preparation.joinable())
        m_preparation.join();
}

bool CellPage::openCell()
{
    m_openTried = true;
    m_awaitingPreparation = false;
    joinPreparation();
    if (m_vc)
        return true;
    QElapsedTimer t;
    t.start();
    std::unique_ptr<headless::CellAssembly> vc;
    if (m_options.hardware) {
        headless::HardwareCellOptions hw = *m_options.hardware;
        hw.keepImages = true;
        vc = std::make_unique<headless::HardwareCell>(hw);
    } else {
        vc = std::make_unique<headless::VirtualCell>(m_options.cell);
    }
    QString error;
    if (!vc->open(&error)) {
        m_openError = error;
        qCWarning(lcCellPage).noquote() << "the cell could not be opened:" << error;
        if (m_options.hardware) {
            m_camera->setMessage(tr("The hardware cell could not be opened: %1").arg(error), Severity::Error);
            emit cellUnavailable(tr("the hardware cell could not be opened: %1").arg(error));
        } else {
            m_camera->setMessage(tr("The virtual rig could not be started: %1").arg(error), Severity::Error);
            emit cellUnavailable(tr("the virtual rig could not be started: %1").arg(error));
        }
        return false;
    }
    m_openError.clear();
    m_vc = std::move(vc);
    qCInfo(lcCellPage, "cell open on %s in %lld ms (calibration %s)", qPrintable(m_vc->devicesDescription()),
           static_cast<long long>(t.elapsed()),
           m_vc->calibration().ok ? (m_vc->commissioned() ? "commissioned now" : "loaded from the store") : "not ready");
    m_camera->setClasses(m_vc->colourClasses());
    if (m_vc->isSimulated())
        m_camera->setMessage(tr("Virtual rig (simulated) connected: waiting for the first camera frame…"));
    else if (!m_vc->vision())
        m_camera->setMessage(tr("%1. Production is not possible yet (manual operation is): %2")
                                 .arg(m_vc->devicesDescription(), m_vc->cell()->missingReason()),
                             Severity::Warning);
    else
        m_camera->setMessage(tr("%1: waiting for the first camera frame…").arg(m_vc->devicesDescription()));
    m_counters.clear();
    m_robot = {};
    m_telemetryNext = 0;
    m_motionState = control::MotionState::Disconnected;
    m_motionReason.clear();
    m_ioError.clear();
    m_sinceFrame.start();
    wire();
    {
        const cell::CellController *c = m_vc->cell();
        const kinematics::DeltaKinematics kin(m_vc->motionConfig().geometry);
        m_scene->setRobot(kin, kinematics::WorkspaceEnvelope::compute(kin));
        // The belt from where the camera first sees parts to where the tracker gives them up.
        const double width = m_vc->beltWidth();
        m_scene->setBelt(c->config().robotFromBelt, width, c->config().tracker.viewMinX - 0.05, c->config().tracker.exitX + 0.05);
        m_scene->setPickWindow(c->config().window);
        m_scene->setClasses(m_vc->colourClasses());
    }
    m_readoutTimer.start();
    refreshReadouts();
    emit cellStateChanged(m_vc->cell()->state(), tr("press Start to run the cell"));
    emit cellOpened(m_vc.get());
    return true;
}

void CellPage::wire()
{
    cell::CellController *c = m_vc->cell();
    connect(c, &cell::CellController::stateChanged, this, [this](cell::CellState s, const QString &reason) {
        if (s == cell::CellState::Running)
            m_counters.setOrigin(vision::steadyNow());
        emit cellStateChanged(s, reason);
    });
    connect(c, &cell::CellController::partDecided, this, [this](const cell::PartEvent &e) { m_counters.add(e); });
    connect(c, &cell::CellController::alarm, this, &CellPage::showAlarm);
    // Queued from the vision thread; the cell's own connection was made first, so its tracker has
    // seen a result before the page draws it.
    if (m_vc->vision())
        connect(m_vc->vision(), &vision::VisionWorker::resultReady, this, &CellPage::onResult, Qt::QueuedConnection);
    if (control::MotionController *mc = m_vc->motion()->controller()) {
        connect(mc, &control::MotionController::stateChanged, this, [this](control::MotionState s, const QString &reason) {
            m_motionState = s;
            m_motionReason = reason;
        }, Qt::QueuedConnection);
    }
    io::IoBoard *io = m_vc->ioBoard();
    connect(io, &io::IoBoard::connected, this, [this] { m_ioError.clear(); });
    connect(io, &io::IoBoard::errorOccurred, this, [this](const QString &m) { m_ioError = m; });
}

void CellPage::closeCell()
{
    m_awaitingPreparation = false;
    m_frameTimer.stop();
    m_readoutTimer.stop();
    m_pending.reset();
    if (!m_vc)
        return;
    emit cellClosing();
    QElapsedTimer t;
    t.start();
    // Everything the page connected dies with the devices: no signal reaches it half-closed.
    if (m_vc->cell())
        disconnect(m_vc->cell(), nullptr, this, nullptr);
    const bool simulated = m_vc->isSimulated();
    m_vc->close();
    m_vc.reset();
    qCInfo(lcCellPage, "cell closed in %lld ms", static_cast<long long>(t.elapsed()));
    m_camera->setMessage(simulated ? tr("The virtual rig is closed.") : tr("The hardware cell is closed: drives disabled, conveyor and valve off."));
    emit cellUnavailable(tr("the cell is closed"));
}

void CellPage::start()
{
    if (auto *c = cellController())
        c->start();
}

void CellPage::pause()
{
    if (auto *c = cellController())
        c->pause();
}

void CellPage::resume()
{
    if (auto *c = cellController())
        c->resume();
}

void CellPage::stop()
{
    if (auto *c = cellController())
        c->stop();
}

void CellPage::recover()
{
    if (auto *c = cellController())
        c->recover();
}

void CellPage::emergencyStop()
{
    auto *c = cellController();
    if (!c) {
        showAlarm(QStringLiteral("cell"), QStringLiteral("info"), tr("e-stop pressed: no cell is connected, nothing to stop"));
        return;
    }
    qCWarning(lcCellPage) << "e-stop pressed by the operator";
    c->emergencyStop(tr("e-stop pressed by the operator"));
}

void CellPage::onResult(const std::shared_ptr<const vision::VisionResult> &result)
{
    if (!m_vc || !result)
        return;
    m_pending = result;
    const double now = vision::steadyNow();
    m_resultTimes.push_back(now);
    while (!m_resultTimes.empty() && m_resultTimes.front() < now - kRateWindow)
        m_resultTimes.pop_front();
    if (!m_frameTimer.isActive())
        m_frameTimer.start(std::max(0, kFrameIntervalMs - int(m_sinceFrame.elapsed())));
}

void CellPage::showNewestFrame()
{
    // A hidden page (the explorer tab is in front) draws nothing; the next result after it is shown
    // again comes within a frame period.
    if (!m_vc || !m_pending || !isVisible())
        return;
    std::shared_ptr<const vision::VisionResult> result = std::move(m_pending);
    m_pending.reset();
    m_camera->setResult(result, TrackLabels::forResult(*result, m_vc->cell()->tracker()));
    m_sinceFrame.restart();
}

void CellPage::refreshScene()
{
    const cell::CellController *c = m_vc->cell();
    if (m_robot.valid) {
        const kinematics::Pose pose{m_robot.pose[0], m_robot.pose[1], m_robot.pose[2], m_robot.pose[3]};
        m_scene->setToolPose(pose);
        emit robotMeasured(pose, kinematics::JointVector(m_robot.joints[0], m_robot.joints[1], m_robot.joints[2], m_robot.joints[3]));
    }
    const auto &clock = m_vc->conveyorClock();
    const double counts = clock ? clock->countsAt(vision::steadyNow()) : std::nan("");
    std::optional<int> next = c->activeTrackId();
    if (!next) {
        const auto available = c->tracker().available();
        if (!available.empty())
            next = available.front();
    }
    m_scene->setParts(scenePartsFrom(c->tracker(), counts, c->config().robotFromBelt, next));
    m_scene->setTrajectory(c->currentTrajectory());
}

void CellPage::refreshReadouts()
{
    if (!m_vc)
        return;
    const double now = vision::steadyNow();
    m_samples.clear();
    m_telemetryNext = m_vc->motion()->telemetry()->readSince(m_telemetryNext, m_samples, kMaxSamples);
    m_robot = updateRobotReadout(m_robot, m_samples);
    m_panel->setRobot(m_robot);
    refreshScene();

    const cell::CellController *c = m_vc->cell();
    const io::IoBoard *io = m_vc->ioBoard();
    const io::IoStatus status = io->status();
    ConveyorReadout belt;
    belt.valid = status.valid;
    belt.setPoint = status.conveyorSetpoint * c->config().fullScaleBeltSpeed;
    belt.target = c->config().beltSpeed;
    const auto &clock = m_vc->conveyorClock();
    belt.measured = clock && clock->hasSpeed() ? clock->speed() * c->config().conveyorScale : 0.0;
    m_panel->setConveyor(belt);

    while (!m_resultTimes.empty() && m_resultTimes.front() < now - kRateWindow)
        m_resultTimes.pop_front();
    const vision::CaptureWorker *capture = m_vc->capture();
    m_panel->setDevices(DeviceStatus::drives(m_motionState, m_motionReason),
                        DeviceStatus::ioBoard(io->isConnected(), status, m_ioError),
                        DeviceStatus::camera(capture->state(), capture->stateMessage(), double(m_resultTimes.size()) / kRateWindow));
    m_panel->setProduction(m_counters, now);
}

void CellPage::showAlarm(const QString &source, const QString &severity, const QString &message)
{
    const Severity s = severity == QLatin1String("alarm") ? Severity::Error
                     : severity == QLatin1String("warning") ? Severity::Warning : Severity::Ok;
    m_alarm->setText(tr("Last %1 (%2): %3").arg(severity, source, message));
    m_alarm->setStyleSheet(colors::statusStyleSheet(s));
    m_alarm->setVisible(true);
}

QString CellPage::lastAlarm() const { return m_alarm->isVisibleTo(this) ? m_alarm->text() : QString(); }

} // namespace deltapick::ui
