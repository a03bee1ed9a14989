#include "core/vision/scene_renderer.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace deltapick::vision {

namespace {

constexpr int kTextureSize = 512; // power of two: wrap-around by masking
constexpr int kShift = 8;         // fixed-point fraction bits for sub-pixel polygon filling
constexpr double kShiftScale = 1 << kShift;

constexpr int kMaxBlurSteps = 12;
constexpr int kSupersample = 8;      // sub-pixels per pixel and axis for polygon coverage
constexpr int kSupersampleLarge = 4; // for polygons larger than ~390 × 390 px (board backgrounds)

} // namespace

SceneRenderer::SceneRenderer(CameraModel camera) : m_camera(std::move(camera))
{
    const cv::Size size = m_camera.imageSize;
    std::vector<cv::Point2f> pixels;
    pixels.reserve(std::size_t(size.area()));
    for (int v = 0; v < size.height; ++v)
        for (int u = 0; u < size.width; ++u)
            pixels.emplace_back(float(u), float(v));
    std::vector<cv::Point2f> normalised;
    cv::undistortPoints(pixels, normalised, m_camera.cameraMatrix, m_camera.distortion);

    m_planeX.create(size, CV_32F);
    m_planeY.create(size, CV_32F);
    m_radius2.create(size, CV_32F);
    const cv::Matx33d beltFromCamera = m_camera.rotation.t();
    const cv::Vec3d centre = m_camera.position();
    const double cx = (size.width - 1) / 2.0, cy = (size.height - 1) / 2.0;
    const double corner2 = cx * cx + cy * cy;
    for (int v = 0; v < size.height; ++v) {
        auto *px = m_planeX.ptr<float>(v);
        auto *py = m_planeY.ptr<float>(v);
        auto *pr = m_radius2.ptr<float>(v);
        for (int u = 0; u < size.width; ++u) {
            const cv::Point2f n = normalised[std::size_t(v) * std::size_t(size.width) + std::size_t(u)];
            const cv::Vec3d ray = beltFromCamera * cv::Vec3d(n.x, n.y, 1.0);
            const double lambda = ray[2] < -1e-9 ? -centre[2] / ray[2] : -1.0;
            if (lambda > 0) {
                px[u] = float(centre[0] + lambda * ray[0]);
                py[u] = float(centre[1] + lambda * ray[1]);
            } else {
                px[u] = py[u] = std::numeric_limits<float>::quiet_NaN();
            }
            pr[u] = float(((u - cx) * (u - cx) + (v - cy) * (v - cy)) / corner2);
        }
    }

    // The belt's own surface pattern: fixed (the same belt every run), smooth at the cell scale.
    cv::RNG rng(0x5eed'be17u);
    m_texture.create(kTextureSize, kTextureSize, CV_32F);
    rng.fill(m_texture, cv::RNG::NORMAL, 0.0, 1.0);
    // Seamless wrap-around: blur a periodically padded copy (GaussianBlur has no BORDER_WRAP).
    constexpr int pad = 8;
    cv::Mat padded;
    cv::copyMakeBorder(m_texture, padded, pad, pad, pad, pad, cv::BORDER_WRAP);
    cv::GaussianBlur(padded, padded, cv::Size(0, 0), 1.0, 1.0);
    m_texture = padded(cv::Rect(pad, pad, kTextureSize, kTextureSize)).clone();
    cv::Scalar mean, stddev;
    cv::meanStdDev(m_texture, mean, stddev);
    m_texture = (m_texture - mean[0]) / stddev[0];
}

std::vector<cv::Point3d> SceneRenderer::topFaceOutline(const ScenePart &part, double dx)
{
    std::vector<cv::Point3d> outline;
    const double c = std::cos(part.angle), s = std::sin(part.angle);
    auto place = [&](double lx, double ly) {
        outline.emplace_back(part.x + dx + c * lx - s * ly, part.y + s * lx + c * ly, part.height);
    };
    if (part.shape == PartShape::Circle) {
        constexpr int n = 96;
        for (int i = 0; i < n; ++i) {
            const double a = 2.0 * std::numbers::pi * i / n;
            place(0.5 * part.length * std::cos(a), 0.5 * part.length * std::sin(a));
        }
        return outline;
    }
    // Edges subdivided so that lens distortion bends them as it bends real edges.
    constexpr int perEdge = 16;
    const double hx = 0.5 * part.length, hy = 0.5 * part.width;
    const double corners[4][2] = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
    for (int e = 0; e < 4; ++e) {
        const double *a = corners[e];
        const double *b = corners[(e + 1) % 4];
        for (int i = 0; i < perEdge; ++i) {
            const double t = double(i) / perEdge;
            place(a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]));
        }
    }
    return outline;
}

cv::Point2d SceneRenderer::partCentrePixel(const ScenePart &part) const
{
    return m_camera.project(cv::Point3d(part.x, part.y, part.height));
}

