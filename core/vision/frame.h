#pragma once
/// One captured camera image with the time and conveyor position it belongs to.
///
/// Units: seconds and encoder counts. Times are on the monotonic clock (std::chrono::steady_clock)
/// expressed in seconds since its epoch, so frames, encoder samples and the tracker share one time base.

#include <opencv2/core/mat.hpp>

#include <cmath>
#include <cstdint>
#include <limits>

namespace deltapick::vision {

struct Frame
{
    cv::Mat bgr;                 ///< 8-bit 3-channel BGR image (CV_8UC3), top-left origin; never shared with the source
    double timestamp = 0.0;      ///< [s] steady clock when the frame was handed over by the driver
    double exposureMid = 0.0;    ///< [s] steady clock at the middle of the exposure
    double conveyorPosition = std::numeric_limits<double>::quiet_NaN(); ///< [counts] encoder latched at mid-exposure
    std::uint64_t sequence = 0;  ///< 1, 2, 3 … per capture session; 0 = no frame

    [[nodiscard]] bool hasConveyorPosition() const { return !std::isnan(conveyorPosition); }
};

/// Current steady-clock time [s], the time base of Frame.
[[nodiscard]] double steadyNow();

} // namespace deltapick::vision
