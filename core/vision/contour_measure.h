#pragma once
/// The steps both detectors share after thresholding: mask clean-up by morphology and the measurement
/// and filtering of one outer contour. Sharing them is what makes the fast detector's answers equal to
/// the paper pipeline's by construction once the masks are equal.

#include "core/vision/detection_types.h"

#include <opencv2/core.hpp>

#include <optional>
#include <vector>

namespace deltapick::vision {

struct MorphologyKernels
{
    cv::Mat open;   ///< empty = no opening
    cv::Mat close;  ///< empty = no closing

    [[nodiscard]] static MorphologyKernels from(const DetectorParams &params);
};

/// Opening then closing, in place, with OpenCV's default borders.
void cleanMask(cv::Mat &mask, const MorphologyKernels &kernels);

/// Centroid (contour moments), area (contourArea), min-area rectangle, long-axis angle and bounding
/// box of `contour`; nullopt when the part is not wholly inside `roi` or fails the area / aspect limits.
[[nodiscard]] std::optional<Detection> measureContour(std::vector<cv::Point> &&contour, int classIndex,
                                                      const DetectorParams &params, const cv::Rect &roi);

/// Angle [rad] of the min-area rectangle's long side, normalised to (−π/2, π/2].
[[nodiscard]] double longAxisAngle(const cv::RotatedRect &box);

} // namespace deltapick::vision
