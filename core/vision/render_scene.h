#pragma once
/// What the virtual rig's camera sees: the belt, the parts on it, the light and the sensor. This is the
/// rendered camera's own input; the rig's parts model (core/rig/cell) is adapted to it by the caller.
/// Belt frame and units as in camera_model.h: metres, radians, x along travel, z up.

#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

namespace deltapick::vision {

struct BeltAppearance
{
    cv::Scalar colour{70, 72, 75};    ///< belt surface BGR [0..255]
    cv::Scalar surround{28, 30, 32};  ///< conveyor frame / floor beyond the belt edges, BGR
    double width = 0.40;              ///< [m] belt width, centred on y = 0
    double textureContrast = 6.0;     ///< [grey levels] standard deviation of the belt's surface texture
    double texturePitch = 0.0015;     ///< [m] size of one texture cell
};

enum class PartShape { Rectangle, Circle };

struct ScenePart
{
    cv::Scalar colour{40, 40, 210};   ///< top face BGR (the class colour)
    PartShape shape = PartShape::Rectangle;
    double length = 0.06;             ///< [m] size along the part's own x axis (circle: diameter)
    double width = 0.03;              ///< [m] size along its own y axis (ignored for circles)
    double height = 0.02;             ///< [m] top face above the belt
    double x = 0.0;                   ///< [m] centre in the belt frame
    double y = 0.0;                   ///< [m]
    double angle = 0.0;               ///< [rad] part x axis from belt +x towards belt +y
};

struct Lighting
{
    double gain = 1.0;                ///< global multiplicative gain (exposure × illumination)
    double offset = 0.0;              ///< [grey levels] added after the gain (ambient / black level)
    double vignetting = 0.12;         ///< relative fall-off at the image corners
    double gradient = 0.06;           ///< relative left-to-right illumination slope across the image
    double sideShade = 0.35;          ///< brightness of the parts' vertical faces relative to their top
};

struct RenderScene
{
    BeltAppearance belt;
    std::vector<ScenePart> parts;
    Lighting lighting;
    double beltTravel = 0.0;          ///< [m] distance the belt surface has moved (its texture moves with it)
    double beltVelocity = 0.0;        ///< [m/s] along +x, for motion blur
    double exposure = 0.004;          ///< [s] exposure time
    bool motionBlur = false;          ///< smear everything on the belt by beltVelocity × exposure
    double noiseSigma = 2.0;          ///< [grey levels] Gaussian sensor noise
    double opticsBlurSigma = 0.5;     ///< [px] lens point-spread (Gaussian)
    double conveyorPosition = 0.0;    ///< [counts] encoder at mid-exposure, carried into the frame
};

/// A printed chessboard: inner corners (cols × rows), square size, a white margin, and its pose in the
/// belt frame. Board frame: origin at the first inner corner, x along the `cols` direction, z = x × y.
struct ChessboardTarget
{
    cv::Size innerCorners{9, 6};
    double squareSize = 0.03;         ///< [m]
    double margin = 0.75;             ///< white border beyond the outer squares, in squares
    cv::Matx33d rotation = cv::Matx33d::eye(); ///< board → belt
    cv::Vec3d translation{0, 0, 0};   ///< board origin in the belt frame [m]

    /// Inner-corner positions in the board frame [m], row by row (what findChessboardCorners returns).
    [[nodiscard]] std::vector<cv::Point3f> objectPoints() const
    {
        std::vector<cv::Point3f> points;
        for (int r = 0; r < innerCorners.height; ++r)
            for (int c = 0; c < innerCorners.width; ++c)
                points.emplace_back(float(c * squareSize), float(r * squareSize), 0.0f);
        return points;
    }
    /// A board point [m, board frame] in the belt frame.
    [[nodiscard]] cv::Point3d toBelt(const cv::Point3d &p) const
    {
        const cv::Vec3d v = rotation * cv::Vec3d(p.x, p.y, p.z) + translation;
        return {v[0], v[1], v[2]};
    }
};

} // namespace deltapick::vision
