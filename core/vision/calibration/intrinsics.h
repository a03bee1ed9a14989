#pragma once
/// Step 1 of the calibration chain: the camera's intrinsics (K and lens distortion) from views of a
/// chessboard held at different tilts and places covering the image, with calibrateCamera. Accept a
/// result whose RMS reprojection error is at most about 0.3-0.5 px (see docs/vision.md).

#include "core/vision/calibration/chessboard.h"

#include <opencv2/core.hpp>

#include <QString>
#include <QStringList>

#include <vector>

namespace deltapick::vision {

struct IntrinsicsOptions
{
    int minViews = 10;         ///< fewer views are refused
    int recommendedViews = 15; ///< fewer give a warning
    double acceptRms = 0.5;    ///< [px] a larger RMS fails the step
    bool fixK3 = true;         ///< k3 is poorly determined from a few views of a normal (non-fisheye) lens
};

struct IntrinsicsCalibration
{
    cv::Size imageSize;
    cv::Matx33d cameraMatrix = cv::Matx33d::eye();
    cv::Vec<double, 5> distortion{0, 0, 0, 0, 0}; ///< k1, k2, p1, p2, k3
    double rms = 0.0;                      ///< [px] overall RMS reprojection error
    std::vector<double> perViewRms;        ///< [px]
    double coverage = 0.0;                 ///< fraction of the image's bounding box spanned by all corners
    // Inputs
    ChessboardSpec board;
    std::vector<std::vector<cv::Point2f>> imagePoints; ///< [px] corners of each view used
};

struct IntrinsicsResult
{
    bool ok = false;
    QString error;
    QStringList warnings;
    IntrinsicsCalibration calibration;
};

/// From corners already found (one vector per view, canonical order).
[[nodiscard]] IntrinsicsResult calibrateIntrinsics(const std::vector<std::vector<cv::Point2f>> &views,
                                                   const ChessboardSpec &board, cv::Size imageSize,
                                                   const IntrinsicsOptions &options = {});

/// From images: finds the board in each (views without a board are skipped with a warning).
[[nodiscard]] IntrinsicsResult calibrateIntrinsicsFromImages(const std::vector<cv::Mat> &images,
                                                             const ChessboardSpec &board,
                                                             const IntrinsicsOptions &options = {});

} // namespace deltapick::vision
