find_package(Threads REQUIRED)
deltapick_add_test(NAME test_priority_inheritance_mutex SOURCES test_priority_inheritance_mutex.cpp
                   LIBS deltapick::platform Threads::Threads LABELS unit TIMEOUT 60)
deltapick_add_test(NAME test_thread_cpu_clock SOURCES test_thread_cpu_clock.cpp
                   LIBS deltapick::platform Threads::Threads LABELS unit TIMEOUT 60)
