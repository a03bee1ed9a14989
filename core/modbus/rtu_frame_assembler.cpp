#include "core/modbus/rtu_frame_assembler.h"

#include "core/modbus/rtu_frame.h"

#include <algorithm>

namespace deltapick::modbus {

namespace {

/// While waiting for silence behind an undefined function code, never hold more than this.
constexpr std::size_t kMaxBuffered = 2 * kMaxRtuAduSize;

} // namespace

void RtuFrameAssembler::feed(std::span<const std::uint8_t> chunk, Clock::time_point arrival)
{
    m_bytes.insert(m_bytes.end(), chunk.begin(), chunk.end());
    m_arrival.insert(m_arrival.end(), chunk.size(), arrival);
    if (m_bytes.size() > kMaxBuffered)
        dropFront(m_bytes.size() - kMaxBuffered);
}

std::optional<RtuFrameAssembler::Frame> RtuFrameAssembler::next(bool lineSilent)
{
    while (!m_bytes.empty()) {
        const std::span<const std::uint8_t> buffer(m_bytes);
        if (buffer[0] > kMaxUnitId) {
            dropFront(1);
            continue;
        }
        const FrameLength length = requestAduLength(buffer);
        switch (length.status) {
        case FrameLength::Status::Known:
            if (length.bytes < kMinRtuAduSize || length.bytes > kMaxRtuAduSize) {
                dropFront(1);
                continue;
            }
            if (buffer.size() < length.bytes) {
                if (!lineSilent)
                    return std::nullopt;
                dropFront(1);
                continue;
            }
            if (hasValidRtuCrc(buffer.first(length.bytes)))
                return take(length.bytes);
            ++m_stats.crcErrors;
            dropFront(1);
            continue;
        case FrameLength::Status::NeedMore:
            if (!lineSilent)
                return std::nullopt;
            dropFront(1);
            continue;
        case FrameLength::Status::Unknown:
            if (!lineSilent)
                return std::nullopt;
            if (buffer.size() <= kMaxRtuAduSize && hasValidRtuCrc(buffer))
                return take(buffer.size());
            dropFront(1);
            continue;
        }
    }
    return std::nullopt;
}

void RtuFrameAssembler::clear()
{
    m_bytes.clear();
    m_arrival.clear();
}

void RtuFrameAssembler::dropFront(std::size_t count)
{
    count = std::min(count, m_bytes.size());
    m_bytes.erase(m_bytes.begin(), m_bytes.begin() + static_cast<std::ptrdiff_t>(count));
    m_arrival.erase(m_arrival.begin(), m_arrival.begin() + static_cast<std::ptrdiff_t>(count));
    m_stats.discardedBytes += count;
}

RtuFrameAssembler::Frame RtuFrameAssembler::take(std::size_t length)
{
    Frame frame;
    frame.bytes.assign(m_bytes.begin(), m_bytes.begin() + static_cast<std::ptrdiff_t>(length));
    frame.firstByte = m_arrival.front();
    frame.lastByte = m_arrival[length - 1];
    m_bytes.erase(m_bytes.begin(), m_bytes.begin() + static_cast<std::ptrdiff_t>(length));
    m_arrival.erase(m_arrival.begin(), m_arrival.begin() + static_cast<std::ptrdiff_t>(length));
    ++m_stats.frames;
    return frame;
}

} // namespace deltapick::modbus
