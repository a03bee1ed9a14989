#include "core/platform/priority_inheritance_mutex.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace deltapick::platform {

namespace {

// A failing lock or unlock means a broken invariant (unlocking a mutex this thread does not hold,
// destroying a locked one): stop here, as std::mutex's undefined behaviour would only hide it.
void check(int rc, const char *what)
{
    if (rc == 0)
        return;
    std::fprintf(stderr, "PriorityInheritanceMutex: %s failed: %s\n", what, std::strerror(rc));
    std::abort();
}

} // namespace

PriorityInheritanceMutex::PriorityInheritanceMutex()
{
    pthread_mutexattr_t attr;
    check(pthread_mutexattr_init(&attr), "pthread_mutexattr_init");
    m_inherits = pthread_mutexattr_setprotocol(&attr, PTHREAD_PRIO_INHERIT) == 0;
    check(pthread_mutex_init(&m_mutex, &attr), "pthread_mutex_init");
    pthread_mutexattr_destroy(&attr);
}

PriorityInheritanceMutex::~PriorityInheritanceMutex()
{
    pthread_mutex_destroy(&m_mutex);
}

void PriorityInheritanceMutex::lock()
{
    check(pthread_mutex_lock(&m_mutex), "lock");
}

bool PriorityInheritanceMutex::try_lock()
{
    const int rc = pthread_mutex_trylock(&m_mutex);
    if (rc == EBUSY)
        return false;
    check(rc, "try_lock");
    return true;
}

void PriorityInheritanceMutex::unlock()
{
    check(pthread_mutex_unlock(&m_mutex), "unlock");
}

} // namespace deltapick::platform
