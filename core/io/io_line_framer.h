#pragma once
/// Splits the byte stream from the IO board into lines: fed with whatever QSerialPort::readAll()
/// returned, it yields each complete non-empty line (without LF, CR bytes removed). Lines longer
/// than maxLength are dropped up to their LF and counted. What a line contains is the parser's
/// business (io_protocol.h). Memory is bounded by maxLength plus the lines not yet taken with
/// next(). Never throws on any input. Not thread-safe (one owner).

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <string_view>

namespace deltapick::io {

class IoLineFramer
{
public:
    struct Stats
    {
        std::uint64_t lines = 0;         ///< complete lines produced
        std::uint64_t overlongLines = 0; ///< lines dropped for exceeding maxLength
    };

    /// `maxLength`: longest line kept, LF excluded [chars].
    explicit IoLineFramer(std::size_t maxLength);

    void feed(std::string_view chunk);
    /// The next complete line, oldest first; nullopt when none is waiting.
    [[nodiscard]] std::optional<std::string> next();
    /// Drops the partial line and all waiting lines (after a reconnect).
    void clear();

    [[nodiscard]] std::size_t pendingBytes() const { return m_partial.size(); }
    [[nodiscard]] const Stats &stats() const { return m_stats; }

private:
    std::size_t m_maxLength;
    std::string m_partial;
    bool m_overlong = false;
    std::deque<std::string> m_lines;
    Stats m_stats;
};

} // namespace deltapick::io
