#include "core/vision/scene_generator.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace deltapick::vision {

std::vector<PartKind> referencePartKinds()
{
    return {
        {cv::Scalar(40, 40, 210), PartShape::Rectangle, 0.044, 0.022, 0.020},
        {cv::Scalar(60, 180, 50), PartShape::Rectangle, 0.040, 0.028, 0.030},
        {cv::Scalar(200, 90, 30), PartShape::Circle, 0.036, 0.036, 0.015},
        {cv::Scalar(40, 200, 220), PartShape::Rectangle, 0.050, 0.020, 0.010},
    };
}

cv::Rect2d visibleBeltArea(const CameraModel &camera, double beltWidth, double marginPx)
{
    const double w = camera.imageSize.width - 1.0, h = camera.imageSize.height - 1.0;
    double xMin = -1e9, xMax = 1e9, yMin = -1e9, yMax = 1e9;
    constexpr int samples = 32;
    for (int i = 0; i <= samples; ++i) {
        const double t = double(i) / samples;
        // Image left/right edges bound x (travel runs left to right), top/bottom edges bound y.
        const cv::Point3d left = camera.pixelToPlane({marginPx, marginPx + t * (h - 2 * marginPx)}, 0.0);
        const cv::Point3d right = camera.pixelToPlane({w - marginPx, marginPx + t * (h - 2 * marginPx)}, 0.0);
        const cv::Point3d top = camera.pixelToPlane({marginPx + t * (w - 2 * marginPx), marginPx}, 0.0);
        const cv::Point3d bottom = camera.pixelToPlane({marginPx + t * (w - 2 * marginPx), h - marginPx}, 0.0);
        xMin = std::max(xMin, left.x);
        xMax = std::min(xMax, right.x);
        yMax = std::min(yMax, top.y);
        yMin = std::max(yMin, bottom.y);
    }
    yMin = std::max(yMin, -0.5 * beltWidth);
    yMax = std::min(yMax, 0.5 * beltWidth);
    return {xMin, yMin, std::max(0.0, xMax - xMin), std::max(0.0, yMax - yMin)};
}

cv::Rect beltRoiPixels(const CameraModel &camera, double beltWidth, double marginPx)
{
    // Project the two belt edges over the image's x extent and take the rows they span.
    const cv::Rect2d seen = visibleBeltArea(camera, 1e3, 0.0);
    double vMin = 1e9, vMax = -1e9;
    constexpr int samples = 64;
    for (int i = 0; i <= samples; ++i) {
        const double x = seen.x - 0.2 * seen.width + 1.4 * seen.width * i / samples;
        for (double y : {-0.5 * beltWidth, 0.5 * beltWidth}) {
            const cv::Point2d p = camera.project(cv::Point3d(x, y, 0.0));
            vMin = std::min(vMin, p.y);
            vMax = std::max(vMax, p.y);
        }
    }
    const int m = int(std::ceil(marginPx));
    const int top = std::clamp(int(std::floor(vMin)), m, camera.imageSize.height - m);
    const int bottom = std::clamp(int(std::ceil(vMax)) + 1, m, camera.imageSize.height - m);
    return {m, top, camera.imageSize.width - 2 * m, std::max(0, bottom - top)};
}

std::vector<GeneratedPart> generateParts(const std::vector<PartKind> &kinds, int count, const cv::Rect2d &area,
                                         double gap, std::uint64_t seed)
{
    std::vector<GeneratedPart> parts;
    if (kinds.empty() || count <= 0)
        return parts;
    std::mt19937_64 rng(seed);
    std::uniform_int_distribution<std::size_t> kindDist(0, kinds.size() - 1);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    auto radius = [](const PartKind &k) {
        return k.shape == PartShape::Circle ? 0.5 * k.length : 0.5 * std::hypot(k.length, k.width);
    };
    const int attemptsPerPart = 4000;
    for (int n = 0; n < count; ++n) {
        const std::size_t kind = kindDist(rng);
        const PartKind &k = kinds[kind];
        const double r = radius(k);
        bool placed = false;
        for (int attempt = 0; attempt < attemptsPerPart && !placed; ++attempt) {
            const double x = area.x + r + unit(rng) * (area.width - 2 * r);
            const double y = area.y + r + unit(rng) * (area.height - 2 * r);
            const bool clear = std::none_of(parts.begin(), parts.end(), [&](const GeneratedPart &o) {
                return std::hypot(o.part.x - x, o.part.y - y) < r + radius(kinds[std::size_t(o.kind)]) + gap;
            });
            if (!clear)
                continue;
            GeneratedPart g;
            g.kind = int(kind);
            g.part.colour = k.colour;
            g.part.shape = k.shape;
            g.part.length = k.length;
            g.part.width = k.width;
            g.part.height = k.height;
            g.part.x = x;
            g.part.y = y;
            g.part.angle = (unit(rng) - 0.5) * std::numbers::pi;
            parts.push_back(g);
            placed = true;
        }
    }
    return parts;
}

RenderScene makeScene(const std::vector<GeneratedPart> &parts, std::uint64_t seed)
{
    std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ull);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    RenderScene scene;
    for (const GeneratedPart &g : parts)
        scene.parts.push_back(g.part);
    scene.lighting.gain = 1.0 + 0.10 * unit(rng);
    scene.lighting.offset = 4.0 * unit(rng);
    scene.beltTravel = 0.5 * (unit(rng) + 1.0);
    return scene;
}

} // namespace deltapick::vision
