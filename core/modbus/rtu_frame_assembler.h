#pragma once
/// Slave-side RTU framing: finds request frames in a byte stream.
///
/// A real slave ends a frame on 3.5 characters of silence. A pseudo-terminal delivers bytes with no
/// timing, so frames are found by the length their function code implies (rtu_frame.h) and checked
/// with the CRC. Garbage is skipped one byte at a time: an impossible unit id (> 247), an impossible
/// length or a CRC mismatch drops the first byte and the search restarts at the next one, so a
/// valid frame behind garbage is still found. A function code without a defined length can only be
/// ended by silence: the owner calls next(true) when the line has been quiet long enough, and the
/// buffer is then taken as one frame if its CRC matches (so the slave can answer "illegal function"),
/// or dropped byte by byte otherwise.
///
/// Not thread-safe: one owner (the bus thread).

#include "core/modbus/pdu.h"

#include <chrono>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace deltapick::modbus {

class RtuFrameAssembler
{
public:
    using Clock = std::chrono::steady_clock;

    struct Frame
    {
        Bytes bytes;                ///< the whole ADU, CRC included and valid
        Clock::time_point firstByte; ///< arrival of the chunk that held the first byte
        Clock::time_point lastByte;  ///< arrival of the chunk that held the last byte
    };

    struct Stats
    {
        std::uint64_t frames = 0;         ///< frames returned
        std::uint64_t crcErrors = 0;      ///< candidate frames whose CRC did not match
        std::uint64_t discardedBytes = 0; ///< bytes dropped while resynchronising
    };

    /// Appends bytes that arrived at `arrival`.
    void feed(std::span<const std::uint8_t> chunk, Clock::time_point arrival);

    /// The next complete frame, or nullopt if more bytes are needed. With `lineSilent` the buffered
    /// bytes are final: partial frames are dropped instead of waited for.
    [[nodiscard]] std::optional<Frame> next(bool lineSilent = false);

    [[nodiscard]] bool empty() const { return m_bytes.empty(); }
    [[nodiscard]] std::size_t pendingBytes() const { return m_bytes.size(); }
    /// Arrival time of the newest buffered byte (meaningless when empty()).
    [[nodiscard]] Clock::time_point lastArrival() const { return m_arrival.back(); }
    [[nodiscard]] const Stats &stats() const { return m_stats; }
    void clear();

private:
    void dropFront(std::size_t count);
    Frame take(std::size_t length);

    std::vector<std::uint8_t> m_bytes;
    std::vector<Clock::time_point> m_arrival; ///< one entry per buffered byte
    Stats m_stats;
};

} // namespace deltapick::modbus
