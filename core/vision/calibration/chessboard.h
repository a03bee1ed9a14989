#pragma once
/// Finding a printed chessboard in an image: findChessboardCorners, then cornerSubPix for sub-pixel
/// corners. The corner order is made canonical (the first corner is the one nearer the image's top-left)
/// so that two views of a board that has moved keep corner-to-corner correspondence.

#include <opencv2/core.hpp>

#include <QString>

#include <vector>

namespace deltapick::vision {

struct ChessboardSpec
{
    cv::Size innerCorners{9, 6};  ///< inner corners per row × per column
    double squareSize = 0.03;     ///< [m] printed square size (measure it: printers scale)

    /// Corner positions in the board frame [m], row by row, z = 0.
    [[nodiscard]] std::vector<cv::Point3f> objectPoints() const;
    /// The board centre [m] in the board frame (mean of the inner corners).
    [[nodiscard]] cv::Point2d centre() const;
};

struct CornerDetection
{
    bool found = false;
    std::vector<cv::Point2f> corners;  ///< [px], canonical order
    QString error;
};

/// Accepts CV_8UC1 or CV_8UC3 images.
[[nodiscard]] CornerDetection findChessboard(const cv::Mat &image, const ChessboardSpec &spec);

} // namespace deltapick::vision
