#include "core/vision/detector_paper.h"

#include "core/vision/frame_check.h"

#include <opencv2/imgproc.hpp>

namespace deltapick::vision {

PaperDetector::PaperDetector(const DetectorParams &params)
{
    const QStringList errors = setParams(params);
    if (!errors.isEmpty())
        m_paramError = errors.join(QStringLiteral("; "));
}

QStringList PaperDetector::setParams(const DetectorParams &params)
{
    const QStringList errors = validateParams(params);
    if (errors.isEmpty()) {
        m_params = params;
        m_kernels = MorphologyKernels::from(params);
        m_paramError.clear();
    }
    return errors;
}

DetectionResult PaperDetector::detect(const cv::Mat &bgr)
{
    DetectionResult result;
    FrameCheck check;
    if (!admitFrame(m_paramError, bgr, m_params, result, check))
        return result;
    try {
        cv::cvtColor(bgr, m_hsv, cv::COLOR_BGR2HSV);
        std::vector<std::vector<cv::Point>> contours;
        for (std::size_t i = 0; i < m_params.classes.size(); ++i) {
            const HsvRange &r = m_params.classes[i].range;
            if (r.wraps()) {
                cv::inRange(m_hsv, cv::Scalar(r.hueMin, r.satMin, r.valMin), cv::Scalar(179, r.satMax, r.valMax), m_mask);
                cv::inRange(m_hsv, cv::Scalar(0, r.satMin, r.valMin), cv::Scalar(r.hueMax, r.satMax, r.valMax), m_wrapMask);
                cv::bitwise_or(m_mask, m_wrapMask, m_mask);
            } else {
                cv::inRange(m_hsv, cv::Scalar(r.hueMin, r.satMin, r.valMin), cv::Scalar(r.hueMax, r.satMax, r.valMax), m_mask);
            }
            cleanMask(m_mask, m_kernels);
            contours.clear();
            cv::findContours(m_mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
            for (std::vector<cv::Point> &c : contours)
                if (auto d = measureContour(std::move(c), int(i), m_params, check.roi))
                    result.detections.push_back(std::move(*d));
        }
    } catch (const cv::Exception &e) {
        result.detections.clear();
        result.status = FrameStatus::WrongFormat;
        result.message = QStringLiteral("OpenCV error during detection: %1").arg(QString::fromStdString(e.what()));
        return result;
    }
    sortDetections(result.detections);
    return result;
}

} // namespace deltapick::vision
