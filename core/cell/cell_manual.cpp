// Manual operation of the cell: entering and leaving Manual, jog, checked moves to a pose, valve and
// conveyor by hand. Nothing here moves the robot outside Manual.
#include "core/cell/cell_controller.h"

#include "core/control/motion_thread.h"
#include "core/io/io_board.h"
#include "core/motion/goal_post.h"
#include "core/motion/time_scaling.h"

#include <QLoggingCategory>

#include <cmath>

Q_DECLARE_LOGGING_CATEGORY(lcCell)

namespace deltapick::cell {

using control::MotionState;

bool CellController::manualAllowed() const { return m_state == CellState::Manual && m_motion == Motion::None; }

void CellController::enterManual()
{
    if (m_state == CellState::Paused) {
        setConveyor(0.0);
        setState(CellState::Manual, QStringLiteral("manual operation (from paused)"));
        return;
    }
    if (m_state != CellState::Stopped) {
        emit manualRefused(QStringLiteral("manual operation needs a stopped or paused cell (now %1)").arg(QLatin1String(cellStateName(m_state))));
        return;
    }
    if (!m_dev.motion || !m_dev.io) {
        emit manualRefused(QStringLiteral("manual operation needs the drives and the IO board"));
        return;
    }
    m_enteringManual = true;
    m_startStep = 0;
    m_phaseDeadline = vision::steadyNow() + m_config.deviceTimeout;
    setState(CellState::Starting, QStringLiteral("manual: connecting devices"));
    m_tick.start();
    advanceManualEntry();
}

void CellController::advanceManualEntry()
{
    const double now = vision::steadyNow();
    auto waiting = [&](const QString &what) {
        if (now > m_phaseDeadline) {
            m_enteringManual = false;
            fault(QStringLiteral("cell"), QStringLiteral("manual operation failed: %1").arg(what));
        } else if (m_reason != what) {
            setState(CellState::Starting, what);
        }
    };
    if (!m_dev.io->isConnected())
        return waiting(QStringLiteral("manual: waiting for the IO board"));
    if (m_dev.io->status().valid && m_dev.io->status().tripped) {
        if (now - m_lastClear > 0.5) {
            m_dev.io->clearTrip();
            m_lastClear = now;
        }
        return waiting(QStringLiteral("manual: clearing the IO board's trip"));
    }
    switch (m_motionState) {
    case MotionState::Disconnected:
        if (m_startStep == 0) {
            m_dev.motion->invoke([](control::MotionController &c) { c.connectDrives(); });
            m_startStep = 1;
        }
        return waiting(QStringLiteral("manual: connecting the drives"));
    case MotionState::Connected:
        if (m_startStep <= 1) {
            requestReferenceAndEnable();
            m_startStep = 2;
        }
        return waiting(QStringLiteral("manual: referencing and enabling the drives"));
    case MotionState::Fault:
    case MotionState::EStop:
        m_enteringManual = false;
        return fault(QStringLiteral("drives"), QStringLiteral("manual operation failed: the drives are in %1")
                                                   .arg(QLatin1String(control::motionStateName(m_motionState))));
    case MotionState::Enabled:
        break;
    case MotionState::Moving:
    case MotionState::Stopping:
        return waiting(QStringLiteral("manual: waiting for the robot to stand still"));
    }
    m_enteringManual = false;
    m_lastTarget = measuredPose();
    setConveyor(0.0);
    setState(CellState::Manual, QStringLiteral("manual operation"));
}

void CellController::leaveManual()
{
    if (m_motion == Motion::Manual || m_motionState == MotionState::Moving)
        m_dev.motion->invoke([](control::MotionController &c) { c.stop(); });
    setValve(false);
    m_manualValve = false;
    setConveyor(0.0);
    m_lastTarget = measuredPose();
    // The belt may have been moved by hand: what the tracker followed before is no longer where it was.
    for (const vision::Track &t : m_tracker.tracks())
        if (!t.isTerminal() && t.state != vision::TrackState::Tentative)
            decide(t, false, QStringLiteral("aborted"), std::nan(""), std::nan(""), QString(), false);
    m_tracker = vision::Tracker(m_config.tracker);
    m_skipped.clear();
    qCInfo(lcCell) << "leaving manual operation";
}

void CellController::jog(control::JogMode mode, const Eigen::Vector4d &velocity)
{
    if (!velocity.allFinite()) {
        emit manualRefused(QStringLiteral("jog refused: the velocity is not a number"));
        return;
    }
    if (velocity.isZero()) { // releasing is always allowed
        if (m_dev.motion)
            m_dev.motion->invoke([mode](control::MotionController &c) { c.jog(mode, Eigen::Vector4d::Zero()); });
        return;
    }
    if (!manualAllowed()) {
        emit manualRefused(m_state == CellState::Manual ? QStringLiteral("jog refused: a manual move is running")
                                                        : QStringLiteral("jog needs manual operation (now %1)").arg(QLatin1String(cellStateName(m_state))));
        return;
    }
    m_dev.motion->invoke([mode, velocity](control::MotionController &c) { c.jog(mode, velocity); });
}

void CellController::moveToPose(const kinematics::Pose &target, double speedFraction)
{
    auto refuse = [this](const QString &why) {
        emit manualRefused(why);
        emit manualMoveFinished(false, why);
    };
    if (!manualAllowed())
        return refuse(m_state == CellState::Manual ? QStringLiteral("move refused: another manual move is running")
                                                   : QStringLiteral("move needs manual operation (now %1)").arg(QLatin1String(cellStateName(m_state))));
    if (!target.vector().allFinite())
        return refuse(QStringLiteral("move refused: the target is not a number"));
    if (!(std::isfinite(speedFraction) && speedFraction > 0.0 && speedFraction <= 1.0))
        return refuse(QStringLiteral("move refused: speed %1 must lie in (0, 1]").arg(speedFraction));
    if (!m_planner.envelope().contains(target))
        return refuse(QStringLiteral("move refused: (%1, %2, %3) mm lies outside the workspace")
                          .arg(target.x * 1e3, 0, 'f', 1).arg(target.y * 1e3, 0, 'f', 1).arg(target.z * 1e3, 0, 'f', 1));
    const kinematics::IkResult ik = m_kin.inverseChecked(target);
    if (!ik.ok())
        return refuse(QStringLiteral("move refused: %1").arg(QString::fromStdString(ik.message())));

    motion::GoalPostSpec spec;
    // From the pose the controller holds, not the measured one: right after a move or a jog the robot
    // is still settling, and a trajectory must start at the set-point.
    spec.start = holdPose();
    spec.end = target;
    spec.liftHeight = 0.0; // rise to the higher of the two heights first, then across, then down
    spec.overlap = 0.0;
    auto shape = motion::GoalPostShape::create(spec);
    if (!shape)
        return refuse(QStringLiteral("move refused: %1").arg(QString::fromStdString(shape.message())));
    double duration = 0.3;
    if (auto t = motion::minimumDuration(shape.value(), m_kin, motion::JointLimits::from(motion::DriveTrain{})))
        duration = std::max(0.3, 1.2 * t.value().duration / speedFraction);
    auto trajectory = motion::GoalPostTrajectory::create(spec, duration);
    if (!trajectory)
        return refuse(QStringLiteral("move refused: %1").arg(QString::fromStdString(trajectory.message())));
    auto shared = std::make_shared<const motion::GoalPostTrajectory>(std::move(trajectory).value());
    m_motion = Motion::Manual;
    m_lastTarget = target;
    m_currentTrajectory = shared;
    m_currentTrajectoryStart = vision::steadyNow();
    qCInfo(lcCell).noquote() << QStringLiteral("manual move to (%1, %2, %3) mm, φ %4 rad in %5 s")
                                    .arg(target.x * 1e3, 0, 'f', 1).arg(target.y * 1e3, 0, 'f', 1).arg(target.z * 1e3, 0, 'f', 1)
                                    .arg(target.phi, 0, 'f', 3).arg(duration, 0, 'f', 2);
    m_dev.motion->invoke([shared](control::MotionController &c) { c.runTrajectory(shared); });
}

kinematics::Pose CellController::holdPose() const
{
    kinematics::Pose pose = m_lastTarget;
    if (m_dev.motion && m_dev.motion->controller())
        QMetaObject::invokeMethod(m_dev.motion->controller(), [&pose, c = m_dev.motion->controller()] { pose = c->holdPose(); },
                                  Qt::BlockingQueuedConnection);
    return pose;
}

void CellController::stopManualMotion()
{
    if (m_state != CellState::Manual || !m_dev.motion)
        return;
    m_dev.motion->invoke([](control::MotionController &c) {
        c.jog(control::JogMode::Joint, Eigen::Vector4d::Zero());
        c.stop();
    });
}

void CellController::setManualValve(bool open)
{
    if (m_state != CellState::Manual) {
        emit manualRefused(QStringLiteral("the valve is under the cell's control (now %1)").arg(QLatin1String(cellStateName(m_state))));
        return;
    }
    m_manualValve = open;
    setValve(open);
}

void CellController::setManualConveyor(double speed)
{
    if (m_state != CellState::Manual) {
        emit manualRefused(QStringLiteral("the conveyor is under the cell's control (now %1)").arg(QLatin1String(cellStateName(m_state))));
        return;
    }
    if (!(std::isfinite(speed) && speed >= 0.0 && speed <= m_config.fullScaleBeltSpeed)) {
        emit manualRefused(QStringLiteral("conveyor speed %1 m/s must lie in [0, %2]").arg(speed).arg(m_config.fullScaleBeltSpeed));
        return;
    }
    setConveyor(speed);
}

} // namespace deltapick::cell
