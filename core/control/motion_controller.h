#pragma once
/// The control worker: bus-synchronous joint control of the delta robot over its drive buses.
///
/// One cycle = read every drive's position on every bus (in parallel across buses) → sample the
/// active motion at the measurement's timestamp → IK → joint controller → limiter → write every
/// drive's velocity → (one step of a pending device-control sequence) → next cycle, at once. The cycle
/// period is therefore what the buses allow (drives-modbus.md), measured and published, never assumed.
///
/// Lives in its own thread (see MotionThread); every public slot must be called in that thread.
/// Safety rules it keeps: motion only when every drive is enabled and the joints are referenced;
/// any fault (a drive that stops answering, a lost bus, following error, encoder jump, a drive alarm)
/// writes zero velocity to every drive in the same cycle and quick-stops them; the destructor and
/// shutdown() leave every reachable drive at zero speed and disabled.

#include "core/control/cycle_statistics.h"
#include "core/control/cycle_time_split.h"
#include "core/control/joint_controller.h"
#include "core/control/joint_limiter.h"
#include "core/control/motion_types.h"
#include "core/control/telemetry_ring.h"
#include "core/drivebus/transaction.h"
#include "core/kinematics/delta_kinematics.h"
#include "core/kinematics/workspace.h"
#include "core/motion/trajectory.h"

#include <QElapsedTimer>
#include <QObject>
#include <QVector>
#include <QTimer>

#include <array>
#include <functional>
#include <limits>
#include <memory>

namespace deltapick::drivebus {
class DriveBus;
}

namespace deltapick::control {

using TelemetryBuffer = TelemetryRing<TelemetrySample, 8192>;

class MotionController : public QObject
{
    Q_OBJECT

public:
    MotionController(const MotionConfig &config, std::shared_ptr<TelemetryBuffer> telemetry, QObject *parent = nullptr);
    ~MotionController() override;

