#include "fw_line_reader.h"

namespace iofw {

void LineReader::restart()
{
    m_length = 0;
    m_buffer[0] = '\0';
    m_overflow = false;
    m_pending = false;
    m_complete = false;
}

LineReader::Event LineReader::push(uint8_t byte, uint32_t nowMs)
{
    if (m_complete)
        restart();
    m_lastByteMs = nowMs;
    if (byte == '\r')
        return Event::None;
    if (byte == '\n') {
        const bool overflow = m_overflow;
        const bool pending = m_pending;
        m_pending = false;
        m_overflow = false;
        if (overflow) {
            restart();
            return Event::Overflow;
        }
        if (!pending)
            return Event::Line; // empty line: length() == 0
        m_buffer[m_length] = '\0';
        m_complete = true;
        return Event::Line;
    }
    m_pending = true;
    if (m_overflow)
        return Event::None;
    if (m_length >= kCapacity) {
        m_overflow = true;
        return Event::None;
    }
    m_buffer[m_length] = static_cast<char>(byte);
    ++m_length;
    return Event::None;
}

LineReader::Event LineReader::poll(uint32_t nowMs)
{
    if (!m_pending)
        return Event::None;
    if (static_cast<uint32_t>(nowMs - m_lastByteMs) < kIdleTimeoutMs)
        return Event::None;
    const bool overflow = m_overflow;
    restart();
    return overflow ? Event::Overflow : Event::Truncated;
}

} // namespace iofw
