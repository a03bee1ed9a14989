#include "core/vision/overlay.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace deltapick::vision {

void drawOverlay(cv::Mat &image, const std::vector<Detection> &detections, const DetectorParams &params,
                 const OverlayOptions &options)
{
    if (image.empty() || image.type() != CV_8UC3)
        return;
    const double scale = std::max(0.5, image.cols / 1280.0);
    const int thick = std::max(1, int(std::lround(options.thickness * scale)));
    if (options.showRoi && params.roi.area() > 0)
        cv::rectangle(image, params.roi, cv::Scalar(200, 200, 200), 1, cv::LINE_AA);
    if (options.pickWindow.size() >= 2) {
        std::vector<cv::Point> window;
        for (const cv::Point2d &p : options.pickWindow)
            window.emplace_back(int(std::lround(p.x)), int(std::lround(p.y)));
        cv::polylines(image, window, true, cv::Scalar(0, 200, 255), thick, cv::LINE_AA);
    }
    std::vector<std::vector<cv::Point>> one(1);
    for (std::size_t i = 0; i < detections.size(); ++i) {
        const Detection &d = detections[i];
        const cv::Scalar colour = d.classIndex >= 0 && std::size_t(d.classIndex) < params.classes.size()
                                      ? params.classes[std::size_t(d.classIndex)].overlayColour
                                      : cv::Scalar(255, 255, 255);
        one[0] = d.contour;
        cv::drawContours(image, one, 0, colour, thick, cv::LINE_AA);
        const cv::Point c(int(std::lround(d.centroid.x)), int(std::lround(d.centroid.y)));
        cv::drawMarker(image, c, colour, cv::MARKER_CROSS, int(12 * scale), thick, cv::LINE_AA);
        if (options.showAxes) {
            const double half = 0.5 * d.longSide;
            const cv::Point2d axis(std::cos(d.angle) * half, std::sin(d.angle) * half);
            cv::line(image, d.centroid - axis, d.centroid + axis, colour, 1, cv::LINE_AA);
        }
        std::string text = d.classIndex >= 0 && std::size_t(d.classIndex) < params.classes.size()
                               ? params.classes[std::size_t(d.classIndex)].name.toStdString()
                               : std::string("?");
        if (i < options.labels.size() && !options.labels[i].empty())
            text += " " + options.labels[i];
        const cv::Point at(d.boundingBox.x, std::max(12, d.boundingBox.y - 4));
        cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.5 * scale, cv::Scalar(0, 0, 0), thick + 2, cv::LINE_AA);
        cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.5 * scale, colour, thick, cv::LINE_AA);
    }
}

void drawStatusBanner(cv::Mat &image, const DetectionResult &result)
{
    if (result.ok() || image.empty() || image.type() != CV_8UC3)
        return;
    const double scale = std::max(0.5, image.cols / 1280.0);
    const int height = int(28 * scale);
    cv::rectangle(image, cv::Rect(0, 0, image.cols, height), cv::Scalar(0, 0, 160), cv::FILLED);
    cv::putText(image, result.message.toStdString(), cv::Point(8, int(20 * scale)), cv::FONT_HERSHEY_SIMPLEX,
                0.55 * scale, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
}

} // namespace deltapick::vision
