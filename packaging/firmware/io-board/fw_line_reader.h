#pragma once
/// Assembles received bytes into lines for the IO-board firmware (see docs/io-board-protocol.md).
///
/// A line ends at LF; CR bytes are dropped wherever they occur. A line longer than kCapacity
/// characters is discarded up to its LF and reported as Overflow; a partial line that sees no new
/// byte for kIdleTimeoutMs is discarded and reported as Truncated. Bounded memory, no allocation.
///
/// Plain C++11 without the standard library (avr-gcc and host builds).

#include <stdint.h>

namespace iofw {

class LineReader
{
public:
    static const uint8_t kCapacity = 64;        ///< longest accepted line, LF and CR excluded [chars]
    static const uint16_t kIdleTimeoutMs = 50;  ///< silence that ends a partial line [ms]

    enum class Event : uint8_t {
        None,      ///< nothing complete yet
        Line,      ///< line() holds a complete line (valid until the next push or poll)
        Overflow,  ///< an overlong line ended (its bytes are gone)
        Truncated, ///< a partial line went silent and was dropped
    };

    /// Feeds one byte received at `nowMs` [ms].
    Event push(uint8_t byte, uint32_t nowMs);
    /// Checks the idle timeout at `nowMs` [ms]; call it regularly.
    Event poll(uint32_t nowMs);

    /// The completed line, NUL-terminated (also valid for in-place tokenising).
    char *line() { return m_buffer; }
    uint8_t length() const { return m_length; }

private:
    void restart();

    char m_buffer[kCapacity + 1] = {};
    uint8_t m_length = 0;
    bool m_overflow = false;
    bool m_pending = false;   ///< bytes of an unfinished line are buffered or being skipped
    bool m_complete = false;  ///< m_buffer holds the line returned by the last Event::Line
    uint32_t m_lastByteMs = 0;
};

} // namespace iofw