    [[nodiscard]] MotionState state() const { return m_state; }
    [[nodiscard]] bool referenced() const { return m_referenced; }
    [[nodiscard]] const MotionConfig &config() const { return m_config; }
    [[nodiscard]] CycleStatistics statistics() const { return m_stats.compute(); }
    /// Last measured joints and their FK pose (valid once connected).
    [[nodiscard]] kinematics::JointVector measuredJoints() const { return m_q; }
    [[nodiscard]] kinematics::Pose measuredPose() const { return m_pose; }
    /// The pose the controller holds when idle (FK of its joint set-point): where a new trajectory must
    /// start. Differs from measuredPose() by the settling error right after a move or a jog.
    [[nodiscard]] kinematics::Pose holdPose() const;

public slots:
    void connectDrives();
    void disconnectDrives();
    /// Referencing, "set the current pose as a known pose": the joints are where IK(knownPose) says.
    /// Allowed while connected or enabled and idle. Emits referenced() with the new zero offsets.
    void referenceAt(const deltapick::kinematics::Pose &knownPose);
    /// Uses stored zero offsets (from the configuration) as the reference.
    void acceptStoredReference();
    void enableDrives();
    void disableDrives();
    /// Starts a checked trajectory from the current position. Refused (trajectoryFinished(false, why))
    /// unless enabled, idle and the trajectory passes the sample-by-sample check.
    /// `startAt` anchors the trajectory's t = 0 to a steady-clock time [s since the steady clock's
    /// epoch, the time base of vision::Frame]: every cycle then samples it at its own measurement time
    /// minus startAt (holding the start pose until then), so a motion planned against the moving belt
    /// meets the belt whatever the queueing delay. Refused when startAt lies more than one cycle in the
    /// past. NaN (the default): t = 0 is the first cycle after the call.
    void runTrajectory(std::shared_ptr<const deltapick::motion::Trajectory> trajectory,
                       double startAt = std::numeric_limits<double>::quiet_NaN());
    /// Steady-clock time [s] of the controller's clock origin (its construction); add a controller time
    /// to get the time base of runTrajectory()'s startAt.
    [[nodiscard]] double clockOrigin() const { return double(m_startNs) * 1e-9; }
    /// Hold-to-jog: velocity per joint [rad/s] or per tool axis [m/s, rad/s]; must be repeated within
    /// jogTimeout or the jog stops. A zero velocity stops at once.
    void jog(deltapick::control::JogMode mode, const Eigen::Vector4d &velocity);
    /// Path-preserving stop: slows the path speed to zero over stopDuration.
    void stop();
    /// Zero speed and drive quick stop (controlword 0x0B); the drives must be re-enabled.
    void quickStop(const QString &reason);
    /// Zero speed, quick stop and disable; needs resetFault().
    void emergencyStop(const QString &reason);
    void resetFault();
    /// Zero speed, disable, close the buses; waits at most `timeoutMs` for the drives to confirm.
    void shutdown(int timeoutMs = 300);

signals:
    void stateChanged(deltapick::control::MotionState state, const QString &reason);
    void faultRaised(const QString &message);
    void trajectoryFinished(bool completed, const QString &message);
    /// Zero offsets [increments] per bus and drive after referencing.
    void referencedOffsets(const QVector<QVector<qint64>> &offsets);
    void statisticsUpdated(const deltapick::control::CycleStatistics &statistics);
    void jogLimited(const QString &message);
    /// This PC held the motion thread off, ready to run, for more than kHeldOffReport in one cycle
    /// (cycle_time_split.h); `message` starts with "machine stall:". At most every 250 ms: the
    /// cycles held back meanwhile are counted into the next message (and all are in statistics()).
    void machineStall(const QString &message);

private:
    struct DriveRuntime
    {
        std::int64_t raw = 0;      ///< unwrapped increments
        bool hasRaw = false;
        int misses = 0;            ///< consecutive failed transactions
        int corrupted = 0;         ///< consecutive cycles whose answer failed its CRC
        double sampleTime = 0.0;   ///< [s since start]
    };
    enum class Phase { Idle, Read, Write, Sequence };
    using SequenceStep = std::function<drivebus::TransactionBatch(const drivebus::DriveBusConfig &)>;
    using SequenceCheck = std::function<QString(int bus, const drivebus::TransactionResults &)>;
    struct Sequence
    {
        SequenceStep step;
        SequenceCheck check; ///< returns "" when the step succeeded on that bus
        std::function<void(bool ok, const QString &why)> done;
        int attempts = 0; ///< extra attempts made after a timeout or a garbled reply
    };
    /// A device-control step whose replies timed out or were garbled is sent again, up to this many
    /// times in all: one lost reply on a loaded host must not fail an enable or a fault reset.
    static constexpr int kSequenceAttempts = 3;

    void setState(MotionState state, const QString &reason);
    void raiseFault(const QString &message, bool emergency);
    void startCycle();
    void onBatchFinished(int bus, quint64 token, const drivebus::TransactionResults &results);
    void onBusLost(int bus, const QString &reason);
    /// Starts the deadline of the phase whose batches were just submitted.
    void armPhaseDeadline();
    void onPhaseDeadline();
    void processReads();
    void computeCommands(double period);
    void startWrites();
    void finishCycle();
    void queueSequence(Sequence sequence);
    [[nodiscard]] double now() const;
    [[nodiscard]] bool allBusesOpen() const;
    [[nodiscard]] QString driveName(int bus, int drive) const;
    bool desiredJoints(double t, kinematics::JointVector &q, const kinematics::JointVector &previous) const;
    bool desiredJoint(int joint, double t, double &q) const;
    void holdCurrentPosition();
    void advanceJog(double period);

