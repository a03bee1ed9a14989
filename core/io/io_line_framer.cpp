#include "core/io/io_line_framer.h"

namespace deltapick::io {

IoLineFramer::IoLineFramer(std::size_t maxLength) : m_maxLength(maxLength)
{
    m_partial.reserve(maxLength);
}

void IoLineFramer::feed(std::string_view chunk)
{
    for (const char c : chunk) {
        if (c == '\r')
            continue;
        if (c == '\n') {
            if (m_overlong)
                ++m_stats.overlongLines;
            else if (!m_partial.empty()) {
                m_lines.push_back(m_partial);
                ++m_stats.lines;
            }
            m_partial.clear();
            m_overlong = false;
            continue;
        }
        if (m_overlong)
            continue;
        if (m_partial.size() >= m_maxLength) {
            m_overlong = true;
            m_partial.clear();
            continue;
        }
        m_partial.push_back(c);
    }
}

std::optional<std::string> IoLineFramer::next()
{
    if (m_lines.empty())
        return std::nullopt;
    std::string line = std::move(m_lines.front());
    m_lines.pop_front();
    return line;
}

void IoLineFramer::clear()
{
    m_partial.clear();
    m_overlong = false;
    m_lines.clear();
}

} // namespace deltapick::io
