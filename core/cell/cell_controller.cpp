#include "core/cell/cell_controller.h"

#include "core/control/motion_thread.h"
#include "core/io/io_board.h"
#include "core/motion/goal_post.h"
#include "core/motion/time_scaling.h"

#include <QLoggingCategory>

#include <cmath>

Q_LOGGING_CATEGORY(lcCell, "deltapick.cell")

namespace deltapick::cell {

using control::MotionState;

namespace {

QString fromView(std::string_view v) { return QString::fromLatin1(v.data(), qsizetype(v.size())); }

/// The pick window's direction and the tracker's exit follow the registration: the window is laid
/// along the belt's direction of travel as the robot sees it, and the tracker gives up on a part once
/// it is past the window's downstream end.
CellConfig oriented(CellConfig c)
{
    const Eigen::Vector3d dir = c.robotFromBelt.linear() * Eigen::Vector3d(c.tracker.direction.x(), c.tracker.direction.y(), 0.0);
    if (dir.head<2>().norm() > 1e-9)
        c.window.direction = dir.head<2>().normalized();
    const Eigen::Vector3d axisInBelt = c.robotFromBelt.inverse() * Eigen::Vector3d(0.0, 0.0, c.robotFromBelt.translation().z());
    c.tracker.exitX = axisInBelt.x() + c.window.end + 0.03;
    c.tracker.scale = c.conveyorScale;
    return c;
}

} // namespace

CellController::CellController(CellConfig config, CellDevices devices, const kinematics::DeltaKinematics &kinematics,
                               motion::JointLimits limits, QObject *parent)
    : QObject(parent),
      m_config(oriented(std::move(config))),
      m_dev(std::move(devices)),
      m_kin(kinematics),
      m_planner(kinematics, kinematics::WorkspaceEnvelope::compute(kinematics), limits, m_config.planner, m_config.window),
      m_tracker(m_config.tracker)
{
    qRegisterMetaType<CellState>();
    qRegisterMetaType<PartEvent>();
    qRegisterMetaType<PickCommand>();
    m_tick.setInterval(10);
    connect(&m_tick, &QTimer::timeout, this, &CellController::tick);
    m_planPool.setMaxThreadCount(1);
    m_planPool.setExpiryTimeout(-1); // one thread for the cell's life, not one per idle spell
    m_planPool.setObjectName(QStringLiteral("pick planner"));
    if (m_dev.motion && m_dev.motion->controller()) {
        auto *c = m_dev.motion->controller();
        connect(c, &control::MotionController::stateChanged, this, &CellController::onMotionState, Qt::QueuedConnection);
        connect(c, &control::MotionController::trajectoryFinished, this, &CellController::onTrajectoryFinished, Qt::QueuedConnection);
        connect(c, &control::MotionController::referencedOffsets, this, [this] { m_referenced = true; }, Qt::QueuedConnection);
        connect(c, &control::MotionController::jogLimited, this, &CellController::jogLimited, Qt::QueuedConnection);
        connect(c, &control::MotionController::faultRaised, this, [this](const QString &m) {
            if (m_state != CellState::Stopped)
                fault(QStringLiteral("drives"), m);
        }, Qt::QueuedConnection);
    }
    if (m_dev.io) {
        connect(m_dev.io, &io::IoBoard::statusChanged, this, &CellController::onStatus);
        connect(m_dev.io, &io::IoBoard::disconnected, this, [this] {
            if (m_state != CellState::Stopped)
                fault(QStringLiteral("io"), QStringLiteral("IO board link lost (cable, power or USB adapter)"));
        });
        connect(m_dev.io, &io::IoBoard::boardReset, this, [this](io::ResetCause cause) {
            if (m_dev.clock)
                m_dev.clock->rebase();
            if (m_state != CellState::Stopped)
                fault(QStringLiteral("io"), QStringLiteral("IO board reset (%1): conveyor stopped by the board").arg(fromView(io::resetCauseName(cause))));
        });
        connect(m_dev.io, &io::IoBoard::tripChanged, this, [this](bool tripped, io::TripCause cause) {
            if (tripped && (m_state == CellState::Running || m_state == CellState::Pausing || m_state == CellState::Paused
                            || m_state == CellState::Manual))
                fault(QStringLiteral("io"), QStringLiteral("IO board tripped: %1").arg(fromView(io::tripCauseName(cause))));
        });
        connect(m_dev.io, &io::IoBoard::errorOccurred, this, [this](const QString &m) { emit alarm(QStringLiteral("io"), QStringLiteral("warning"), m); });
    }
    if (m_dev.capture) {
        connect(m_dev.capture, &vision::CaptureWorker::stateChanged, this,
                [this](vision::CaptureWorker::State s, const QString &m) {
                    const bool bad = s == vision::CaptureWorker::State::Lost || s == vision::CaptureWorker::State::Frozen
                                     || s == vision::CaptureWorker::State::Ended;
                    // Debounced in tick(): a loaded PC can stall the camera for a few frame periods.
                    if (bad && m_cameraBadSince == 0.0) {
                        m_cameraBadSince = vision::steadyNow();
                        m_cameraProblem = m;
                    } else if (!bad) {
                        if (m_cameraBadSince > 0.0)
                            emit alarm(QStringLiteral("camera"), QStringLiteral("info"), m);
                        m_cameraBadSince = 0.0;
                    }
                }, Qt::QueuedConnection);
    }
    if (m_dev.vision)
        connect(m_dev.vision, &vision::VisionWorker::resultReady, this, &CellController::onVision, Qt::QueuedConnection);
}

CellController::~CellController()
{
    m_tick.stop();
    m_planPool.waitForDone(); // a plan in flight posts its result to this object
    if (m_dev.io && m_dev.io->isConnected()) {
        m_dev.io->setValve(false);
        m_dev.io->setConveyorSetpoint(0.0);
    }
}

void CellController::setState(CellState state, const QString &reason)
{
    if (state == m_state && reason == m_reason)
        return;
    qCInfo(lcCell).noquote() << cellStateName(m_state) << "->" << cellStateName(state) << reason;
    m_state = state;
    m_reason = reason;
    emit stateChanged(state, reason);
}

void CellController::start()
{
    const bool fromManual = m_state == CellState::Manual;
    if (m_state != CellState::Stopped && !fromManual) {
        emit alarm(QStringLiteral("cell"), QStringLiteral("warning"),
                   QStringLiteral("start ignored: the cell is %1").arg(QLatin1String(cellStateName(m_state))));
        return;
    }
    const QStringList problems = m_config.validate();
    if (!problems.isEmpty() || !m_dev.motion || !m_dev.io || !m_dev.capture || !m_dev.vision || !m_dev.clock) {
        const QString why = !problems.isEmpty()          ? problems.join(QStringLiteral("; "))
                            : !m_dev.missingReason.isEmpty() ? m_dev.missingReason
                                                             : QStringLiteral("a device is missing");
        fault(QStringLiteral("cell"), QStringLiteral("cannot start: %1").arg(why));
        return;
    }
    if (fromManual)
        leaveManual();
    m_startStep = 0;
    m_conveyorCommanded = false;
    m_atWait = false;
    m_phaseDeadline = vision::steadyNow() + m_config.deviceTimeout;
    setState(CellState::Starting, fromManual ? QStringLiteral("starting from manual operation") : QStringLiteral("connecting devices"));
    m_tick.start();
    advanceStart();
}

void CellController::pause()
{
    if (m_state == CellState::Running)
        setState(CellState::Pausing, QStringLiteral("pause requested: finishing the current pick"));
}

void CellController::resume()
{
    if (m_state != CellState::Paused)
        return;
    m_startStep = 3; // conveyor up to speed, then running
    m_conveyorCommanded = false;
    m_phaseDeadline = vision::steadyNow() + m_config.speedTimeout;
    setState(CellState::Starting, QStringLiteral("resuming: conveyor up to speed"));
}

void CellController::stop()
{
    if (m_state == CellState::Stopped || m_state == CellState::Stopping)
        return;
    if (m_state == CellState::Manual)
        leaveManual();
    m_enteringManual = false;
    if (m_state == CellState::Fault || m_state == CellState::EStop || !m_active) {
        setConveyor(0.0);
        setValve(false);
        if (m_dev.motion)
            m_dev.motion->invoke([](control::MotionController &c) { c.disableDrives(); });
        m_tick.stop();
        setState(CellState::Stopped, QStringLiteral("stopped by the operator"));
        return;
    }
    setState(CellState::Stopping, QStringLiteral("stop requested: finishing the current pick"));
}

void CellController::emergencyStop(const QString &reason) { fault(QStringLiteral("cell"), reason, true); }

void CellController::fault(const QString &source, const QString &message, bool emergency)
{
    if (m_state == CellState::EStop && !emergency)
        return; // the e-stop already holds everything; keep its cause
    if (m_state == CellState::Fault && !emergency) {
        emit alarm(source, QStringLiteral("warning"), message);
        return;
    }
    ++m_pickGeneration;
    setValve(false);
    setConveyor(0.0);
    if (m_dev.motion) {
        if (emergency)
            m_dev.motion->invoke([message](control::MotionController &c) { c.emergencyStop(message); });
        else
            m_dev.motion->invoke([message](control::MotionController &c) { c.quickStop(message); });
    }
    if (m_active) {
        if (auto t = m_tracker.track(m_active->trackId)) {
            m_tracker.markPickFailed(m_active->trackId);
            decide(*t, false, QStringLiteral("aborted"), std::nan(""), m_active->latency, m_active->bin, false);
        }
        m_active.reset();
    }
    if (m_motion == Motion::Manual)
        emit manualMoveFinished(false, message);
    m_motion = Motion::None;
    m_currentTrajectory.reset();
    m_recovering = false;
    m_enteringManual = false;
    m_manualValve = false;
    emit alarm(source, QStringLiteral("alarm"), message);
    setState(emergency ? CellState::EStop : CellState::Fault, QStringLiteral("%1: %2").arg(source, message));
    m_tick.start();
}

void CellController::recover()
{
    if (m_state != CellState::Fault && m_state != CellState::EStop)
        return;
    m_recovering = true;
    m_startStep = 0;
    m_phaseDeadline = vision::steadyNow() + m_config.deviceTimeout;
    if (m_dev.motion)
        m_dev.motion->invoke([](control::MotionController &c) { c.resetFault(); });
    if (m_dev.io && m_dev.io->isConnected())
        m_dev.io->clearTrip();
    setState(CellState::Starting, QStringLiteral("recovering: re-enabling the drives"));
}

void CellController::tick()
{
    const double now = vision::steadyNow();
    // While starting or recovering the camera is waited for (advanceStart), not faulted on: a camera
    // that was frozen comes back only after its driver (or the fault) let go.
    const bool watching = m_state == CellState::Running || m_state == CellState::Pausing;
    if (watching && m_cameraBadSince > 0.0 && now - m_cameraBadSince > m_config.cameraGrace) {
        fault(QStringLiteral("camera"), m_cameraProblem);
        return;
    }
    switch (m_state) {
    case CellState::Starting:
        if (m_enteringManual)
            advanceManualEntry();
        else if (m_recovering)
            advanceRecovery();
        else
            advanceStart();
        break;
    case CellState::Running:
    case CellState::Pausing:
    case CellState::Stopping:
        if (m_state == CellState::Running && m_lastVision > 0.0 && now - m_lastVision > m_config.cameraStaleTime) {
            fault(QStringLiteral("camera"), QStringLiteral("no vision result for %1 s").arg(now - m_lastVision, 0, 'f', 1));
            return;
        }
        if (m_state == CellState::Running) {
            const double measured = beltSpeedMeasured();
            if (measured < m_config.beltSpeed * (1.0 - 3.0 * m_config.speedTolerance)) {
                if (m_lowSpeedSince == 0.0)
                    m_lowSpeedSince = now;
                else if (now - m_lowSpeedSince > 1.0) {
                    fault(QStringLiteral("io"), QStringLiteral("conveyor stalled: %1 m/s measured for a set-point of %2 m/s")
                                                    .arg(measured, 0, 'f', 3).arg(m_config.beltSpeed, 0, 'f', 3));
                    return;
                }
            } else {
                m_lowSpeedSince = 0.0;
            }
            schedule();
        } else if (!m_active && m_motion == Motion::None) {
            setConveyor(0.0);
            if (m_state == CellState::Pausing) {
                setState(CellState::Paused, QStringLiteral("paused"));
            } else {
                if (m_dev.motion)
                    m_dev.motion->invoke([](control::MotionController &c) { c.disableDrives(); });
                m_tick.stop();
                setState(CellState::Stopped, QStringLiteral("stopped"));
            }
        }
        break;
    default:
        break;
    }
}

void CellController::advanceStart()
{
    const double now = vision::steadyNow();
    auto waiting = [&](const QString &what) {
        if (now > m_phaseDeadline)
            fault(QStringLiteral("cell"), QStringLiteral("start failed: %1").arg(what));
        else if (m_reason != what)
            setState(CellState::Starting, what);
    };
    if (!m_dev.io->isConnected())
        return waiting(QStringLiteral("waiting for the IO board"));
    const io::IoStatus io = m_dev.io->status();
    if (io.valid && io.tripped) {
        if (now - m_lastClear > 0.5) {
            m_dev.io->clearTrip();
            m_lastClear = now;
        }
        return waiting(QStringLiteral("clearing the IO board's trip (%1)").arg(fromView(io::tripCauseName(io.tripCause))));
    }
    switch (m_motionState) {
    case MotionState::Disconnected:
        if (m_startStep == 0) {
            m_dev.motion->invoke([](control::MotionController &c) { c.connectDrives(); });
            m_startStep = 1;
        }
        return waiting(QStringLiteral("connecting the drives"));
    case MotionState::Connected:
        if (m_startStep <= 1) {
            requestReferenceAndEnable();
            m_lastTarget = m_config.homePose;
            m_startFromHold = !m_config.referenceAtHome;
            m_startStep = 2;
        }
        return waiting(QStringLiteral("referencing and enabling the drives"));
    case MotionState::Fault:
    case MotionState::EStop:
        return fault(QStringLiteral("drives"), QStringLiteral("start failed: the drives are in %1").arg(QLatin1String(control::motionStateName(m_motionState))));
    case MotionState::Enabled:
    case MotionState::Moving:
    case MotionState::Stopping:
        break;
    }
    if (m_dev.capture->state() != vision::CaptureWorker::State::Running)
        return waiting(QStringLiteral("waiting for the camera (%1)").arg(m_dev.capture->stateMessage()));
    if (!m_atWait && m_motion == Motion::None && m_motionState == MotionState::Enabled) {
        // Referenced by its zero offsets (hardware), the robot starts wherever it was left: from the
        // set-point the drives hold now, once, right after they were enabled.
        if (m_startFromHold)
            m_lastTarget = holdPose();
        m_startFromHold = false;
        if ((m_lastTarget.position() - m_config.waitPose.position()).norm() > 0.002 || std::abs(m_lastTarget.phi - m_config.waitPose.phi) > 0.01)
            moveTo(m_config.waitPose);
        m_atWait = true;
    }
    if (!m_conveyorCommanded) {
        setConveyor(m_config.beltSpeed);
        m_conveyorCommanded = true;
        m_phaseDeadline = std::max(m_phaseDeadline, now + m_config.speedTimeout);
    }
    const double measured = beltSpeedMeasured();
    if (std::abs(measured - m_config.beltSpeed) > m_config.speedTolerance * m_config.beltSpeed)
        return waiting(QStringLiteral("conveyor up to speed"));
    if (m_motion != Motion::None)
        return waiting(QStringLiteral("robot to its wait pose"));
    m_lastVision = now; // the camera's staleness is counted from here
    m_lowSpeedSince = 0.0;
    m_consecutiveFailures = 0;
    setState(CellState::Running, QStringLiteral("running at %1 m/s (measured %2 m/s)").arg(m_config.beltSpeed, 0, 'f', 3).arg(measured, 0, 'f', 3));
}

void CellController::requestReferenceAndEnable()
{
    const kinematics::Pose home = m_config.homePose;
    const bool referenced = m_referenced;
    const bool atHome = m_config.referenceAtHome;
    m_dev.motion->invoke([home, referenced, atHome](control::MotionController &c) {
        if (!referenced && atHome)
            c.referenceAt(home);
        else if (!referenced)
            c.acceptStoredReference(); // the configured zero offsets
        c.enableDrives();
    });
}

void CellController::advanceRecovery()
{
    const double now = vision::steadyNow();
    if (now > m_phaseDeadline) {
        m_recovering = false;
        fault(QStringLiteral("cell"), QStringLiteral("recovery failed: drives %1, IO board %2")
                                          .arg(QLatin1String(control::motionStateName(m_motionState)),
                                               m_dev.io->isConnected() ? QStringLiteral("connected") : QStringLiteral("not connected")));
        return;
    }
    if (!m_dev.io->isConnected())
        return;
    if (m_dev.io->status().tripped) {
        if (now - m_lastClear > 0.5) {
            m_dev.io->clearTrip();
            m_lastClear = now;
        }
        return;
    }
    if (m_motionState == MotionState::Disconnected) {
        if (m_startStep == 0)
            m_dev.motion->invoke([](control::MotionController &c) { c.connectDrives(); });
        m_startStep = 1;
        return;
    }
    if (m_motionState == MotionState::Connected) {
        // Also after a fault reset (step 3): an e-stop leaves the drives disabled, and a reset that
        // overtook the e-stop's own state report must not leave them so.
        if (m_startStep != 2) {
            requestReferenceAndEnable();
            m_startStep = 2;
        }
        return;
    }
    if (m_motionState == MotionState::Fault || m_motionState == MotionState::EStop) {
        if (m_startStep != 3) {
            m_dev.motion->invoke([](control::MotionController &c) { c.resetFault(); });
            m_startStep = 3;
        }
        return;
    }
    if (m_motionState != MotionState::Enabled)
        return;
    if (m_startStep < 4) {
        const kinematics::Pose here = measuredPose();
        m_lastTarget = here;
        // Up by safeLift, but never above the safe height (safeLift over the wait pose): recovering
        // again and again must not climb into the joint limits.
        kinematics::Pose up = here;
        up.z = std::max(here.z, std::min(here.z + m_config.safeLift, m_config.waitPose.z + m_config.safeLift));
        if (up.z > here.z + 1e-4 && m_planner.envelope().contains(up))
            moveTo(up);
        m_startStep = 4;
        return;
    }
    if (m_motion != Motion::None)
        return;
    m_recovering = false;
    // Tracks that were followed through the fault may be stale (a board reset loses encoder counts):
    // forget them; parts still under the camera are found again.
    for (const vision::Track &t : m_tracker.tracks())
        if (!t.isTerminal() && t.state != vision::TrackState::Tentative)
            decide(t, false, QStringLiteral("aborted"), std::nan(""), std::nan(""), QString(), false);
    m_tracker = vision::Tracker(m_config.tracker);
    m_skipped.clear();
    m_atWait = false;
    setState(CellState::Paused, QStringLiteral("recovered: tool at a safe height; resume to continue"));
}

void CellController::moveTo(const kinematics::Pose &target)
{
    motion::GoalPostSpec spec;
    spec.start = m_lastTarget;
    spec.end = target;
    spec.liftHeight = std::max(0.0, m_config.planner.liftHeight);
    auto shape = motion::GoalPostShape::create(spec);
    double duration = 0.5;
    if (shape) {
        if (auto t = motion::minimumDuration(shape.value(), m_kin, motion::JointLimits::from(motion::DriveTrain{})))
            duration = std::max(0.3, 1.6 * t.value().duration); // set-up moves need no speed, only margin
    }
    auto trajectory = motion::GoalPostTrajectory::create(spec, duration);
    if (!trajectory) {
        fault(QStringLiteral("cell"), QStringLiteral("cannot plan the move: %1").arg(QString::fromStdString(trajectory.message())));
        return;
    }
    auto shared = std::make_shared<const motion::GoalPostTrajectory>(std::move(trajectory).value());
    m_motion = Motion::Move;
    m_lastTarget = target;
    m_currentTrajectory = shared;
    m_currentTrajectoryStart = vision::steadyNow();
    m_dev.motion->invoke([shared](control::MotionController &c) { c.runTrajectory(shared); });
}

void CellController::onMotionState(control::MotionState state, const QString &)
{
    m_motionState = state;
    if (state == MotionState::Disconnected)
        m_referenced = false;
}

void CellController::onStatus(const io::IoStatus &status)
{
    if (m_dev.clock && status.valid)
        m_dev.clock->addReport(status.receivedAt, status.encoderCount);
    if (!m_active)
        return;
    const double now = status.receivedAt;
    m_active->lastReportAt = now;
    if (now >= m_active->touchdownAt + m_config.confirmDelay && now <= m_active->arrivalAt) {
        ++m_active->reportsInWindow;
        if (status.vacuumPresent)
            m_active->vacuumSeen = true;
        else if (m_active->vacuumSeen && now > m_active->liftOffAt)
            m_active->vacuumLost = true;
    }
}

void CellController::setValve(bool open)
{
    if (m_dev.io && m_dev.io->isConnected())
        m_dev.io->setValve(open);
}

void CellController::setConveyor(double speed)
{
    if (m_dev.io && m_dev.io->isConnected())
        m_dev.io->setConveyorSetpoint(std::clamp(speed / m_config.fullScaleBeltSpeed, 0.0, 1.0));
}

double CellController::beltSpeedMeasured() const
{
    return m_dev.clock && m_dev.clock->hasSpeed() ? m_dev.clock->speed() * m_config.conveyorScale : 0.0;
}

Eigen::Vector3d CellController::beltVelocityRobot() const
{
    const Eigen::Vector3d dir(m_config.tracker.direction.x(), m_config.tracker.direction.y(), 0.0);
    return m_config.robotFromBelt.linear() * dir * beltSpeedMeasured();
}

kinematics::Pose CellController::measuredPose() const
{
    kinematics::Pose pose = m_lastTarget;
    if (m_dev.motion && m_dev.motion->controller())
        QMetaObject::invokeMethod(m_dev.motion->controller(), [&pose, c = m_dev.motion->controller()] { pose = c->measuredPose(); },
                                  Qt::BlockingQueuedConnection);
    return pose;
}

const Bin &CellController::binFor(int classIndex) const
{
    const std::size_t i = classIndex < 0 ? 0 : std::min(std::size_t(classIndex), m_config.bins.size() - 1);
    return m_config.bins[i];
}

} // namespace deltapick::cell
