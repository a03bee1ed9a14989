#pragma once
/// The hand-over between the capture thread and its consumers: the producer overwrites one slot, a
/// consumer copies out the newest frame (cv::Mat shares its pixels, so a copy is cheap). A slow
/// consumer therefore always gets the latest frame and never a backlog.

#include "core/vision/frame.h"

#include <cstdint>
#include <mutex>
#include <optional>

namespace deltapick::vision {

class LatestFrameBuffer
{
public:
    void put(Frame frame);
    /// The newest frame, if any.
    [[nodiscard]] std::optional<Frame> latest() const;
    /// The newest frame if its sequence number is above `sequence` (so each frame is processed once).
    [[nodiscard]] std::optional<Frame> newerThan(std::uint64_t sequence) const;
    [[nodiscard]] std::uint64_t latestSequence() const;
    void clear();

private:
    mutable std::mutex m_mutex;
    Frame m_frame;
    bool m_hasFrame = false;
};

} // namespace deltapick::vision
