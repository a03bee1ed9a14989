#pragma once
/// Where the motion thread's time went between two control cycles: on a CPU, ready but not run, or
/// asleep (platform::ThreadCpuClock). A late cycle is then attributable, in the log and in the operator's
/// alarm:
/// - mostly **on a CPU**: DeltaPick's own work took that long (a bug to find);
/// - mostly **waiting for a CPU**: the thread was ready and this PC ran other threads instead (threads of
///   higher priority: on a virtual cell the rig's, which stand for hardware with processors of its own;
///   or the kernel). A wait beyond kHeldOffReport is reported as a machine stall (heldOffMessage()), as
///   the virtual rig reports its own (core/headless/rig_stall_watch.h);
/// - mostly **asleep**: the thread waited for answers that came late (the bus, the drives, or a virtual
///   CPU that the host took away, which no counter of the guest includes).

#include "core/platform/thread_cpu_clock.h"

#include <QString>

#include <cstdint>
#include <memory>
#include <optional>

namespace deltapick::control {

struct CycleTimeSplit
{
    bool known = false; ///< false: the first cycle, or no scheduler counters on this kernel
    double wall = 0.0;  ///< [s] since the previous cycle
    double run = 0.0;   ///< [s] of it on a CPU
    double wait = 0.0;  ///< [s] of it ready to run, waiting for a CPU
    [[nodiscard]] double asleep() const { return wall > run + wait ? wall - run - wait : 0.0; }
};

/// A late cycle in which the motion thread waited longer than this [s] for a CPU was held off by this
/// PC: the same threshold as the virtual rig's plant (PacedRunnerOptions::holdOffThreshold).
inline constexpr double kHeldOffReport = 0.025;

class CycleTimeAccount
{
public:
    CycleTimeAccount();
    ~CycleTimeAccount();

    /// The split since the previous call, `steadyNs` being now. Call it from the thread to account for:
    /// the first call opens that thread's counters (and returns known = false).
    CycleTimeSplit sample(std::int64_t steadyNs);

private:
    std::unique_ptr<platform::ThreadCpuClock> m_clock;
    std::optional<platform::ThreadCpuTimes> m_last;
    std::int64_t m_lastNs = 0;
};

/// The split between two readings of the counters, `wallNs` apart (negative deltas read as zero).
[[nodiscard]] CycleTimeSplit splitBetween(const platform::ThreadCpuTimes &before, const platform::ThreadCpuTimes &after,
                                          std::int64_t wallNs);
/// "the motion thread ran 3 ms, waited 205 ms for a CPU and slept 12 ms"; empty when not known.
[[nodiscard]] QString describeSplit(const CycleTimeSplit &split);
/// A split longer than this [s] spans idle time (no cycles ran: disconnected, reconnecting), not a cycle.
inline constexpr double kLongestCycleSplit = 1.0;
/// Whether the split says this PC held the thread off in one cycle (split.wait > kHeldOffReport). Not
/// for a split that spans idle time: its wait is the sum of many small ones.
[[nodiscard]] inline bool heldOff(const CycleTimeSplit &split)
{
    return split.known && split.wait > kHeldOffReport && split.wall <= kLongestCycleSplit;
}
/// The operator's message of a held-off cycle: starts with "machine stall:", as the rig's reports do.
/// `heldBack` more such cycles since the last report are named at the end.
[[nodiscard]] QString heldOffMessage(const CycleTimeSplit &split, std::uint64_t heldBack = 0);

/// One report per `interval` at most, so that a PC that starves the thread for seconds gives an alarm
/// every 250 ms, not one per cycle; the ones held back are counted into the next.
class ReportLimiter
{
public:
    explicit ReportLimiter(std::int64_t intervalNs = 250'000'000) : m_intervalNs(intervalNs) {}
    /// At `nowNs`: the number of reports held back since the last one if this one is to be made,
    /// nothing if it is held back (and counted).
    [[nodiscard]] std::optional<std::uint64_t> admit(std::int64_t nowNs);

private:
    std::int64_t m_intervalNs;
    std::optional<std::int64_t> m_lastNs;
    std::uint64_t m_heldBack = 0;
};

} // namespace deltapick::control
