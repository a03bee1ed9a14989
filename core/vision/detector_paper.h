#pragma once
/// The paper's detection pipeline, kept as DeltaPick's reference: BGR → HSV with cvtColor on the whole
/// frame, per class inRange (two for a hue range that wraps through red), opening and closing,
/// findContours (RETR_EXTERNAL), then per contour: moments centroid, contourArea, minAreaRect angle,
/// boundingRect, and the area / aspect / ROI filters. No drawing here: see overlay.h.

#include "core/vision/contour_measure.h"
#include "core/vision/detection_types.h"

#include <opencv2/core.hpp>

namespace deltapick::vision {

class PaperDetector
{
public:
    explicit PaperDetector(const DetectorParams &params = defaultDetectorParams());

    /// Replaces the parameters when they are valid; returns the problems otherwise (old ones stay).
    QStringList setParams(const DetectorParams &params);
    [[nodiscard]] const DetectorParams &params() const { return m_params; }

    /// Detects parts in an 8-bit BGR frame. Never throws: a bad frame gives a status and a message.
    /// Not thread-safe (reuses its buffers); use one detector per thread.
    [[nodiscard]] DetectionResult detect(const cv::Mat &bgr);

private:
    DetectorParams m_params;
    MorphologyKernels m_kernels;
    QString m_paramError;
    cv::Mat m_hsv, m_mask, m_wrapMask;
};

} // namespace deltapick::vision
