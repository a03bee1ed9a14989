#include "core/rig/camera/detector_params_for.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace deltapick::rig {

namespace {

/// OpenCV's 8-bit HSV of an RGB colour: H 0..179, S and V 0..255.
cv::Vec3b hsvOf(const Rgb &rgb)
{
    const cv::Mat bgr(1, 1, CV_8UC3, cv::Scalar(rgb.b, rgb.g, rgb.r));
    cv::Mat hsv;
    cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
    return hsv.at<cv::Vec3b>(0, 0);
}

/// Distance between two hues on the 180-unit circle.
int hueDistance(int a, int b)
{
    const int d = std::abs(a - b) % 180;
    return std::min(d, 180 - d);
}

int wrapHue(int h) { return ((h % 180) + 180) % 180; }

} // namespace

vision::DetectorParams detectorParamsFor(const std::vector<PartClass> &classes)
{
    vision::DetectorParams p = vision::defaultDetectorParams();
    p.classes.clear();
    std::vector<cv::Vec3b> hsv;
    for (const PartClass &c : classes)
        hsv.push_back(hsvOf(c.colour));
    for (std::size_t i = 0; i < classes.size(); ++i) {
        const int hue = hsv[i][0], sat = hsv[i][1], val = hsv[i][2];
        int halfWidth = 10;
        for (std::size_t j = 0; j < classes.size(); ++j)
            if (j != i)
                halfWidth = std::min(halfWidth, (hueDistance(hue, hsv[j][0]) - 1) / 2);
        halfWidth = std::max(halfWidth, 0);
        vision::ColourClass cc;
        cc.name = QString::fromStdString(classes[i].name);
        cc.range.hueMin = wrapHue(hue - halfWidth);
        cc.range.hueMax = wrapHue(hue + halfWidth);
        cc.range.satMin = std::min(90, sat / 2);
        cc.range.valMin = std::min(110, int(std::lround(0.55 * val)));
        cc.partHeight = classes[i].height;
        const bool disc = classes[i].shape == PartShape::Circle;
        cc.partLength = disc ? classes[i].width : std::max(classes[i].length, classes[i].width);
        cc.partWidth = disc ? classes[i].width : std::min(classes[i].length, classes[i].width);
        const Rgb bgr = classes[i].bgr();
        cc.overlayColour = cv::Scalar(bgr.r, bgr.g, bgr.b);
        p.classes.push_back(cc);
    }
    return p;
}

} // namespace deltapick::rig
