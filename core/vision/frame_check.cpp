#include "core/vision/frame_check.h"

namespace deltapick::vision {

namespace {

constexpr int kSampleStep = 8;          // px between brightness samples
constexpr int kSaturated = 250;         // a sample whose three channels are all this bright is clipped

} // namespace

FrameCheck checkFrame(const cv::Mat &frame, const DetectorParams &params)
{
    FrameCheck check;
    if (frame.empty()) {
        check.status = FrameStatus::Empty;
        check.message = QStringLiteral("empty frame: no image data (camera delivered nothing)");
        return check;
    }
    if (frame.type() != CV_8UC3 || frame.dims != 2) {
        check.status = FrameStatus::WrongFormat;
        check.message = QStringLiteral("frame is %1 (%2 channel(s)), the detector needs 8-bit BGR (CV_8UC3)")
                            .arg(QString::fromStdString(cv::typeToString(frame.type())))
                            .arg(frame.channels());
        return check;
    }
    const cv::Rect whole(0, 0, frame.cols, frame.rows);
    check.roi = params.roi.area() > 0 ? (params.roi & whole) : whole;
    if (check.roi.area() <= 0) {
        check.status = FrameStatus::RoiOutside;
        check.message = QStringLiteral("ROI %1,%2 %3×%4 lies outside the %5×%6 frame: re-teach the belt ROI")
                            .arg(params.roi.x).arg(params.roi.y).arg(params.roi.width).arg(params.roi.height)
                            .arg(frame.cols).arg(frame.rows);
        return check;
    }
    double sum = 0.0;
    long samples = 0, saturated = 0;
    for (int y = check.roi.y; y < check.roi.y + check.roi.height; y += kSampleStep) {
        const auto *row = frame.ptr<cv::Vec3b>(y);
        for (int x = check.roi.x; x < check.roi.x + check.roi.width; x += kSampleStep) {
            const cv::Vec3b p = row[x];
            sum += p[0] + p[1] + p[2];
            saturated += (p[0] >= kSaturated && p[1] >= kSaturated && p[2] >= kSaturated) ? 1 : 0;
            ++samples;
        }
    }
    const double mean = sum / (3.0 * double(samples));
    const double clipped = double(saturated) / double(samples);
    if (mean < params.blackLevel) {
        check.status = FrameStatus::Black;
        check.message = QStringLiteral("black frame: mean level %1 < %2 (lens cap, light off or exposure too short)")
                            .arg(mean, 0, 'f', 1)
                            .arg(params.blackLevel);
    } else if (clipped > params.saturatedFraction) {
        check.status = FrameStatus::OverExposed;
        check.message = QStringLiteral("over-exposed frame: %1 % of the belt is saturated (exposure or gain too high)")
                            .arg(100.0 * clipped, 0, 'f', 0);
    }
    return check;
}

bool admitFrame(const QString &paramError, const cv::Mat &frame, const DetectorParams &params, DetectionResult &result,
                FrameCheck &check)
{
    if (!paramError.isEmpty()) {
        result.status = FrameStatus::BadParameters;
        result.message = paramError;
        return false;
    }
    check = checkFrame(frame, params);
    if (!check.ok()) {
        result.status = check.status;
        result.message = check.message;
        return false;
    }
    return true;
}

} // namespace deltapick::vision