void SceneRenderer::fillProjected(cv::Mat &image, const std::vector<cv::Point3d> &outline,
                                  const cv::Scalar &colour) const
{
    const std::vector<cv::Point2d> projected = m_camera.project(outline);
    double minX = 1e9, minY = 1e9, maxX = -1e9, maxY = -1e9;
    for (const cv::Point2d &p : projected) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || std::abs(p.x) > 1e5 || std::abs(p.y) > 1e5)
            return;
        minX = std::min(minX, p.x);
        minY = std::min(minY, p.y);
        maxX = std::max(maxX, p.x);
        maxY = std::max(maxY, p.y);
    }
    const cv::Rect box = cv::Rect(int(std::floor(minX)) - 1, int(std::floor(minY)) - 1,
                                  int(std::ceil(maxX) - std::floor(minX)) + 3, int(std::ceil(maxY) - std::floor(minY)) + 3)
                         & cv::Rect(0, 0, image.cols, image.rows);
    if (box.area() <= 0)
        return;
    // Exact-area anti-aliasing: rasterise at `ss`× resolution, average down to pixel coverage. Sub-pixel
    // (a, b) of pixel (u, v) has its centre at u − 0.5 + (a + 0.5) / ss.
    const int ss = box.area() > 150000 ? kSupersampleLarge : kSupersample;
    std::vector<cv::Point> fine;
    fine.reserve(projected.size());
    for (const cv::Point2d &p : projected)
        fine.emplace_back(int(std::lround(((p.x - box.x + 0.5) * ss - 0.5) * kShiftScale)),
                          int(std::lround(((p.y - box.y + 0.5) * ss - 0.5) * kShiftScale)));
    cv::Mat mask = cv::Mat::zeros(box.height * ss, box.width * ss, CV_8U);
    const cv::Point *points = fine.data();
    const int count = int(fine.size());
    cv::fillPoly(mask, &points, &count, 1, cv::Scalar(255), cv::LINE_8, kShift);
    cv::Mat coverage;
    cv::resize(mask, coverage, box.size(), 0, 0, cv::INTER_AREA);
    for (int v = 0; v < box.height; ++v) {
        const std::uint8_t *a = coverage.ptr<std::uint8_t>(v);
        auto *dst = image.ptr<cv::Vec3b>(box.y + v) + box.x;
        for (int u = 0; u < box.width; ++u) {
            if (a[u] == 0)
                continue;
            const double w = a[u] / 255.0;
            for (int c = 0; c < 3; ++c)
                dst[u][c] = cv::saturate_cast<uchar>(double(dst[u][c]) * (1.0 - w) + colour[c] * w);
        }
    }
}

void SceneRenderer::drawBelt(cv::Mat &image, const RenderScene &scene, double travel) const
{
    const BeltAppearance &belt = scene.belt;
    const double halfWidth = 0.5 * belt.width;
    const double invPitch = 1.0 / std::max(belt.texturePitch, 1e-5);
    const cv::Size size = image.size();
    for (int v = 0; v < size.height; ++v) {
        const float *px = m_planeX.ptr<float>(v);
        const float *py = m_planeY.ptr<float>(v);
        auto *out = image.ptr<cv::Vec3b>(v);
        for (int u = 0; u < size.width; ++u) {
            if (std::isnan(px[u])) {
                out[u] = cv::Vec3b(cv::saturate_cast<uchar>(belt.surround[0]), cv::saturate_cast<uchar>(belt.surround[1]),
                                   cv::saturate_cast<uchar>(belt.surround[2]));
                continue;
            }
            const bool onBelt = std::abs(double(py[u])) <= halfWidth;
            // Bilinear lookup in the wrap-around tile; the belt texture travels with the belt.
            const double tu = (double(px[u]) - (onBelt ? travel : 0.0)) * invPitch;
            const double tv = double(py[u]) * invPitch;
            const double fu = std::floor(tu), fv = std::floor(tv);
            const int iu = int(fu), iv = int(fv);
            const float au = float(tu - fu), av = float(tv - fv);
            constexpr int mask = kTextureSize - 1;
            auto tex = [&](int a, int b) { return m_texture.at<float>(b & mask, a & mask); };
            const float t = (1 - av) * ((1 - au) * tex(iu, iv) + au * tex(iu + 1, iv))
                            + av * ((1 - au) * tex(iu, iv + 1) + au * tex(iu + 1, iv + 1));
            const cv::Scalar &base = onBelt ? belt.colour : belt.surround;
            const double delta = (onBelt ? belt.textureContrast : 0.5 * belt.textureContrast) * double(t);
            out[u] = cv::Vec3b(cv::saturate_cast<uchar>(base[0] + delta), cv::saturate_cast<uchar>(base[1] + delta),
                               cv::saturate_cast<uchar>(base[2] + delta));
        }
    }
}

