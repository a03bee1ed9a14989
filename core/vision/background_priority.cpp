#include "core/vision/background_priority.h"

#if defined(__linux__)
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#endif

namespace deltapick::vision {

#if defined(__linux__)
namespace {
// On Linux a thread is a task with its own nice value: PRIO_PROCESS with the thread id sets that
// thread's alone (POSIX would say the process; Linux documents this deviation in setpriority(2)).
id_t currentThreadId() { return static_cast<id_t>(::syscall(SYS_gettid)); }
} // namespace

int currentThreadNice()
{
    errno = 0;
    const int nice = ::getpriority(PRIO_PROCESS, currentThreadId());
    return errno == 0 ? nice : 0;
}

bool lowerCurrentThreadPriority(int increment)
{
    if (increment <= 0)
        return false;
    errno = 0;
    const int now = ::getpriority(PRIO_PROCESS, currentThreadId());
    if (errno != 0)
        return false;
    return ::setpriority(PRIO_PROCESS, currentThreadId(), std::min(19, now + increment)) == 0;
}
#else
int currentThreadNice() { return 0; }
bool lowerCurrentThreadPriority(int) { return false; }
#endif

} // namespace deltapick::vision
