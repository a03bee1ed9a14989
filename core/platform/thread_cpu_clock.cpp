#include "core/platform/thread_cpu_clock.h"

#include <charconv>

#include <fcntl.h>
#include <unistd.h>

namespace deltapick::platform {

namespace {

/// Skips blanks, then parses one non-negative decimal number.
bool parseNumber(std::string_view &text, std::int64_t &value)
{
    while (!text.empty() && (text.front() == ' ' || text.front() == '\t'))
        text.remove_prefix(1);
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end == text.data() || value < 0)
        return false;
    text.remove_prefix(std::size_t(end - text.data()));
    return true;
}

} // namespace

std::optional<ThreadCpuTimes> parseSchedStat(std::string_view text)
{
    ThreadCpuTimes t;
    if (!parseNumber(text, t.runNs) || !parseNumber(text, t.waitNs))
        return std::nullopt;
    if (!text.empty() && text.front() != ' ' && text.front() != '\t' && text.front() != '\n')
        return std::nullopt; // "12x": not a number
    return t;
}

ThreadCpuClock::ThreadCpuClock()
    : m_fd(::open("/proc/thread-self/schedstat", O_RDONLY | O_CLOEXEC))
{
}

ThreadCpuClock::~ThreadCpuClock()
{
    if (m_fd >= 0)
        ::close(m_fd);
}

std::optional<ThreadCpuTimes> ThreadCpuClock::read() const
{
    if (m_fd < 0)
        return std::nullopt;
    char buffer[96];
    const ssize_t n = ::pread(m_fd, buffer, sizeof buffer, 0); // offset 0: the kernel writes the line anew
    if (n <= 0)
        return std::nullopt;
    return parseSchedStat(std::string_view(buffer, std::size_t(n)));
}

} // namespace deltapick::platform
