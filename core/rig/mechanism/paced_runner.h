#pragma once
/// Runs a step function in its own thread, either paced against the monotonic clock at a real-time
/// factor or free-running (as fast as it goes, for benchmarks).
///
/// Paced: step k is released at t0 + k · period / realTimeFactor (absolute deadlines with
/// clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME), so sleeping errors do not accumulate). It never runs
/// ahead of its schedule. Behind it (the thread was not scheduled for a while), it runs the missed steps
/// back to back, so that the simulated world keeps the wall clock's time: a belt does not pause because
/// the PC was busy. When it falls more than maxCatchUpSteps behind (a host too slow for real time) it
/// counts an overrun, adds the time it gives up to lostTime() and restarts the schedule from now: from
/// then on the world is that much behind the wall clock, which the clients (camera time stamps, the
/// conveyor's encoder) see as a belt that paused.
/// Stopping is bounded by one step plus one period / realTimeFactor.
///
/// The runner knows nothing about what it steps: the step function owns any locking needed by the
/// threads that read its state.

#include <atomic>
#include <cstdint>
#include <functional>
#include <thread>

namespace deltapick::rig {

struct PacedRunnerOptions
{
    double period = 1.0e-3;     ///< simulated time per step [s]
    double realTimeFactor = 1.0; ///< simulated seconds per wall second (> 0)
    bool freeRunning = false;    ///< ignore the clock: step as fast as possible
    int maxCatchUpSteps = 10;    ///< steps behind schedule caught up; more is an overrun that resets it
    /// SCHED_FIFO priority [1, 99] the paced thread asks for (platform/thread_scheduling.h); 0 = normal
    /// scheduling. Never when free-running: a real-time thread that never sleeps would take a core.
    int realTimePriority = 0;
    /// A lag beyond this [s] counts as one hold-off (holdOffs()): the host did not run the thread for
    /// that long. 25 ms is far beyond what a paced real-time thread sees on a PC that keeps time (< 10 ms).
    double holdOffThreshold = 0.025;
};

class PacedRunner
{
public:
    /// Called once per step on the runner's thread; return false to end the run.
    using StepFunction = std::function<bool()>;

    explicit PacedRunner(const PacedRunnerOptions &options = {});
    ~PacedRunner();
    PacedRunner(const PacedRunner &) = delete;
    PacedRunner &operator=(const PacedRunner &) = delete;

    /// Starts the thread. False (and nothing happens) if it is already running or `step` is empty.
    bool start(StepFunction step);
    /// Asks the thread to end and joins it. Safe to call when not running.
    void stop();

    [[nodiscard]] bool running() const { return m_running.load(); }
    [[nodiscard]] std::uint64_t steps() const { return m_steps.load(); }
    [[nodiscard]] std::uint64_t overruns() const { return m_overruns.load(); }
    /// Wall time given up by the overruns [s]: how far the simulated world is behind the wall clock.
    [[nodiscard]] double lostTime() const { return double(m_lostNanos.load()) * 1e-9; }
    /// The longest the thread has been behind its schedule [s] (how long the host held it off).
    [[nodiscard]] double maxLag() const { return double(m_maxLagNanos.load()) * 1e-9; }
    /// Times the thread fell more than options().holdOffThreshold behind its schedule (one per episode:
    /// the steps caught up after it do not count again).
    [[nodiscard]] std::uint64_t holdOffs() const { return m_holdOffs.load(); }
    /// The longest lag of the latest such episode [s]; 0 before the first.
    [[nodiscard]] double lastHoldOff() const { return double(m_lastHoldOffNanos.load()) * 1e-9; }
    /// Simulated time / wall time of the last (or current) run; 0 before the first step.
    [[nodiscard]] double achievedRealTimeFactor() const { return m_achievedFactor.load(); }
    [[nodiscard]] const PacedRunnerOptions &options() const { return m_options; }
    /// The steady-clock time [s] (CLOCK_MONOTONIC, std::chrono::steady_clock) at which the step being run,
    /// or the last one, was due: the wall time its result stands for, to within one step. Behind the
    /// clock while the runner catches up after a hold-off. For the step function to read (free-running:
    /// the time the step began).
    [[nodiscard]] double stepDue() const { return double(m_dueNanos.load()) * 1e-9; }
    /// Whether the thread of the current (or last) run got SCHED_FIFO, as the kernel reported it.
    [[nodiscard]] bool realTime() const { return m_realTime.load(); }

private:
    void run(StepFunction step);

    PacedRunnerOptions m_options;
    std::thread m_thread;
    std::atomic<bool> m_stop{false};
    std::atomic<bool> m_running{false};
    std::atomic<std::uint64_t> m_steps{0};
    std::atomic<std::uint64_t> m_overruns{0};
    std::atomic<std::int64_t> m_lostNanos{0};
    std::atomic<std::int64_t> m_maxLagNanos{0};
    std::atomic<std::uint64_t> m_holdOffs{0};
    std::atomic<std::int64_t> m_lastHoldOffNanos{0};
    std::atomic<double> m_achievedFactor{0.0};
    std::atomic<std::int64_t> m_dueNanos{0};
    std::atomic<bool> m_realTime{false};
};

} // namespace deltapick::rig
