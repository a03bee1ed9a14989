#include "ui/settings/hsv_preview.h"

#include "core/vision/contour_measure.h"

#include <opencv2/imgproc.hpp>

namespace deltapick::ui {

cv::Mat bgrFromImage(const QImage &image)
{
    if (image.isNull())
        return {};
    const QImage rgb = image.convertToFormat(QImage::Format_RGB888);
    const cv::Mat view(rgb.height(), rgb.width(), CV_8UC3, const_cast<uchar *>(rgb.constBits()),
                       std::size_t(rgb.bytesPerLine()));
    cv::Mat bgr;
    cv::cvtColor(view, bgr, cv::COLOR_RGB2BGR);
    return bgr;
}

cv::Mat classMask(const cv::Mat &bgr, const vision::DetectorParams &params, int classIndex)
{
    if (bgr.empty() || bgr.type() != CV_8UC3 || classIndex < 0 || std::size_t(classIndex) >= params.classes.size())
        return {};
    const vision::HsvRange &r = params.classes[std::size_t(classIndex)].range;
    cv::Mat hsv, mask;
    cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
    if (r.wraps()) {
        cv::Mat upper;
        cv::inRange(hsv, cv::Scalar(r.hueMin, r.satMin, r.valMin), cv::Scalar(179, r.satMax, r.valMax), mask);
        cv::inRange(hsv, cv::Scalar(0, r.satMin, r.valMin), cv::Scalar(r.hueMax, r.satMax, r.valMax), upper);
        cv::bitwise_or(mask, upper, mask);
    } else {
        cv::inRange(hsv, cv::Scalar(r.hueMin, r.satMin, r.valMin), cv::Scalar(r.hueMax, r.satMax, r.valMax), mask);
    }
    vision::cleanMask(mask, vision::MorphologyKernels::from(params));
    return mask;
}

std::vector<std::vector<cv::Point>> acceptedContours(const cv::Mat &mask, const vision::DetectorParams &params)
{
    std::vector<std::vector<cv::Point>> found, accepted;
    if (mask.empty())
        return accepted;
    cv::Mat work = mask.clone();
    cv::findContours(work, found, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
    const cv::Rect frame(0, 0, mask.cols, mask.rows);
    const cv::Rect roi = params.roi.area() > 0 ? (params.roi & frame) : frame;
    for (auto &contour : found) {
        std::vector<cv::Point> copy = contour;
        if (vision::measureContour(std::move(copy), 0, params, roi))
            accepted.push_back(std::move(contour));
    }
    return accepted;
}

QImage maskToImage(const cv::Mat &mask)
{
    if (mask.empty())
        return {};
    QImage out(mask.cols, mask.rows, QImage::Format_Grayscale8);
    for (int y = 0; y < mask.rows; ++y)
        std::copy_n(mask.ptr<uchar>(y), mask.cols, out.scanLine(y));
    return out;
}

QImage previewImage(const cv::Mat &mask, const std::vector<std::vector<cv::Point>> &contours, const cv::Scalar &bgrColour)
{
    if (mask.empty())
        return {};
    cv::Mat rgb;
    cv::cvtColor(mask, rgb, cv::COLOR_GRAY2RGB);
    rgb *= 0.6; // grey mask, so the contours stand out
    const cv::Scalar rgbColour(bgrColour[2], bgrColour[1], bgrColour[0]);
    cv::drawContours(rgb, contours, -1, rgbColour, 2, cv::LINE_AA);
    QImage out(rgb.cols, rgb.rows, QImage::Format_RGB888);
    for (int y = 0; y < rgb.rows; ++y)
        std::copy_n(rgb.ptr<uchar>(y), std::size_t(rgb.cols) * 3, out.scanLine(y));
    return out;
}

} // namespace deltapick::ui
