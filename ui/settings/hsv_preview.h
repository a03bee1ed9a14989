#pragma once
/// What the colour tuning panel shows for one class on a camera frame: the binary mask the detector
/// would threshold (same HSV conversion, inclusive ranges, wrap through red, opening and closing) and
/// the outer contours that pass the area / aspect filters, drawn on the mask.

#include "core/vision/detection_types.h"

#include <QImage>

#include <opencv2/core.hpp>

#include <vector>

namespace deltapick::ui {

/// An 8-bit BGR copy of `image` (any QImage format); empty for a null image.
[[nodiscard]] cv::Mat bgrFromImage(const QImage &image);

/// The cleaned mask of `params.classes[classIndex]` on `bgr` (CV_8UC1, 255 = in class); empty when
/// `bgr` is empty or the index is out of range.
[[nodiscard]] cv::Mat classMask(const cv::Mat &bgr, const vision::DetectorParams &params, int classIndex);

/// The outer contours of `mask` that measureContour() accepts with `params` (ROI, area, aspect).
[[nodiscard]] std::vector<std::vector<cv::Point>> acceptedContours(const cv::Mat &mask, const vision::DetectorParams &params);

/// The mask as a Format_Grayscale8 image (black / white).
[[nodiscard]] QImage maskToImage(const cv::Mat &mask);

/// The mask in grey with `contours` drawn over it in `bgrColour` (2 px), as an RGB image.
[[nodiscard]] QImage previewImage(const cv::Mat &mask, const std::vector<std::vector<cv::Point>> &contours,
                                  const cv::Scalar &bgrColour);

} // namespace deltapick::ui
