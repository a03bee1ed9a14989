#include "core/vision/contour_measure.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <limits>
#include <numbers>

namespace deltapick::vision {

MorphologyKernels MorphologyKernels::from(const DetectorParams &params)
{
    const int shape = params.kernelShape == KernelShape::Rect ? cv::MORPH_RECT : cv::MORPH_ELLIPSE;
    MorphologyKernels k;
    if (params.openSize > 1)
        k.open = cv::getStructuringElement(shape, cv::Size(params.openSize, params.openSize));
    if (params.closeSize > 1)
        k.close = cv::getStructuringElement(shape, cv::Size(params.closeSize, params.closeSize));
    return k;
}

void cleanMask(cv::Mat &mask, const MorphologyKernels &kernels)
{
    if (!kernels.open.empty())
        cv::morphologyEx(mask, mask, cv::MORPH_OPEN, kernels.open);
    if (!kernels.close.empty())
        cv::morphologyEx(mask, mask, cv::MORPH_CLOSE, kernels.close);
}

double longAxisAngle(const cv::RotatedRect &box)
{
    double degrees = box.size.width >= box.size.height ? double(box.angle) : double(box.angle) + 90.0;
    while (degrees > 90.0)
        degrees -= 180.0;
    while (degrees <= -90.0)
        degrees += 180.0;
    return degrees * std::numbers::pi / 180.0;
}

std::optional<Detection> measureContour(std::vector<cv::Point> &&contour, int classIndex,
                                        const DetectorParams &params, const cv::Rect &roi)
{
    const cv::Rect box = cv::boundingRect(contour);
    if ((box & roi) != box)
        return std::nullopt; // cut by the ROI border: its centroid and angle would be wrong
    const double area = cv::contourArea(contour);
    if (area < params.minArea || area > params.maxArea)
        return std::nullopt;
    const cv::Moments m = cv::moments(contour);
    if (m.m00 == 0.0)
        return std::nullopt;
    const cv::RotatedRect rect = cv::minAreaRect(contour);
    const double longSide = std::max(rect.size.width, rect.size.height);
    const double shortSide = std::min(rect.size.width, rect.size.height);
    const double aspect = shortSide > 0 ? longSide / shortSide : std::numeric_limits<double>::infinity();
    if (aspect < params.minAspect || aspect > params.maxAspect)
        return std::nullopt;
    Detection d;
    d.classIndex = classIndex;
    d.centroid = {m.m10 / m.m00, m.m01 / m.m00};
    d.area = area;
    d.angle = longAxisAngle(rect);
    d.longSide = longSide;
    d.shortSide = shortSide;
    d.box = rect;
    d.boundingBox = box;
    d.contour = std::move(contour);
    return d;
}

} // namespace deltapick::vision
