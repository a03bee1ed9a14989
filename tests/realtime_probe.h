#pragma once
// Tests of real-time scheduling: whether this process may put a thread under SCHED_FIFO, tried on a
// throw-away thread, so a test expects the right thing as root, with an rtprio limit and without one.

#include <sched.h>

#include <thread>

namespace deltapick::test {

inline bool realTimeAllowed(int priority)
{
    bool allowed = false;
    std::thread probe([&] {
        sched_param p{};
        p.sched_priority = priority;
        allowed = sched_setscheduler(0, SCHED_FIFO, &p) == 0;
    });
    probe.join();
    return allowed;
}

} // namespace deltapick::test
