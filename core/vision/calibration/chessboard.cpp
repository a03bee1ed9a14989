#include "core/vision/calibration/chessboard.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace deltapick::vision {

std::vector<cv::Point3f> ChessboardSpec::objectPoints() const
{
    std::vector<cv::Point3f> points;
    for (int r = 0; r < innerCorners.height; ++r)
        for (int c = 0; c < innerCorners.width; ++c)
            points.emplace_back(float(c * squareSize), float(r * squareSize), 0.0f);
    return points;
}

cv::Point2d ChessboardSpec::centre() const
{
    return {0.5 * (innerCorners.width - 1) * squareSize, 0.5 * (innerCorners.height - 1) * squareSize};
}

CornerDetection findChessboard(const cv::Mat &image, const ChessboardSpec &spec)
{
    CornerDetection d;
    if (image.empty() || image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3)) {
        d.error = QStringLiteral("chessboard image must be 8-bit grey or BGR");
        return d;
    }
    cv::Mat grey;
    if (image.channels() == 3)
        cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
    else
        grey = image;
    const int flags = cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_FAST_CHECK;
    if (!cv::findChessboardCorners(grey, spec.innerCorners, d.corners, flags)) {
        d.corners.clear();
        d.error = QStringLiteral("no %1×%2 chessboard found (whole board in view, in focus, not glossy?)")
                      .arg(spec.innerCorners.width)
                      .arg(spec.innerCorners.height);
        return d;
    }
    // Refinement window: a quarter of the smallest corner spacing, so it never reaches the next corner.
    double spacing = 1e9;
    const int cols = spec.innerCorners.width;
    for (std::size_t i = 0; i + 1 < d.corners.size(); ++i)
        if (int(i % std::size_t(cols)) != cols - 1)
            spacing = std::min(spacing, double(cv::norm(d.corners[i + 1] - d.corners[i])));
    const int half = std::clamp(int(spacing / 4.0), 2, 11);
    cv::cornerSubPix(grey, d.corners, cv::Size(half, half), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS | cv::TermCriteria::COUNT, 60, 1e-3));
    const cv::Point2f first = d.corners.front(), last = d.corners.back();
    if (first.x + first.y > last.x + last.y)
        std::reverse(d.corners.begin(), d.corners.end());
    d.found = true;
    return d;
}

} // namespace deltapick::vision
