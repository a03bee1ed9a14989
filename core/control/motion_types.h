#pragma once
/// Shared value types of the motion controller: its states, its configuration snapshot, the
/// per-cycle telemetry sample and the bus statistics.

#include "core/control/joint_controller.h"
#include "core/control/joint_limiter.h"
#include "core/drivebus/bus_config.h"
#include "core/kinematics/geometry.h"
#include "core/motion/limits.h"

#include <QMetaType>
#include <QVector>

#include <array>
#include <cstdint>

namespace deltapick::control {

/// disconnected → connected (drives readable, motion forbidden) → enabled (referenced, idle) →
/// moving → stopping → enabled; fault and e-stop from anywhere (both need resetFault()).
/// Hold-to-jog: per joint [rad/s] or per tool axis [m/s, rad/s].
enum class JogMode { Joint, Cartesian };

enum class MotionState { Disconnected, Connected, Enabled, Moving, Stopping, Fault, EStop };

[[nodiscard]] const char *motionStateName(MotionState state);

/// An immutable snapshot of everything the control worker needs; the worker never reads settings
/// while it runs.
struct MotionConfig
{
    kinematics::DeltaGeometry geometry;
    motion::DriveTrain driveTrain;
    ControllerGains gains;
    QVector<drivebus::DriveBusConfig> buses;
    double followingErrorLimit = 0.10; ///< |q_d − q| that stops the robot [rad]; 0 = not checked
    int missedCyclesLimit = 2;         ///< consecutive failed transactions of one drive that fault it
    /// Consecutive cycles in which one drive's answer failed its CRC that fault it. Such a drive is
    /// alive (it answered), so noise on the line is given longer than silence before it stops the robot.
    int corruptedCyclesLimit = 5;
    int statusPollEvery = 4;           ///< read one drive's statusword every N cycles (round robin)
    double stopDuration = 0.25;        ///< path-preserving stop: time to bring the path speed to 0 [s]
    double minCyclePeriod = 0.0;       ///< wait at least this long between cycle starts [s]; 0 = bus-synchronous
    double jogTimeout = 0.25;          ///< hold-to-jog: a jog command not refreshed for this long stops [s]
    /// A phase of the cycle (reads, writes, a device-control step) whose batches have not all reported
    /// after this long per transaction (+ 100 ms) faults the controller as stalled [ms]. 0: the
    /// bus's own bound, a timeout and the wait for a late reply for every transaction (DriveBus), so it
    /// fires only when a bus broke its promise to end every transaction.
    int phaseDeadlinePerTransactionMs = 0;
    /// SCHED_FIFO priority [1, 99] the motion thread asks for; 0 = normal scheduling. Linux ignores
    /// QThread's priorities, so without it the loop competes with vision for the cores
    /// (thread_scheduling.h). 30: below the kernel's threaded interrupt handlers (50).
    int realTimePriority = 30;

    [[nodiscard]] JointLimiterConfig limiterConfig() const;
};

/// One control cycle, as the telemetry ring stores it (trivially copyable).
struct TelemetrySample
{
    std::uint64_t cycle = 0;
    double time = 0.0;     ///< sample time of the measurement, seconds since the controller started
    double period = 0.0;   ///< measured cycle period [s]
    std::int32_t state = 0;
    std::array<double, 4> desired{};  ///< q_d [rad]
    std::array<double, 4> measured{}; ///< q [rad]
    std::array<double, 4> command{};  ///< velocity command after the limiter [rad/s]
    std::array<double, 4> desiredPose{};  ///< x, y, z [m], φ [rad] of the set-point
    std::array<double, 4> measuredPose{}; ///< FK of q
    std::uint32_t commErrors = 0; ///< failed transactions in this cycle
};

/// [s] A control period longer than this is a late cycle, counted and logged. While a cycle is late the
/// drives run on at their last speed command: at a joint acceleration of 30 rad/s² a gap of 140 ms is
/// ½·a·t² = 0.29 rad of following error.
inline constexpr double kLateCyclePeriod = 0.050;

/// Cycle period statistics over a sliding window, and since the start.
struct CycleStatistics
{
    std::uint64_t cycles = 0;
    double meanPeriod = 0.0;   ///< [s]
    double medianPeriod = 0.0; ///< [s]
    double p99Period = 0.0;    ///< [s]
    double maxPeriod = 0.0;    ///< [s]
    double p99Jitter = 0.0;    ///< p99 |T_k − median| [s]
    // Since the start (the figures above describe the last window of cycles only):
    double longestPeriod = 0.0;     ///< [s] the longest period
    std::uint64_t lateCycles = 0;   ///< periods longer than kLateCyclePeriod
    std::uint64_t heldOffCycles = 0; ///< cycles in which this PC held the thread off > kHeldOffReport (cycle_time_split.h)
    double longestHeldOff = 0.0;     ///< [s] the longest of those waits for a CPU
    std::uint64_t commErrors = 0;
    std::uint64_t crcErrors = 0;
    std::uint64_t timeouts = 0;
};

} // namespace deltapick::control

Q_DECLARE_METATYPE(deltapick::control::JogMode)
