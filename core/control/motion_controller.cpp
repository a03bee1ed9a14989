#include "core/control/motion_controller.h"

#include "core/control/emergency_frames.h"

#include "core/control/drive_commands.h"
#include "core/control/motion_controller_util.h"
#include "core/drivebus/drive_bus.h"
#include "core/drivebus/kinco_requests.h"
#include "core/drives/ds402.h"
#include "core/drives/kinco_registers.h"
#include "core/drives/kinco_units.h"
#include "core/modbus/wire_timing.h"
#include "core/motion/trajectory_check.h"

#include <QEventLoop>
#include <QLoggingCategory>

#include <algorithm>
#include <chrono>
#include <cmath>

Q_LOGGING_CATEGORY(lcMotion, "deltapick.motion")

namespace deltapick::control {

using drivebus::DriveBus;
using drivebus::Transaction;
using drivebus::TransactionResults;
using kinematics::JointVector;
using kinematics::Pose;
namespace kinco = drives::kinco;
namespace ds402 = drives::ds402;

using namespace detail;


MotionController::MotionController(const MotionConfig &config, std::shared_ptr<TelemetryBuffer> telemetry, QObject *parent)
    : QObject(parent)
    , m_config(config)
    , m_telemetry(std::move(telemetry))
    , m_kin(config.geometry)
    , m_limiter(config.limiterConfig())
    , m_cycleTimer(this)
    , m_reconnectTimer(this)
    , m_phaseDeadline(this)
{
    qRegisterMetaType<MotionState>();
    qRegisterMetaType<CycleStatistics>();
    qRegisterMetaType<JogMode>();
    m_startNs = steadyNs();
    m_envelope = kinematics::WorkspaceEnvelope::compute(m_kin);
    for (auto &c : m_controllers)
        c.setGains(config.gains);
    m_pose = m_kin.homePose();
    m_holdPose = m_pose;
    m_cycleTimer.setSingleShot(true);
    m_cycleTimer.setTimerType(Qt::PreciseTimer);
    connect(&m_cycleTimer, &QTimer::timeout, this, &MotionController::startCycle);
    m_reconnectTimer.setInterval(1000);
    connect(&m_reconnectTimer, &QTimer::timeout, this, &MotionController::connectDrives);
    m_phaseDeadline.setSingleShot(true);
    connect(&m_phaseDeadline, &QTimer::timeout, this, &MotionController::onPhaseDeadline);
}

MotionController::~MotionController()
{
    shutdown(200);
}

double MotionController::now() const
{
    return double(steadyNs() - m_startNs) * 1e-9;
}

QString MotionController::driveName(int bus, int drive) const
{
    const auto &b = m_config.buses.value(bus);
    const auto &d = b.drives.value(drive);
    return QStringLiteral("drive of joint %1 (%2, id %3)").arg(d.joint + 1).arg(b.name).arg(d.slaveId);
}

void MotionController::setState(MotionState state, const QString &reason)
{
    if (state == m_state && reason.isEmpty())
        return;
    if (state != m_state)
        qCInfo(lcMotion) << motionStateName(m_state) << "->" << motionStateName(state) << reason;
    m_state = state;
    emit stateChanged(state, reason);
}

bool MotionController::allBusesOpen() const
{
    if (m_buses.isEmpty())
        return false;
    for (const DriveBus *b : m_buses) {
        if (!b->isOpen())
            return false;
    }
    return true;
}

// --- the cycle --------------------------------------------------------------------------------

void MotionController::startCycle()
{
    if (m_phase != Phase::Idle || !allBusesOpen())
        return;
    m_lastCycleStart = now();
    m_phase = Phase::Read;
    m_outstanding = int(m_buses.size());
    const quint64 token = ++m_token;
    const bool pollStatus = m_config.statusPollEvery > 0 && m_cycle % std::uint64_t(m_config.statusPollEvery) == 0;
    m_statusRoundRobin += pollStatus ? 1 : 0;
    for (int b = 0; b < int(m_buses.size()); ++b) {
        const auto &cfg = m_config.buses[b];
        const int statusDrive = pollStatus ? m_statusRoundRobin % int(cfg.drives.size()) : -1;
        const auto batch = cyclicReadBatch(cfg, statusDrive);
        if (!m_buses[b]->submit(batch, token)) {
            TransactionResults failed(batch.size());
            for (int i = 0; i < int(batch.size()); ++i) {
                failed[i].drive = batch[i].drive;
                failed[i].error = drivebus::TransactionError::Connection;
                failed[i].message = QStringLiteral("bus not open");
                failed[i].replyTimeNs = steadyNs();
            }
            onBatchFinished(b, token, failed);
        }
    }
    armPhaseDeadline();
}

void MotionController::onBatchFinished(int bus, quint64 token, const TransactionResults &results)
{
    if (bus < 0 || bus >= int(m_results.size()))
        return;
    if (m_safeStopBuses.contains(bus) && !m_buses[bus]->busy() && m_buses[bus]->isOpen()) {
        m_safeStopBuses.removeAll(bus);
        m_buses[bus]->submit(controlwordBatch(m_config.buses[bus], ds402::control::QuickStop), ++m_token);
        return;
    }
    if (token != m_token || m_phase == Phase::Idle)
        return;
    m_results[bus] = results;
    if (--m_outstanding > 0)
        return;
    switch (m_phase) {
    case Phase::Read:
        processReads();
        startWrites();
        break;
    case Phase::Write: {
        // Measure each joint's horizon: from its position sample to the moment its new command is in
        // the drive (the write reply's end, less the reply's own time on the wire).
        double horizonSum = 0.0;
        for (int b = 0; b < int(m_results.size()); ++b) {
            const auto &cfg = m_config.buses[b];
            const modbus::SerialLine line{cfg.baud, cfg.bitsPerCharacter()};
            const double replyWire = cfg.transport == drivebus::BusTransport::RtuSerial
                                         ? std::chrono::duration<double>(modbus::frameTime(8, line)).count()
                                         : 0.0;
            for (const auto &r : m_results[b]) {
                if (!r.ok() || r.drive < 0 || r.drive >= int(cfg.drives.size()))
                    continue;
                const auto j = std::size_t(cfg.drives[r.drive].joint);
                const double h = double(r.replyTimeNs - m_startNs) * 1e-9 - replyWire - m_jointSampleTime[j];
                if (h > 0.0 && h < 1.0)
                    m_jointHorizon[j] += 0.2 * (h - m_jointHorizon[j]);
            }
        }
        for (double h : m_jointHorizon)
            horizonSum += h;
        m_horizon = horizonSum / 4.0;
        if (!m_sequences.empty() && allBusesOpen()) {
            m_phase = Phase::Sequence;
            m_sequenceInCycle = true;
            m_outstanding = int(m_buses.size());
            const quint64 t = ++m_token;
            for (int b = 0; b < int(m_buses.size()); ++b) {
                if (!m_buses[b]->submit(m_sequences.front().step(m_config.buses[b]), t))
                    onBatchFinished(b, t, {});
            }
            armPhaseDeadline();
            return;
        }
        finishCycle();
        break;
    }
    case Phase::Sequence: {
        if (m_sequences.empty()) {
            finishCycle();
            break;
        }
        Sequence sequence = std::move(m_sequences.front());
        m_sequences.erase(m_sequences.begin());
        QString why;
        bool transient = false; // a reply lost or garbled on the wire: worth sending the step again
        for (int b = 0; b < int(m_results.size()) && why.isEmpty(); ++b) {
            why = sequence.check(b, m_results[b]);
            if (!why.isEmpty())
                for (const auto &r : m_results[b])
                    transient = transient || r.error == drivebus::TransactionError::Timeout || r.error == drivebus::TransactionError::Protocol;
        }
        if (!why.isEmpty() && transient && sequence.attempts + 1 < kSequenceAttempts) {
            ++sequence.attempts;
            qCInfo(lcMotion).noquote() << "retrying a device-control step:" << why;
            m_sequences.insert(m_sequences.begin(), std::move(sequence));
            finishCycle();
            break;
        }
        sequence.done(why.isEmpty(), why);
        finishCycle();
        break;
    }
    case Phase::Idle:
        break;
    }
}

void MotionController::processReads()
{
    const double previousSample = m_sampleTime;
    std::array<bool, 4> fresh{}; ///< joints sampled in this cycle
    double sampleSum = 0.0;
    int samples = 0;
    int answered = 0, expected = 0;
    m_cycleErrors = 0;
    std::uint64_t crc = 0, timeouts = 0;
    JointVector q = m_q;
    QString missingDrive;
    QString lastError;
    QString driveFault;
    bool driveAlarm = false;
    for (int b = 0; b < int(m_results.size()); ++b) {
        const auto &cfg = m_config.buses[b];
        const modbus::SerialLine line{cfg.baud, cfg.bitsPerCharacter()};
        const double replyWire = cfg.transport == drivebus::BusTransport::RtuSerial
                                     ? std::chrono::duration<double>(modbus::frameTime(9, line)).count()
                                     : 0.0;
        for (const auto &r : m_results[b]) {
            crc += std::uint64_t(r.crcErrors);
            if (r.drive < 0 || r.drive >= int(cfg.drives.size()))
                continue;
            DriveRuntime &rt = m_drives[b][r.drive];
            if (isStatusRead(r)) {
                if (!r.ok())
                    continue; // a lost status poll is retried on the next round

                const auto info = ds402::decodeStatusword(r.unit.value(0));
                const bool shouldRun = m_state == MotionState::Enabled || m_state == MotionState::Moving;
                if (info.state == ds402::State::Fault || info.state == ds402::State::FaultReactionActive) {
                    driveFault = QStringLiteral("%1 reports a fault (statusword %2)").arg(driveName(b, r.drive), hex4(r.unit.value(0)));
                    driveAlarm = true;
                }
                else if (shouldRun && info.state != ds402::State::OperationEnabled)
                    driveFault = QStringLiteral("%1 left operation enabled: %2").arg(driveName(b, r.drive), QLatin1String(ds402::stateName(info.state)));
                continue;
            }
            if (!isPositionRead(r))
                continue;
            ++expected;
            const auto raw = r.ok() ? drivebus::decodePositionIncrements(r.unit) : std::nullopt;
            if (!raw) {
                ++m_cycleErrors;
                timeouts += r.error == drivebus::TransactionError::Timeout ? 1 : 0;
                lastError = r.message;
                if (r.error == drivebus::TransactionError::Protocol && r.crcErrors > 0) {
                    ++rt.corrupted; // it answered: alive, the line is noisy
                    if (rt.corrupted >= m_config.corruptedCyclesLimit)
                        missingDrive = QStringLiteral("%1: %2 answers in a row failed their CRC (check the RS485 wiring, "
                                                      "termination and shielding)")
                                           .arg(driveName(b, r.drive)).arg(rt.corrupted);
                } else {
                    ++rt.misses;
                    if (rt.misses >= m_config.missedCyclesLimit)
                        missingDrive = QStringLiteral("%1 stopped answering (%2 cycles: %3)")
                                           .arg(driveName(b, r.drive)).arg(rt.misses).arg(r.message);
                }
                const int joint = cfg.drives[r.drive].joint;
                q[joint] += m_lastCommand[joint] * std::max(0.0, m_sampleTime - previousSample); // extrapolate one cycle
                continue;
            }
            ++answered;
            rt.misses = 0;
            rt.corrupted = 0;
            const std::int64_t extended = rt.hasRaw ? drivebus::unwrapCounter(*raw, rt.raw) : std::int64_t(*raw);
            rt.raw = extended;
            rt.hasRaw = true;
            rt.sampleTime = double(r.replyTimeNs - m_startNs) * 1e-9 - replyWire;
            sampleSum += rt.sampleTime;
            ++samples;
            const auto &drive = cfg.drives[r.drive];
            m_jointSampleTime[std::size_t(drive.joint)] = rt.sampleTime;
            fresh[std::size_t(drive.joint)] = true;
            q[drive.joint] = drivebus::jointAngleFromIncrements(drive, extended);
        }
    }
    m_sampleFresh = fresh;
    m_stats.addErrors(m_cycleErrors, crc, timeouts);
    m_sampleTime = samples > 0 ? sampleSum / samples : now();
    for (double &t : m_jointSampleTime) {
        if (t < m_sampleTime - 1.0 || t > m_sampleTime + 1.0) // a joint that did not answer this cycle
            t = m_sampleTime;
    }
    const double period = m_lastSampleTime >= 0.0 ? m_sampleTime - m_lastSampleTime : 0.0;
    m_lastSampleTime = m_sampleTime;
    m_lastPeriod = period;
    m_lastSplit = m_timeAccount.sample(steadyNs()); // where the thread's time went since the last cycle
    // A cycle that carried a device-control sequence is long by design; the statistics describe the
    // cyclic traffic only.
    if (period > 0.0 && !m_sequenceInCycle) {
        m_stats.addPeriod(period);
        if (period > kLateCyclePeriod) {
            const QString split = describeSplit(m_lastSplit);
            qCWarning(lcMotion, "late control cycle: %.0f ms since the previous sample (state %s)%s", period * 1e3,
                      motionStateName(m_state), split.isEmpty() ? "" : qPrintable(QStringLiteral("; ") + split));
        }
    }
    if (heldOff(m_lastSplit)) { // a device-control cycle too: its drives ran on meanwhile as well
        m_stats.addHeldOff(m_lastSplit.wait);
        if (const auto heldBack = m_stallReports.admit(steadyNs())) {
            const QString message = heldOffMessage(m_lastSplit, *heldBack);
            qCWarning(lcMotion).noquote() << message;
            emit machineStall(message);
        }
    }
    m_sequenceInCycle = false;

    // Encoder plausibility: no joint can move further between two of its samples than its speed
    // limit allows. Measured from the joint's last good sample, not from the last cycle: after a
    // missed read the gap is longer (and the value held meanwhile is stale).
    if (m_referenced && m_state != MotionState::Disconnected) {
        for (int j = 0; j < 4; ++j) {
            const auto uj = std::size_t(j);
            if (!fresh[uj])
                continue;
            if (m_goodSample[uj]) {
                const double gap = std::max(0.0, m_jointSampleTime[uj] - m_goodTime[uj]);
                const double maxStep = m_config.driveTrain.jointMaxVelocity() * gap * 1.5 + 0.02;
                const double step = q[j] - m_goodAngle[uj];
                if (std::abs(step) > maxStep && driveFault.isEmpty())
                    driveFault = QStringLiteral("encoder jump on joint %1: %2 rad in %3 ms").arg(j + 1).arg(step, 0, 'f', 3).arg(gap * 1e3, 0, 'f', 0);
            }
            m_goodSample[uj] = true;
            m_goodTime[uj] = m_jointSampleTime[uj];
            m_goodAngle[uj] = q[j];
        }
    } else {
        m_goodSample.fill(false);
    }
    m_qPrev = m_q;
    m_q = q;
    if (m_referenced) {
        const kinematics::FkResult fk = m_kin.forward(m_q, m_pose);
        if (fk.ok())
            m_pose = fk.pose;
    }

    if (m_state == MotionState::Disconnected && answered == expected && expected > 0) {
        // After a reconnect, keep the reference only if the counts still agree with the last position.
        if (m_referenced && (m_q - m_qPrev).cwiseAbs().maxCoeff() > 0.05 && m_cycle > 0) {
            m_referenced = false;
            setState(MotionState::Connected, QStringLiteral("drives answer again, but the encoder counts changed while disconnected: reference again"));
        } else {
            setState(MotionState::Connected, QStringLiteral("all drives answer"));
        }
        holdCurrentPosition();
    }
    if (!missingDrive.isEmpty())
        raiseFault(missingDrive, false);
    else if (!driveFault.isEmpty())
        raiseFault(driveFault, driveAlarm); // a drive alarm takes the e-stop path

    computeCommands(period > 0.0 ? period : 0.02);
}

bool MotionController::desiredJoints(double t, JointVector &q, const JointVector &previous) const
{
    const kinematics::IkResult ik = m_kin.inverse(m_trajectory->sample(t).pose, &previous);
    if (!ik.ok())
        return false;
    q = ik.joints;
    return true;
}

bool MotionController::desiredJoint(int joint, double t, double &q) const
{
    const kinematics::IkResult ik = m_kin.inverse(m_trajectory->sample(t).pose, &m_qd);
    if (!ik.ok())
        return false;
    q = ik.joints[joint];
    return true;
}

kinematics::Pose MotionController::holdPose() const
{
    const kinematics::FkResult fk = m_kin.forward(m_hold, m_pose);
    return fk.ok() ? fk.pose : m_pose;
}

void MotionController::advanceJog(double period)
{
    if (now() > m_jogDeadline) {
        m_jogging = false;
        m_jogVelocity.setZero();
        setState(MotionState::Enabled, QStringLiteral("jog released (no refresh within %1 s)").arg(m_config.jogTimeout));
        return;
    }
    if (m_jogMode == JogMode::Joint) {
        JointVector next = m_hold + m_jogVelocity * period;
        for (int j = 0; j < 4; ++j) {
            const double margin = m_limiter.softLimitMargin(j, next[j]);
            if (margin < 0.005 && m_limiter.softLimitMargin(j, next[j]) < m_limiter.softLimitMargin(j, m_hold[j])) {
                next[j] = m_hold[j];
                m_jogVelocity[j] = 0.0;
                emit jogLimited(QStringLiteral("joint %1 at its soft limit").arg(j + 1));
            }
        }
        const kinematics::FkResult fk = m_kin.forward(next, m_holdPose);
        if (fk.ok()) {
            m_hold = next;
            m_holdPose = fk.pose;
        }
        return;
    }
    Pose next = Pose::fromVector(m_holdPose.vector() + m_jogVelocity * period);
    const bool inside = m_envelope.contains(next);
    const kinematics::IkResult ik = m_kin.inverseChecked(next, &m_hold);
    if (!inside || !ik.ok()) {
        m_jogVelocity.setZero();
        emit jogLimited(inside ? QStringLiteral("jog stopped: %1").arg(QString::fromStdString(ik.message()))
                               : QStringLiteral("jog stopped at the workspace limit"));
        return;
    }
    m_holdPose = next;
    m_hold = ik.joints;
}

void MotionController::computeCommands(double period)
{
    Eigen::Vector4d u = Eigen::Vector4d::Zero();
    const bool servo = m_state == MotionState::Enabled || m_state == MotionState::Moving
                       || (m_state == MotionState::Stopping && m_trajectory);
    if (servo && m_referenced) {
        JointVector qd = m_hold, qdNext = m_hold, qdAfter = m_hold;
        const double horizon = std::clamp(m_horizon, 0.0, 2.0 * period);
        if (m_trajectory) {
            if (m_stopping) {
                m_timeRate = std::max(0.0, m_timeRate - period / std::max(m_config.stopDuration, 1e-3));
                m_trajectoryAnchor = std::numeric_limits<double>::quiet_NaN(); // the stop owns the clock now
            }
            if (std::isnan(m_trajectoryAnchor))
                m_trajectoryTime += m_timeRate * period;
            else
                m_trajectoryTime = m_sampleTime - m_trajectoryAnchor; // before the start: the start pose (clamped)
            const double t = m_trajectoryTime;
            const JointVector prev = m_qd;
            bool ok = desiredJoints(t, qd, prev);
            // Each joint at its own sample time and horizon (trajectory time runs at m_timeRate).
            for (int j = 0; j < 4 && ok; ++j) {
                const auto uj = std::size_t(j);
                const double tj = t + m_timeRate * (m_jointSampleTime[uj] - m_sampleTime);
                const double hj = std::clamp(m_jointHorizon[uj], 0.0, 2.0 * period);
                ok = desiredJoint(j, tj, qd[j]) && desiredJoint(j, tj + m_timeRate * hj, qdNext[j])
                     && desiredJoint(j, tj + m_timeRate * (hj + period), qdAfter[j]);
            }
            if (!ok) {
                raiseFault(QStringLiteral("the trajectory left the workspace at t = %1 s").arg(t, 0, 'f', 3), false);
                return;
            }
            const bool finished = t >= m_trajectory->duration();
            const bool halted = m_stopping && m_timeRate <= 0.0;
            if (finished || halted) {
                m_hold = qd;
                m_holdPose = m_trajectory->sample(std::min(t, m_trajectory->duration())).pose;
                m_trajectory.reset();
                m_stopping = false;
                setState(MotionState::Enabled, finished ? QStringLiteral("trajectory done") : QStringLiteral("stopped"));
                emit trajectoryFinished(finished, finished ? QString() : QStringLiteral("stopped before the end"));
                qdNext = qdAfter = qd;
            }
        } else if (m_jogging) {
            advanceJog(period);
            qd = m_hold;
            Eigen::Vector4d jointRate = m_jogVelocity;
            if (m_jogMode == JogMode::Cartesian) {
                const kinematics::JacobianResult j = m_kin.jacobian(m_holdPose, m_hold);
                jointRate = j.ok ? Eigen::Vector4d(j.J * m_jogVelocity) : Eigen::Vector4d::Zero();
            }
            qdNext = m_hold + jointRate * horizon;
            qdAfter = m_hold + jointRate * (horizon + period);
        }
        m_qd = qd;
        for (int j = 0; j < 4; ++j) {
            const double hj = std::clamp(m_jointHorizon[std::size_t(j)], 0.0, 2.0 * period);
            u[j] = m_controllers[std::size_t(j)].update({qd[j], qdNext[j], qdAfter[j], m_q[j], period, hj});
        }
        // Measured joints only: a joint whose answer was lost this cycle holds an extrapolated angle,
        // and an extrapolation is not a following error.
        int joint = 0;
        double followingError = 0.0;
        for (int j = 0; j < 4; ++j)
            if (m_sampleFresh[std::size_t(j)] && std::abs(qd[j] - m_q[j]) > followingError) {
                followingError = std::abs(qd[j] - m_q[j]);
                joint = j;
            }
        if (m_config.followingErrorLimit > 0.0 && followingError > m_config.followingErrorLimit) {
            // A late cycle is the likeliest cause on a loaded PC: the drives ran on at the last command.
            QString late = m_lastPeriod > kLateCyclePeriod
                               ? QStringLiteral(", after a control cycle of %1 ms").arg(m_lastPeriod * 1e3, 0, 'f', 0)
                               : QString();
            if (!late.isEmpty() && heldOff(m_lastSplit))
                late += QStringLiteral(" in which this PC held the motion thread off for %1 ms").arg(m_lastSplit.wait * 1e3, 0, 'f', 0);
            raiseFault(QStringLiteral("following error on joint %1: %2 rad (limit %3 rad)%4")
                           .arg(joint + 1).arg(qd[joint] - m_q[joint], 0, 'f', 4).arg(m_config.followingErrorLimit, 0, 'f', 3)
                           .arg(late),
                       false);
            u.setZero();
        }
        m_limiter.enforce(m_q, m_lastCommand, u, period);
    }
    if (!(m_state == MotionState::Enabled || m_state == MotionState::Moving || m_state == MotionState::Stopping))
        u.setZero();
    m_command = u;
}

void MotionController::startWrites()
{
    if (!allBusesOpen()) {
        m_phase = Phase::Idle;
        return;
    }
    m_phase = Phase::Write;
    m_outstanding = int(m_buses.size());
    const quint64 token = ++m_token;
    for (int b = 0; b < int(m_buses.size()); ++b) {
        if (!m_buses[b]->submit(cyclicWriteBatch(m_config.buses[b], m_command), token))
            onBatchFinished(b, token, {});
    }
    armPhaseDeadline();
}

void MotionController::finishCycle()
{
    m_lastCommand = m_command;
    if (m_telemetry) {
        TelemetrySample s;
        s.cycle = m_cycle;
        s.time = m_sampleTime;
        s.period = m_lastPeriod; // sample to sample, what the statistics describe (0 on the first cycle)
        s.state = std::int32_t(m_state);
        const Pose dp = m_kin.forward(m_qd, m_pose).pose;
        for (int j = 0; j < 4; ++j) {
            s.desired[std::size_t(j)] = m_qd[j];
            s.measured[std::size_t(j)] = m_q[j];
            s.command[std::size_t(j)] = m_command[j];
        }
        s.desiredPose = {dp.x, dp.y, dp.z, dp.phi};
        s.measuredPose = {m_pose.x, m_pose.y, m_pose.z, m_pose.phi};
        s.commErrors = m_cycleErrors;
        m_telemetry->push(s);
    }
    ++m_cycle;
    m_phaseDeadline.stop();
    if (m_cycle % 25 == 0)
        emit statisticsUpdated(m_stats.compute());
    m_phase = Phase::Idle;
    if (!allBusesOpen())
        return;
    const double wait = m_config.minCyclePeriod - (now() - m_lastCycleStart);
    m_cycleTimer.start(wait > 0.0 ? int(std::ceil(wait * 1000.0)) : 0);
}

void MotionController::onBusLost(int bus, const QString &reason)
{
    const QString message = QStringLiteral("%1 lost: %2").arg(m_config.buses.value(bus).name, reason.isEmpty() ? QStringLiteral("port closed") : reason);
    qCWarning(lcMotion) << message;
    raiseFault(message, false);
    m_phase = Phase::Idle;
    m_phaseDeadline.stop();
    ++m_token;
    m_sequences.clear();
    m_buses[bus]->close();
    for (int b = 0; b < int(m_buses.size()); ++b) {
        // The drives that can still hear us get zero speed and a quick stop, now or when their bus
        // finishes the batch in flight.
        if (m_buses[b]->isOpen() && !m_buses[b]->submit(controlwordBatch(m_config.buses[b], ds402::control::QuickStop), m_token))
            m_safeStopBuses << b;
    }
    setState(MotionState::Disconnected, message + QStringLiteral("; reconnecting"));
    m_reconnectTimer.start();
}

void MotionController::armPhaseDeadline()
{
    if (m_phase == Phase::Idle) {
        m_phaseDeadline.stop();
        return;
    }
    int ms = 0;
    for (const DriveBus *bus : m_buses) {
        const int perTransaction = m_config.phaseDeadlinePerTransactionMs > 0 ? m_config.phaseDeadlinePerTransactionMs
                                                                              : bus->transactionGuardMs() + bus->config().timeoutMs;
        if (bus->busy())
            ms = std::max(ms, bus->batchSize() * perTransaction + 100);
    }
    if (ms == 0)
        return; // every batch has reported already (a new phase may have armed its own)
    m_phaseDeadlineMs = ms;
    m_phaseDeadlineRenewed = false;
    m_phaseArmed.start();
    m_phaseDeadline.start(ms);
}

void MotionController::onPhaseDeadline()
{
    if (m_phase == Phase::Idle)
        return;
    // Fired well after it was due: this thread itself was not run (a PC that froze; docs/reliability.md).
    // The answers may be waiting in the ports' buffers, behind this timer in the event queue, and the
    // buses could not have finished without the thread. Blaming a bus would close it and leave its drives
    // on their last speed command until it reconnects; give the batch its deadline once more instead.
    // 20 ms: this thread is real-time; on a PC that keeps time its timers fire within a few ms.
    const qint64 overdue = m_phaseArmed.elapsed() - m_phaseDeadlineMs;
    if (!m_phaseDeadlineRenewed && overdue > 20) {
        qCWarning(lcMotion, "batch deadline noticed %lld ms after it was due: this thread was held off; "
                            "the buses get %d ms more", static_cast<long long>(overdue), m_phaseDeadlineMs);
        m_phaseDeadlineRenewed = true;
        m_phaseArmed.start();
        m_phaseDeadline.start(m_phaseDeadlineMs);
        return;
    }
    // A batch that does not report leaves the drives with their last speed command and this loop
    // waiting: the one thing the control loop must never do. Treat the bus as lost: fault, close it,
    // quick-stop the drives that can still hear us, reconnect.
    int first = -1;
    for (int b = 0; b < int(m_buses.size()); ++b) {
        if (!m_buses[b]->busy())
            continue;
        if (first < 0)
            first = b;
        else
            m_buses[b]->close();
    }
    const QString why = QStringLiteral("no result within %1 ms: the control cycle stalled").arg(m_phaseDeadlineMs);
    if (first < 0)
        qCCritical(lcMotion).noquote() << "every bus reported, but the cycle did not end:" << why;
    else
        qCCritical(lcMotion).noquote() << m_config.buses.value(first).name << why;
    onBusLost(first >= 0 ? first : 0, why);
}

} // namespace deltapick::control
