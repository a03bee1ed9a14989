#pragma once
/// A mutex with priority inheritance (PTHREAD_PRIO_INHERIT), for state that real-time threads share
/// with normal ones.
///
/// The virtual rig's plant and bus threads run under SCHED_FIFO (thread_scheduling.h), but the camera's
/// renderer and the headless run's ground truth take the same locks at normal priority. With a plain
/// std::mutex a normal thread that holds the lock can be preempted by any other normal thread (detection,
/// rendering) while the real-time thread waits for it: a priority inversion that held the plant off for
/// 100 ms in the one-hour soak. With inheritance the kernel runs the holder at the waiter's priority
/// until it unlocks. Under normal scheduling it behaves as a plain mutex.
///
/// BasicLockable and Lockable, so std::lock_guard, std::unique_lock and std::scoped_lock work; not
/// usable with std::condition_variable (use std::condition_variable_any). Not recursive.

#include <pthread.h>

namespace deltapick::platform {

class PriorityInheritanceMutex
{
public:
    PriorityInheritanceMutex();
    ~PriorityInheritanceMutex();
    PriorityInheritanceMutex(const PriorityInheritanceMutex &) = delete;
    PriorityInheritanceMutex &operator=(const PriorityInheritanceMutex &) = delete;

    void lock();
    bool try_lock();
    void unlock();

    /// True when the kernel took the inheritance protocol (false only where POSIX lacks it; the
    /// mutex then works without inheritance).
    [[nodiscard]] bool inheritsPriority() const { return m_inherits; }

private:
    pthread_mutex_t m_mutex;
    bool m_inherits = false;
};

} // namespace deltapick::platform
