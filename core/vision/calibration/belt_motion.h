#pragma once
/// Step 3: the belt's direction of travel and the conveyor scale [m/count], from shots of the board
/// lying on the belt at two or more encoder counts (the belt moved the board between them, the board did
/// not slide). For each consecutive pair: s = |c₂ − c₁| / (E₂ − E₁), b̂ = (c₂ − c₁)/|c₂ − c₁| with c the
/// board centre on the belt plane. Several pairs at different speeds reveal slip as a spread of s.

#include "core/vision/calibration/belt_plane.h"
#include "core/vision/calibration/intrinsics.h"

#include <opencv2/core.hpp>

#include <QString>
#include <QStringList>

#include <vector>

namespace deltapick::vision {

struct BeltShot
{
    double counts = 0.0;                  ///< [counts] encoder when the image was taken (belt stopped)
    std::vector<cv::Point2f> corners;     ///< [px] chessboard corners in that image
};

struct BeltMotionCalibration
{
    cv::Vec3d direction{1, 0, 0};         ///< unit direction of travel in camera coordinates, in the belt plane
    double scale = 0.0;                   ///< [m/count] belt travel per encoder count (mean over the pairs)
    double scaleSpread = 0.0;             ///< relative standard deviation of the pairs' scales (slip)
    double residual = 0.0;                ///< [m] RMS deviation of per-corner displacements from the mean (board slid / rotated)
    double rotation = 0.0;                ///< [rad] largest board rotation between consecutive shots
    std::vector<double> pairScales;       ///< [m/count]
    // Inputs
    std::vector<BeltShot> shots;
};

struct BeltMotionResult
{
    bool ok = false;
    QString error;
    QStringList warnings;
    BeltMotionCalibration calibration;
};

/// `minTravel` [m]: shots closer than this are refused (the scale would be imprecise).
[[nodiscard]] BeltMotionResult calibrateBeltMotion(const IntrinsicsCalibration &intrinsics,
                                                   const BeltPlaneCalibration &plane, const std::vector<BeltShot> &shots,
                                                   double minTravel = 0.05);

} // namespace deltapick::vision
