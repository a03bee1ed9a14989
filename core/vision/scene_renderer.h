#pragma once
/// Renders the virtual rig's camera image: a perspective, lens-distorted view of the belt (textured,
/// moving), the parts on it (top face and visible sides, anti-aliased), optionally a chessboard target,
/// then motion blur along the belt, optics blur, lighting gain/vignetting/offset and Gaussian sensor
/// noise. Deterministic: the same scene and seed give the same image, bit for bit.

#include "core/vision/camera_model.h"
#include "core/vision/render_scene.h"

#include <opencv2/core.hpp>

#include <cstdint>
#include <optional>

namespace deltapick::vision {

class SceneRenderer
{
public:
    explicit SceneRenderer(CameraModel camera);

    [[nodiscard]] const CameraModel &camera() const { return m_camera; }

    /// The camera image (CV_8UC3) of `scene`, with a chessboard in view when `board` is given.
    [[nodiscard]] cv::Mat render(const RenderScene &scene, std::uint64_t seed,
                                 const std::optional<ChessboardTarget> &board = std::nullopt) const;

    /// The noise-free image of the part's top-face centre [px] (ground truth for detection tests).
    [[nodiscard]] cv::Point2d partCentrePixel(const ScenePart &part) const;

    /// The part's top-face outline in the belt frame [m], counter-clockwise seen from above.
    [[nodiscard]] static std::vector<cv::Point3d> topFaceOutline(const ScenePart &part, double dx = 0.0);

private:
    void drawBelt(cv::Mat &image, const RenderScene &scene, double travel) const;
    void drawPart(cv::Mat &image, const ScenePart &part, double dx, double sideShade) const;
    void drawBoard(cv::Mat &image, const ChessboardTarget &board) const;
    void fillProjected(cv::Mat &image, const std::vector<cv::Point3d> &outline, const cv::Scalar &colour) const;
    [[nodiscard]] cv::Mat finish(const cv::Mat &accumulated, const RenderScene &scene, std::uint64_t seed) const;

    CameraModel m_camera;
    cv::Mat m_planeX;   ///< CV_32F belt x [m] of each pixel's ray at z = 0 (NaN: ray misses the plane)
    cv::Mat m_planeY;   ///< CV_32F belt y [m]
    cv::Mat m_radius2;  ///< CV_32F squared distance from the image centre, 1 at the corners
    cv::Mat m_texture;  ///< CV_32F wrap-around belt texture tile, unit standard deviation
};

} // namespace deltapick::vision
