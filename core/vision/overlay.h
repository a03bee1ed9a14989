#pragma once
/// Drawing the detection result over a camera image for the operator: contours (drawContours), centroid
/// and long-axis marks, class and track labels, the ROI and the pick window. Drawing only: it never
/// changes a Detection and detection never draws.

#include "core/vision/detection_types.h"

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace deltapick::vision {

struct OverlayOptions
{
    /// Per detection, an extra label (a track ID, "claimed", …); may be shorter than the detections.
    std::vector<std::string> labels;
    /// Pick window outline [px] (e.g. its belt-frame corners projected into the image); empty = none.
    std::vector<cv::Point2d> pickWindow;
    bool showRoi = true;
    bool showAxes = true;
    int thickness = 2;          ///< [px] line width at 1280 px image width; scaled with the image
};

/// Draws onto `image` (CV_8UC3, usually a copy of the frame).
void drawOverlay(cv::Mat &image, const std::vector<Detection> &detections, const DetectorParams &params,
                 const OverlayOptions &options = {});

/// Draws a frame problem (black, over-exposed, …) as a banner across the top of `image`.
void drawStatusBanner(cv::Mat &image, const DetectionResult &result);

} // namespace deltapick::vision
