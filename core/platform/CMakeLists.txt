# core/platform: what the operating system is asked for beyond Qt (real-time scheduling of a thread, where
# a thread's time went, a mutex with priority inheritance).
# Plain C++ and POSIX: the virtual rig's std::threads use it too.
deltapick_add_core_library(platform
  SOURCES
    thread_scheduling.h thread_scheduling.cpp
    priority_inheritance_mutex.h priority_inheritance_mutex.cpp
    thread_cpu_clock.h thread_cpu_clock.cpp)