void SceneRenderer::drawPart(cv::Mat &image, const ScenePart &part, double dx, double sideShade) const
{
    const std::vector<cv::Point3d> top = topFaceOutline(part, dx);
    const cv::Vec3d eye = m_camera.position();
    // Vertical faces the camera can see, darker than the top (they face away from the overhead light).
    const cv::Scalar sideColour = part.colour * sideShade;
    const std::size_t n = top.size();
    for (std::size_t i = 0; i < n && part.height > 0; ++i) {
        const cv::Point3d &a = top[i];
        const cv::Point3d &b = top[(i + 1) % n];
        const cv::Vec2d outward(b.y - a.y, -(b.x - a.x)); // outline is counter-clockwise seen from above
        const cv::Vec2d toEye(eye[0] - 0.5 * (a.x + b.x), eye[1] - 0.5 * (a.y + b.y));
        if (outward.dot(toEye) <= 0)
            continue;
        fillProjected(image, {{a.x, a.y, 0.0}, {b.x, b.y, 0.0}, b, a}, sideColour);
    }
    fillProjected(image, top, part.colour);
}

void SceneRenderer::drawBoard(cv::Mat &image, const ChessboardTarget &board) const
{
    const double s = board.squareSize;
    const int cols = board.innerCorners.width, rows = board.innerCorners.height;
    auto quad = [&](double x0, double y0, double x1, double y1) {
        constexpr int perEdge = 6;
        std::vector<cv::Point3d> outline;
        const double corners[4][2] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
        for (int e = 0; e < 4; ++e)
            for (int i = 0; i < perEdge; ++i) {
                const double t = double(i) / perEdge;
                const double *a = corners[e];
                const double *b = corners[(e + 1) % 4];
                outline.push_back(board.toBelt({a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), 0.0}));
            }
        return outline;
    };
    const double m = (1.0 + board.margin) * s;
    fillProjected(image, quad(-m, -m, cols * s - s + m, rows * s - s + m), cv::Scalar(228, 228, 228));
    for (int j = -1; j < rows; ++j)
        for (int i = -1; i < cols; ++i)
            if (((i + j) & 1) == 0)
                fillProjected(image, quad(i * s, j * s, (i + 1) * s, (j + 1) * s), cv::Scalar(24, 24, 24));
}

cv::Mat SceneRenderer::finish(const cv::Mat &accumulated, const RenderScene &scene, std::uint64_t seed) const
{
    cv::Mat blurred = accumulated;
    if (scene.opticsBlurSigma > 0.05)
        cv::GaussianBlur(accumulated, blurred, cv::Size(0, 0), scene.opticsBlurSigma);
    cv::Mat noise(accumulated.size(), CV_32FC3);
    cv::RNG rng(seed);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, std::max(scene.noiseSigma, 0.0));

    const Lighting &light = scene.lighting;
    cv::Mat out(accumulated.size(), CV_8UC3);
    const int width = accumulated.cols;
    for (int v = 0; v < accumulated.rows; ++v) {
        const auto *in = blurred.ptr<cv::Vec3f>(v);
        const auto *nz = noise.ptr<cv::Vec3f>(v);
        const float *r2 = m_radius2.ptr<float>(v);
        auto *dst = out.ptr<cv::Vec3b>(v);
        for (int u = 0; u < width; ++u) {
            const double across = double(u) / std::max(1, width - 1) - 0.5;
            const double g = light.gain * (1.0 - light.vignetting * double(r2[u])) * (1.0 + light.gradient * across);
            for (int c = 0; c < 3; ++c)
                dst[u][c] = cv::saturate_cast<uchar>(double(in[u][c]) * g + light.offset + double(nz[u][c]));
        }
    }
    return out;
}

cv::Mat SceneRenderer::render(const RenderScene &scene, std::uint64_t seed,
                              const std::optional<ChessboardTarget> &board) const
{
    // Painter's order: the part farthest from the camera first.
    std::vector<const ScenePart *> order;
    const cv::Vec3d eye = m_camera.position();
    for (const ScenePart &p : scene.parts)
        order.push_back(&p);
    std::stable_sort(order.begin(), order.end(), [&](const ScenePart *a, const ScenePart *b) {
        const double da = std::hypot(a->x - eye[0], a->y - eye[1]), db = std::hypot(b->x - eye[0], b->y - eye[1]);
        return da > db;
    });

    // Motion blur: average sub-exposures spread over the belt's travel during the exposure, about one
    // per pixel of smear.
    const double smear = scene.motionBlur ? scene.beltVelocity * scene.exposure : 0.0;
    const double metresPerPixel = m_camera.translation[2] / m_camera.cameraMatrix(0, 0);
    const int steps = smear == 0.0 ? 1 : std::clamp(int(std::ceil(std::abs(smear) / metresPerPixel)) + 1, 2, kMaxBlurSteps);

    cv::Mat accumulated = cv::Mat::zeros(m_camera.imageSize, CV_32FC3);
    cv::Mat layer(m_camera.imageSize, CV_8UC3);
    for (int k = 0; k < steps; ++k) {
        const double dx = steps == 1 ? 0.0 : smear * (double(k) / (steps - 1) - 0.5);
        drawBelt(layer, scene, scene.beltTravel + dx);
        for (const ScenePart *p : order)
            drawPart(layer, *p, dx, scene.lighting.sideShade);
        if (board)
            drawBoard(layer, *board);
        cv::accumulate(layer, accumulated);
    }
    if (steps > 1)
        accumulated /= double(steps);
    return finish(accumulated, scene, seed);
}

} // namespace deltapick::vision
