// MotionController, second half: the operator's commands (connect, reference, enable, move, jog,
// stop paths, fault reset). Each either acts at once or queues a device-control sequence that the
// cycle runs after its write phase. The cycle itself is in motion_controller.cpp.
#include "core/control/motion_controller.h"

#include "core/control/drive_commands.h"
#include "core/control/emergency_frames.h"
#include "core/control/motion_controller_util.h"
#include "core/drivebus/drive_bus.h"
#include "core/drives/ds402.h"
#include "core/drives/kinco_units.h"
#include "core/motion/trajectory_check.h"

#include <QEventLoop>
#include <QLoggingCategory>

#include <algorithm>
#include <cmath>

Q_DECLARE_LOGGING_CATEGORY(lcMotion)

namespace deltapick::control {

using drivebus::DriveBus;
using drivebus::TransactionResults;
using kinematics::JointVector;
using kinematics::Pose;
using namespace detail;
namespace kinco = drives::kinco;
namespace ds402 = drives::ds402;

// --- lifecycle --------------------------------------------------------------------------------

void MotionController::connectDrives()
{
    if (m_buses.isEmpty()) {
        for (int b = 0; b < int(m_config.buses.size()); ++b) {
            auto *bus = new DriveBus(m_config.buses[b], this);
            connect(bus, &DriveBus::batchFinished, this,
                    [this, b](quint64 token, const TransactionResults &r) { onBatchFinished(b, token, r); });
            connect(bus, &DriveBus::connectionLost, this, [this, b](const QString &why) { onBusLost(b, why); });
            // Should this process crash, its signal handler writes zero speed to the drives of every
            // open port; the registration follows the port's descriptor (direct: same thread).
            connect(bus, &DriveBus::descriptorOpened, this, [this, b](int fd) { EmergencyFrames::registerBus(fd, m_config.buses[b]); },
                    Qt::DirectConnection);
            connect(bus, &DriveBus::descriptorClosing, this, [](int fd) { EmergencyFrames::unregisterBus(fd); }, Qt::DirectConnection);
            connect(bus, &DriveBus::connected, this, [this] {
                if (m_phase == Phase::Idle && allBusesOpen())
                    startCycle();
            });
            m_buses << bus;
            m_drives << QVector<DriveRuntime>(m_config.buses[b].drives.size());
        }
        m_results.resize(m_buses.size());
    }
    QStringList failures;
    for (int b = 0; b < int(m_buses.size()); ++b) {
        DriveBus *bus = m_buses[b];
        if (!bus->isOpen() && !bus->open())
            failures << bus->lastError();
    }
    if (!failures.isEmpty()) {
        if (!m_reconnectTimer.isActive())
            setState(MotionState::Disconnected, failures.join(QStringLiteral("; ")));
        return;
    }
    m_reconnectTimer.stop();
    if (m_phase == Phase::Idle && allBusesOpen())
        startCycle();
}

void MotionController::disconnectDrives()
{
    shutdown(300);
    setState(MotionState::Disconnected, QStringLiteral("disconnected by the operator"));
}

void MotionController::shutdown(int timeoutMs)
{
    m_cycleTimer.stop();
    m_reconnectTimer.stop();
    m_trajectory.reset();
    m_jogging = false;
    m_command.setZero();
    if (m_buses.isEmpty())
        return;
    // Let a batch in flight finish, then leave every drive at zero speed and disabled.
    QEventLoop loop;
    QTimer deadline;
    deadline.setSingleShot(true);
    connect(&deadline, &QTimer::timeout, &loop, &QEventLoop::quit);
    deadline.start(timeoutMs);
    auto anyBusy = [this] {
        for (const DriveBus *b : m_buses)
            if (b->busy())
                return true;
        return false;
    };
    m_phase = Phase::Idle;
    ++m_token; // results of the cycle in flight are ignored from now on
    while (anyBusy() && deadline.isActive())
        loop.processEvents(QEventLoop::WaitForMoreEvents, 5);
    int pending = 0;
    for (DriveBus *b : m_buses) {
        if (b->isOpen() && b->submit(controlwordBatch(b->config(), ds402::control::Shutdown), m_token))
            ++pending;
    }
    while (pending > 0 && anyBusy() && deadline.isActive())
        loop.processEvents(QEventLoop::WaitForMoreEvents, 5);
    for (DriveBus *b : m_buses)
        b->close();
    if (m_state != MotionState::Disconnected)
        setState(MotionState::Disconnected, QStringLiteral("drives stopped and disabled"));
}

void MotionController::referenceAt(const Pose &knownPose)
{
    const bool idle = m_state == MotionState::Connected || m_state == MotionState::Enabled;
    if (!idle || m_buses.isEmpty()) {
        emit faultRaised(QStringLiteral("referencing needs connected, idle drives (now %1)").arg(QLatin1String(motionStateName(m_state))));
        return;
    }
    const kinematics::IkResult ik = m_kin.inverse(knownPose);
    if (!ik.ok()) {
        emit faultRaised(QStringLiteral("cannot reference at that pose: %1").arg(QString::fromStdString(ik.message())));
        return;
    }
    QVector<QVector<qint64>> offsets;
    for (int b = 0; b < int(m_buses.size()); ++b) {
        auto drives = m_config.buses[b].drives;
        QVector<qint64> busOffsets;
        for (int d = 0; d < int(drives.size()); ++d) {
            auto &drive = drives[d];
            const DriveRuntime &rt = m_drives[b][d];
            if (!rt.hasRaw) {
                emit faultRaised(QStringLiteral("cannot reference: no position from %1 yet").arg(driveName(b, d)));
                return;
            }
            const double theta = ik.joints[drive.joint];
            drive.zeroOffset = rt.raw - kinco::jointAngleToIncrements(double(drive.direction) * theta, drive.gearRatio,
                                                                     drive.encoderResolution);
            busOffsets << qint64(drive.zeroOffset);
        }
        m_config.buses[b].drives = drives;
        m_buses[b]->setDrives(drives);
        offsets << busOffsets;
    }
    m_referenced = true;
    m_goodSample.fill(false); // the angles are counted from new zero offsets
    m_q = ik.joints;
    m_qPrev = ik.joints;
    m_qd = ik.joints;
    m_hold = ik.joints;
    m_pose = knownPose;
    m_holdPose = knownPose;
    for (auto &c : m_controllers)
        c.reset();
    emit referencedOffsets(offsets);
    setState(m_state, QStringLiteral("referenced at x %1, y %2, z %3 mm, φ %4°")
                          .arg(knownPose.x * 1e3, 0, 'f', 1).arg(knownPose.y * 1e3, 0, 'f', 1)
                          .arg(knownPose.z * 1e3, 0, 'f', 1).arg(knownPose.phi * 180 / M_PI, 0, 'f', 1));
}

void MotionController::acceptStoredReference()
{
    m_referenced = true;
    m_goodSample.fill(false);
}

void MotionController::enableDrives()
{
    if (m_state != MotionState::Connected) {
        emit faultRaised(QStringLiteral("enable needs connected, disabled drives (now %1)").arg(QLatin1String(motionStateName(m_state))));
        return;
    }
    if (!m_referenced) {
        emit faultRaised(QStringLiteral("the joints are not referenced: reference them before enabling"));
        return;
    }
    queueSequence({[](const drivebus::DriveBusConfig &b) { return enableBatch(b); },
                   [this](int bus, const TransactionResults &r) {
                       for (const auto &t : r)
                           if (!t.ok())
                               return QStringLiteral("%1: %2").arg(driveName(bus, t.drive), t.message);
                       return QString();
                   },
                   [](bool, const QString &) {}});
    queueSequence({[](const drivebus::DriveBusConfig &b) { return statusBatch(b); },
                   [this](int bus, const TransactionResults &r) {
                       for (int i = 0; i + 1 < int(r.size()); i += 2) {
                           if (!r[i].ok() || !r[i + 1].ok())
                               return QStringLiteral("%1 did not answer the status read").arg(driveName(bus, r[i].drive));
                           const std::uint16_t sw = r[i].unit.value(0);
                           const std::uint16_t err = r[i + 1].unit.value(0);
                           const auto info = ds402::decodeStatusword(sw);
                           if (info.state != ds402::State::OperationEnabled)
                               return QStringLiteral("%1 did not enable: statusword %2 (%3), errors: %4")
                                   .arg(driveName(bus, r[i].drive), hex4(sw), QLatin1String(ds402::stateName(info.state)), errorBits(err));
                       }
                       return QString();
                   },
                   [this](bool ok, const QString &why) {
                       if (!ok) {
                           raiseFault(why, false);
                           return;
                       }
                       holdCurrentPosition();
                       setState(MotionState::Enabled, QStringLiteral("drives enabled"));
                   }});
}

void MotionController::disableDrives()
{
    m_trajectory.reset();
    m_jogging = false;
    if (m_state == MotionState::Disconnected)
        return;
    queueSequence({[](const drivebus::DriveBusConfig &b) { return controlwordBatch(b, ds402::control::Shutdown); },
                   [](int, const TransactionResults &) { return QString(); },
                   [this](bool, const QString &) {
                       if (m_state == MotionState::Enabled || m_state == MotionState::Moving || m_state == MotionState::Stopping)
                           setState(MotionState::Connected, QStringLiteral("drives disabled"));
                   }});
}

void MotionController::holdCurrentPosition()
{
    m_hold = m_q;
    m_qd = m_q;
    m_holdPose = m_pose;
    m_lastCommand.setZero();
    for (auto &c : m_controllers)
        c.reset();
}

// --- motion requests --------------------------------------------------------------------------

void MotionController::runTrajectory(std::shared_ptr<const motion::Trajectory> trajectory, double startAt)
{
    auto refuse = [this](const QString &why) { emit trajectoryFinished(false, why); };
    if (!trajectory)
        return refuse(QStringLiteral("no trajectory"));
    if (m_state != MotionState::Enabled || m_jogging)
        return refuse(QStringLiteral("motion needs enabled, idle drives (now %1)").arg(QLatin1String(motionStateName(m_state))));
    const kinematics::IkResult start = m_kin.inverse(trajectory->sample(0.0).pose, &m_hold);
    if (!start.ok())
        return refuse(QStringLiteral("trajectory start: %1").arg(QString::fromStdString(start.message())));
    const double gap = (start.joints - m_hold).cwiseAbs().maxCoeff();
    if (gap > 0.02)
        return refuse(QStringLiteral("the trajectory starts %1 rad away from the current joint position").arg(gap, 0, 'f', 3));
    const motion::TrajectoryCheck check = motion::checkTrajectory(*trajectory, m_kin, motion::JointLimits::from(m_config.driveTrain), 0.002);
    if (!check.ok())
        return refuse(QStringLiteral("trajectory refused: %1").arg(QString::fromStdString(check.message())));
    double anchor = std::numeric_limits<double>::quiet_NaN();
    if (!std::isnan(startAt)) {
        anchor = startAt - clockOrigin();
        const double late = now() - anchor;
        const double period = std::max(statistics().p99Period, 0.005);
        if (!std::isfinite(startAt) || late > period)
            return refuse(QStringLiteral("the trajectory was due %1 ms ago (more than one cycle of %2 ms)")
                              .arg(late * 1e3, 0, 'f', 1).arg(period * 1e3, 0, 'f', 1));
    }
    m_trajectory = std::move(trajectory);
    m_trajectoryAnchor = anchor;
    m_trajectoryTime = 0.0;
    m_timeRate = 1.0;
    m_stopping = false;
    m_qd = start.joints;
    setState(MotionState::Moving, QStringLiteral("trajectory of %1 s").arg(m_trajectory->duration(), 0, 'f', 3));
}

void MotionController::jog(JogMode mode, const Eigen::Vector4d &velocity)
{
    if (!velocity.allFinite()) {
        emit jogLimited(QStringLiteral("jog refused: the velocity is not a number"));
        return;
    }
    if (velocity.isZero()) {
        if (m_jogging) {
            m_jogging = false;
            setState(MotionState::Enabled, QStringLiteral("jog released"));
        }
        return;
    }
    if (!(m_state == MotionState::Enabled || (m_state == MotionState::Moving && m_jogging))) {
        emit jogLimited(QStringLiteral("jog needs enabled, idle drives (now %1)").arg(QLatin1String(motionStateName(m_state))));
        return;
    }
    Eigen::Vector4d v = velocity;
    const double vmax = m_config.driveTrain.jointMaxVelocity();
    if (mode == JogMode::Joint) {
        v = v.cwiseMax(-vmax).cwiseMin(vmax);
    } else {
        const double linear = v.head<3>().norm();
        constexpr double kMaxJogSpeed = 0.5; // [m/s] jog is for positioning, not production
        if (linear > kMaxJogSpeed)
            v.head<3>() *= kMaxJogSpeed / linear;
        v[3] = std::clamp(v[3], -3.0, 3.0);
    }
    if (!m_jogging || m_jogMode != mode) {
        m_jogMode = mode;
        m_holdPose = m_kin.forward(m_hold, m_pose).pose;
    }
    m_jogVelocity = v;
    m_jogDeadline = now() + m_config.jogTimeout;
    if (!m_jogging) {
        m_jogging = true;
        setState(MotionState::Moving, QStringLiteral("jog"));
    }
}

void MotionController::stop()
{
    if (m_jogging) {
        m_jogging = false;
        setState(MotionState::Enabled, QStringLiteral("jog stopped"));
        return;
    }
    if (m_state == MotionState::Moving && m_trajectory) {
        m_stopping = true;
        setState(MotionState::Stopping, QStringLiteral("stop requested"));
    }
}

void MotionController::quickStop(const QString &reason)
{
    const bool wasMoving = m_trajectory != nullptr;
    m_trajectory.reset();
    m_jogging = false;
    m_command.setZero();
    if (wasMoving)
        emit trajectoryFinished(false, QStringLiteral("quick stop: %1").arg(reason));
    if (m_state == MotionState::Disconnected)
        return;
    setState(MotionState::Stopping, QStringLiteral("quick stop: %1").arg(reason));
    queueSequence({[](const drivebus::DriveBusConfig &b) { return controlwordBatch(b, ds402::control::QuickStop); },
                   [](int, const TransactionResults &) { return QString(); },
                   [this, reason](bool, const QString &) {
                       if (m_state == MotionState::Stopping)
                           setState(MotionState::Connected, QStringLiteral("quick stop: %1; enable the drives again").arg(reason));
                   }});
}

void MotionController::emergencyStop(const QString &reason)
{
    const bool wasMoving = m_trajectory != nullptr;
    m_trajectory.reset();
    m_jogging = false;
    m_command.setZero();
    if (wasMoving)
        emit trajectoryFinished(false, QStringLiteral("e-stop: %1").arg(reason));
    setState(MotionState::EStop, reason);
    emit faultRaised(QStringLiteral("e-stop: %1").arg(reason));
    m_sequences.clear();
    queueSequence({[](const drivebus::DriveBusConfig &b) { return emergencyBatch(b); },
                   [](int, const TransactionResults &) { return QString(); }, [](bool, const QString &) {}});
}

void MotionController::raiseFault(const QString &message, bool emergency)
{
    if (m_state == MotionState::Fault || m_state == MotionState::EStop)
        return; // keep the first cause; a reset in progress is not interrupted
    if (emergency) {
        emergencyStop(message);
        return;
    }
    const bool wasMoving = m_trajectory != nullptr;
    m_trajectory.reset();
    m_jogging = false;
    m_command.setZero();
    if (wasMoving)
        emit trajectoryFinished(false, message);
    setState(MotionState::Fault, message);
    emit faultRaised(message);
    m_sequences.clear();
    queueSequence({[](const drivebus::DriveBusConfig &b) { return controlwordBatch(b, ds402::control::QuickStop); },
                   [](int, const TransactionResults &) { return QString(); }, [](bool, const QString &) {}});
}

void MotionController::resetFault()
{
    if (m_state != MotionState::Fault && m_state != MotionState::EStop)
        return;
    for (auto &bus : m_drives)
        for (auto &d : bus)
            d.misses = d.corrupted = 0;
    queueSequence({[](const drivebus::DriveBusConfig &b) { return faultResetBatch(b); },
                   [](int, const TransactionResults &) { return QString(); }, [](bool, const QString &) {}});
    queueSequence({[](const drivebus::DriveBusConfig &b) { return statusBatch(b); },
                   [this](int bus, const TransactionResults &r) {
                       for (int i = 0; i + 1 < int(r.size()); i += 2) {
                           if (!r[i].ok())
                               return QStringLiteral("%1 does not answer").arg(driveName(bus, r[i].drive));
                           const auto info = ds402::decodeStatusword(r[i].unit.value(0));
                           if (info.state == ds402::State::Fault || info.state == ds402::State::FaultReactionActive)
                               return QStringLiteral("%1 is still in fault: errors %2")
                                   .arg(driveName(bus, r[i].drive), errorBits(r[i + 1].ok() ? r[i + 1].unit.value(0) : 0));
                       }
                       return QString();
                   },
                   [this](bool ok, const QString &why) {
                       if (!ok) {
                           emit faultRaised(QStringLiteral("fault reset failed: %1").arg(why));
                           return;
                       }
                       holdCurrentPosition();
                       setState(MotionState::Connected, QStringLiteral("fault reset; enable the drives again"));
                   }});
}

void MotionController::queueSequence(Sequence sequence)
{
    m_sequences.push_back(std::move(sequence));
}

} // namespace deltapick::control
