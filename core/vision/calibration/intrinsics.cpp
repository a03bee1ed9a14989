#include "core/vision/calibration/intrinsics.h"

#include <opencv2/calib3d.hpp>

#include <algorithm>
#include <cmath>

namespace deltapick::vision {

IntrinsicsResult calibrateIntrinsics(const std::vector<std::vector<cv::Point2f>> &views, const ChessboardSpec &board,
                                     cv::Size imageSize, const IntrinsicsOptions &options)
{
    IntrinsicsResult result;
    const std::size_t perView = std::size_t(board.innerCorners.area());
    if (int(views.size()) < options.minViews) {
        result.error = QStringLiteral("%1 chessboard views, at least %2 are needed (%3 recommended)")
                           .arg(views.size())
                           .arg(options.minViews)
                           .arg(options.recommendedViews);
        return result;
    }
    for (std::size_t i = 0; i < views.size(); ++i)
        if (views[i].size() != perView) {
            result.error = QStringLiteral("view %1 has %2 corners, the %3×%4 board has %5")
                               .arg(i).arg(views[i].size()).arg(board.innerCorners.width)
                               .arg(board.innerCorners.height).arg(perView);
            return result;
        }
    if (imageSize.area() <= 0) {
        result.error = QStringLiteral("image size %1×%2 is invalid").arg(imageSize.width).arg(imageSize.height);
        return result;
    }
    if (int(views.size()) < options.recommendedViews)
        result.warnings << QStringLiteral("only %1 views; %2 or more give a steadier result")
                               .arg(views.size())
                               .arg(options.recommendedViews);

    const std::vector<std::vector<cv::Point3f>> object(views.size(), board.objectPoints());
    cv::Mat K, dist, perViewErrors;
    std::vector<cv::Mat> rvecs, tvecs;
    int flags = 0;
    if (options.fixK3)
        flags |= cv::CALIB_FIX_K3;
    double rms = 0.0;
    try {
        rms = cv::calibrateCamera(object, views, imageSize, K, dist, rvecs, tvecs, cv::noArray(), cv::noArray(),
                                  perViewErrors, flags,
                                  cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-12));
    } catch (const cv::Exception &e) {
        result.error = QStringLiteral("calibrateCamera failed: %1").arg(QString::fromStdString(e.what()));
        return result;
    }
    IntrinsicsCalibration &c = result.calibration;
    c.imageSize = imageSize;
    c.cameraMatrix = cv::Matx33d(K);
    for (int i = 0; i < 5; ++i)
        c.distortion[i] = i < dist.cols * dist.rows ? dist.at<double>(i) : 0.0;
    c.rms = rms;
    for (int i = 0; i < perViewErrors.rows; ++i)
        c.perViewRms.push_back(perViewErrors.at<double>(i));
    c.board = board;
    c.imagePoints = views;

    float minX = 1e9f, minY = 1e9f, maxX = -1e9f, maxY = -1e9f;
    for (const auto &v : views)
        for (const cv::Point2f &p : v) {
            minX = std::min(minX, p.x);
            minY = std::min(minY, p.y);
            maxX = std::max(maxX, p.x);
            maxY = std::max(maxY, p.y);
        }
    c.coverage = double((maxX - minX) * (maxY - minY)) / double(imageSize.area());
    if (c.coverage < 0.6)
        result.warnings << QStringLiteral("the views cover %1 % of the image; move the board into the corners too")
                               .arg(100.0 * c.coverage, 0, 'f', 0);
    const double worst = c.perViewRms.empty() ? rms : *std::max_element(c.perViewRms.begin(), c.perViewRms.end());
    if (!std::isfinite(rms) || rms > options.acceptRms) {
        result.error = QStringLiteral("RMS reprojection error %1 px exceeds %2 px: retake blurred or badly "
                                      "detected views (worst view %3 px)")
                           .arg(rms, 0, 'f', 3)
                           .arg(options.acceptRms)
                           .arg(worst, 0, 'f', 3);
        return result;
    }
    result.ok = true;
    return result;
}

IntrinsicsResult calibrateIntrinsicsFromImages(const std::vector<cv::Mat> &images, const ChessboardSpec &board,
                                               const IntrinsicsOptions &options)
{
    std::vector<std::vector<cv::Point2f>> views;
    QStringList skipped;
    cv::Size size;
    for (std::size_t i = 0; i < images.size(); ++i) {
        if (size.area() == 0)
            size = images[i].size();
        if (images[i].size() != size) {
            skipped << QStringLiteral("view %1: size %2×%3 differs from the first view's")
                           .arg(i).arg(images[i].cols).arg(images[i].rows);
            continue;
        }
        const CornerDetection d = findChessboard(images[i], board);
        if (d.found)
            views.push_back(d.corners);
        else
            skipped << QStringLiteral("view %1: %2").arg(i).arg(d.error);
    }
    IntrinsicsResult r = calibrateIntrinsics(views, board, size, options);
    r.warnings = skipped + r.warnings;
    return r;
}

} // namespace deltapick::vision
