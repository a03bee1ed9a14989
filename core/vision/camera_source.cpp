#include "core/vision/camera_source.h"

#include <chrono>

namespace deltapick::vision {

CameraSource::~CameraSource() = default;

const char *grabStatusName(GrabStatus status)
{
    switch (status) {
    case GrabStatus::Ok: return "ok";
    case GrabStatus::Timeout: return "timeout";
    case GrabStatus::BadFrame: return "bad frame";
    case GrabStatus::Disconnected: return "disconnected";
    case GrabStatus::EndOfStream: return "end of stream";
    }
    return "unknown";
}

double steadyNow()
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

} // namespace deltapick::vision