    MotionConfig m_config;
    std::shared_ptr<TelemetryBuffer> m_telemetry;
    kinematics::DeltaKinematics m_kin;
    kinematics::WorkspaceEnvelope m_envelope;
    JointLimiter m_limiter;
    std::array<JointController, 4> m_controllers;
    QVector<drivebus::DriveBus *> m_buses;
    QVector<QVector<DriveRuntime>> m_drives;
    QVector<drivebus::TransactionResults> m_results;

    MotionState m_state = MotionState::Disconnected;
    Phase m_phase = Phase::Idle;
    int m_outstanding = 0;
    quint64 m_token = 0;
    std::uint64_t m_cycle = 0;
    double m_lastPeriod = 0.0; ///< this cycle's sample-to-sample period [s] (telemetry)
    CycleTimeAccount m_timeAccount; ///< where the thread's time went between two cycles
    CycleTimeSplit m_lastSplit;     ///< ... in this cycle
    ReportLimiter m_stallReports;   ///< machineStall() at most every 250 ms
    bool m_referenced = false;
    std::int64_t m_startNs = 0; ///< steady clock at construction [ns]
    QTimer m_cycleTimer;
    QTimer m_reconnectTimer;
    QTimer m_phaseDeadline;
    int m_phaseDeadlineMs = 0; ///< the armed deadline, for the message
    QElapsedTimer m_phaseArmed; ///< since the deadline was armed
    bool m_phaseDeadlineRenewed = false; ///< renewed once already because this thread was held off

    kinematics::JointVector m_q = kinematics::JointVector::Zero();
    kinematics::JointVector m_qPrev = kinematics::JointVector::Zero();
    kinematics::Pose m_pose;
    kinematics::JointVector m_qd = kinematics::JointVector::Zero();
    kinematics::JointVector m_hold = kinematics::JointVector::Zero();
    kinematics::Pose m_holdPose;
    Eigen::Vector4d m_command = Eigen::Vector4d::Zero();
    Eigen::Vector4d m_lastCommand = Eigen::Vector4d::Zero();
    std::array<bool, 4> m_sampleFresh{true, true, true, true}; ///< joints measured in the last cycle
    double m_sampleTime = 0.0;
    double m_lastSampleTime = -1.0;
    double m_lastCycleStart = -1.0;
    double m_horizon = 0.02;    ///< measured: sample → write taking effect [s], mean over joints
    /// Per joint: when its position was sampled [s since start] and how long after that its new
    /// command takes effect [s]. The four positions of one cycle are read milliseconds apart.
    std::array<double, 4> m_jointSampleTime{};
    std::array<double, 4> m_jointHorizon{0.02, 0.02, 0.02, 0.02};
    /// Per joint: the last good sample (angle [rad], time [s]) for the encoder plausibility check.
    std::array<bool, 4> m_goodSample{};
    std::array<double, 4> m_goodTime{};
    std::array<double, 4> m_goodAngle{};
    std::uint32_t m_cycleErrors = 0;
    bool m_sequenceInCycle = false; ///< the last cycle carried a sequence step: its period is not typical

    std::shared_ptr<const motion::Trajectory> m_trajectory;
    double m_trajectoryTime = 0.0;
    double m_timeRate = 1.0;
    double m_trajectoryAnchor = std::numeric_limits<double>::quiet_NaN(); ///< controller time of t = 0 [s]; NaN: free-running
    bool m_stopping = false;

    JogMode m_jogMode = JogMode::Joint;
    Eigen::Vector4d m_jogVelocity = Eigen::Vector4d::Zero();
    double m_jogDeadline = 0.0;
    bool m_jogging = false;

    std::vector<Sequence> m_sequences;
    QVector<int> m_safeStopBuses; ///< buses that owe their drives a zero + quick stop once idle
    int m_statusRoundRobin = 0;
    CycleStatisticsWindow m_stats;
};

} // namespace deltapick::control

Q_DECLARE_METATYPE(deltapick::control::MotionState)
Q_DECLARE_METATYPE(deltapick::control::CycleStatistics)
