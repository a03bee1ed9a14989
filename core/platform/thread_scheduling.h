#pragma once
/// Real-time scheduling for the calling thread.
///
/// Linux ignores QThread's priorities for normal threads: SCHED_OTHER has a single static priority, so
/// `QThread::start(QThread::TimeCriticalPriority)` leaves a control loop competing with the camera,
/// detection and rendering for the cores of a small PC. A control cycle held off for 100 ms lets the
/// drives run on at their last speed command: a following error. The motion thread (and the virtual
/// rig's threads, which stand for hardware with processors of its own) therefore ask the kernel for
/// SCHED_FIFO themselves. That needs a real-time limit for the user (RLIMIT_RTPRIO, e.g.
/// `@dialout - rtprio 40` in /etc/security/limits.d, docs/hardware-guide.md) or CAP_SYS_NICE; without
/// it the thread keeps normal scheduling and the result says so.
///
/// SCHED_RESET_ON_FORK is set with it: a program started from the thread does not inherit it.
/// No Qt here: the rig's threads are plain std::threads.

#include <string>

namespace deltapick::platform {

struct SchedulingResult
{
    bool realTime = false;   ///< the thread runs under SCHED_FIFO or SCHED_RR, read back from the kernel
    int priority = 0;        ///< its real-time priority (0 under normal scheduling)
    std::string description; ///< for the log: what the thread has, and why not what was asked
};

/// Puts the calling thread under SCHED_FIFO at `priority` (1-99; 0 asks for nothing) and reports
/// what the kernel then says the thread has. An out-of-range priority is not requested.
SchedulingResult requestRealTimeScheduling(int priority);

/// The calling thread's scheduling as the kernel reports it.
SchedulingResult currentThreadScheduling();

} // namespace deltapick::platform
