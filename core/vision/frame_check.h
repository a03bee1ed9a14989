#pragma once
/// The checks both detectors run before looking for parts: a frame that is empty, of the wrong pixel
/// format, black or over-exposed is reported with a clear message instead of producing no or false
/// detections silently; the detector stays ready for the next frame.

#include "core/vision/detection_types.h"

#include <opencv2/core.hpp>

namespace deltapick::vision {

struct FrameCheck
{
    FrameStatus status = FrameStatus::Ok;
    QString message;
    cv::Rect roi;        ///< the effective ROI: DetectorParams::roi clipped to the frame (whole frame if unset)

    [[nodiscard]] bool ok() const { return status == FrameStatus::Ok; }
};

/// Samples the ROI on an 8-pixel grid for the brightness checks (cheap next to detection).
[[nodiscard]] FrameCheck checkFrame(const cv::Mat &frame, const DetectorParams &params);

/// The entry check both detectors share: refused parameters (`paramError` not empty) or an unusable
/// frame fill `result` with the status and message and return false; otherwise `check` holds the ROI.
[[nodiscard]] bool admitFrame(const QString &paramError, const cv::Mat &frame, const DetectorParams &params,
                              DetectionResult &result, FrameCheck &check);

} // namespace deltapick::vision
