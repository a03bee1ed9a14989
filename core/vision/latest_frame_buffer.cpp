#include "core/vision/latest_frame_buffer.h"

namespace deltapick::vision {

void LatestFrameBuffer::put(Frame frame)
{
    const std::lock_guard lock(m_mutex);
    m_frame = std::move(frame);
    m_hasFrame = true;
}

std::optional<Frame> LatestFrameBuffer::latest() const
{
    const std::lock_guard lock(m_mutex);
    if (!m_hasFrame)
        return std::nullopt;
    return m_frame;
}

std::optional<Frame> LatestFrameBuffer::newerThan(std::uint64_t sequence) const
{
    const std::lock_guard lock(m_mutex);
    if (!m_hasFrame || m_frame.sequence <= sequence)
        return std::nullopt;
    return m_frame;
}

std::uint64_t LatestFrameBuffer::latestSequence() const
{
    const std::lock_guard lock(m_mutex);
    return m_hasFrame ? m_frame.sequence : 0;
}

void LatestFrameBuffer::clear()
{
    const std::lock_guard lock(m_mutex);
    m_frame = Frame{};
    m_hasFrame = false;
}

} // namespace deltapick::vision
