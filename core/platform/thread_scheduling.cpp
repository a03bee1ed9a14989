#include "core/platform/thread_scheduling.h"

#include <sched.h>
#include <sys/resource.h>

#include <cerrno>
#include <cstring>

namespace deltapick::platform {

namespace {

std::string rtprioLimit()
{
    rlimit limit{};
    if (getrlimit(RLIMIT_RTPRIO, &limit) != 0)
        return "unknown";
    return limit.rlim_cur == RLIM_INFINITY ? std::string("unlimited") : std::to_string(limit.rlim_cur);
}

} // namespace

SchedulingResult currentThreadScheduling()
{
    SchedulingResult r;
    // pid 0: the calling thread (Linux schedules threads, not processes).
    const int policy = sched_getscheduler(0);
    sched_param param{};
    if (policy < 0 || sched_getparam(0, &param) != 0) {
        r.description = std::string("scheduling unknown (") + std::strerror(errno) + ")";
        return r;
    }
    const int base = policy & ~SCHED_RESET_ON_FORK;
    if (base == SCHED_FIFO || base == SCHED_RR) {
        r.realTime = true;
        r.priority = param.sched_priority;
        r.description = std::string(base == SCHED_FIFO ? "SCHED_FIFO" : "SCHED_RR") + " priority "
                        + std::to_string(param.sched_priority);
    } else {
        r.description = "normal scheduling";
    }
    return r;
}

SchedulingResult requestRealTimeScheduling(int priority)
{
    if (priority == 0) {
        SchedulingResult r = currentThreadScheduling();
        r.description += " (real-time scheduling not requested)";
        return r;
    }
    const int lowest = sched_get_priority_min(SCHED_FIFO);
    const int highest = sched_get_priority_max(SCHED_FIFO);
    if (priority < lowest || priority > highest) {
        SchedulingResult r = currentThreadScheduling();
        r.description += ": SCHED_FIFO priority " + std::to_string(priority) + " is outside " + std::to_string(lowest)
                         + ".." + std::to_string(highest) + ", not requested";
        return r;
    }
    sched_param param{};
    param.sched_priority = priority;
    const int error = sched_setscheduler(0, SCHED_FIFO | SCHED_RESET_ON_FORK, &param) == 0 ? 0 : errno;
    SchedulingResult r = currentThreadScheduling();
    if (error != 0) {
        r.description += ": SCHED_FIFO priority " + std::to_string(priority) + " refused (" + std::strerror(error)
                         + "; this user's real-time limit RLIMIT_RTPRIO is " + rtprioLimit()
                         + "): allow it with an rtprio limit in /etc/security/limits.d, docs/hardware-guide.md";
    }
    return r;
}

} // namespace deltapick::platform
