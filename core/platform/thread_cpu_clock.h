#pragma once
/// Where a thread's time went, as the Linux scheduler counted it (/proc/thread-self/schedstat).
///
/// A control cycle that came late was either busy (the thread ran: its own work), ready but not run
/// (another thread of higher priority, or the kernel, had the CPUs: this PC held it off), or asleep
/// (it waited for answers that came late). The kernel counts the first two per thread: the time on a
/// CPU and the time spent runnable in a run queue. Whatever is left of the wall time the thread slept,
/// or its virtual CPU was taken by the host (steal time, which neither counter includes).
///
/// Needs CONFIG_SCHED_INFO (Debian's and Ubuntu's kernels have it); without it available() is false.
/// Plain POSIX: the virtual rig's std::threads use it too.

#include <cstdint>
#include <optional>
#include <string_view>

namespace deltapick::platform {

struct ThreadCpuTimes
{
    std::int64_t runNs = 0;  ///< on a CPU since the thread started
    std::int64_t waitNs = 0; ///< runnable, waiting in a run queue for a CPU, since the thread started
};

/// The first two numbers of a schedstat line ("<run ns> <wait ns> <timeslices>"); nothing if malformed.
[[nodiscard]] std::optional<ThreadCpuTimes> parseSchedStat(std::string_view text);

/// The counters of the thread that constructed it. Keeps the file open (one pread per read(), no
/// allocation): cheap enough for every control cycle. Not copyable; read() from any thread.
class ThreadCpuClock
{
public:
    ThreadCpuClock();
    ~ThreadCpuClock();
    ThreadCpuClock(const ThreadCpuClock &) = delete;
    ThreadCpuClock &operator=(const ThreadCpuClock &) = delete;

    [[nodiscard]] bool available() const { return m_fd >= 0; }
    /// The constructing thread's counters now; nothing when unavailable or unreadable.
    [[nodiscard]] std::optional<ThreadCpuTimes> read() const;

private:
    int m_fd = -1;
};

} // namespace deltapick::platform
