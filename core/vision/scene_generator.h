#pragma once
/// Random but reproducible belt scenes for the rendered camera: parts of given kinds at random
/// non-overlapping positions and angles inside the camera's view of the belt. Used by the virtual rig's
/// demo mode, the tests and the benchmark.

#include "core/vision/camera_model.h"
#include "core/vision/render_scene.h"

#include <cstdint>
#include <vector>

namespace deltapick::vision {

/// One kind of part: its look and size. The class index of a generated part is its kind's index.
struct PartKind
{
    cv::Scalar colour;        ///< BGR
    PartShape shape = PartShape::Rectangle;
    double length = 0.044;    ///< [m]
    double width = 0.022;     ///< [m]
    double height = 0.02;     ///< [m]
};

/// The virtual rig's four reference kinds, matching defaultDetectorParams()'s classes:
/// red 44×22×20 mm block, green 40×28×30 mm block, blue Ø36×15 mm disc, yellow 50×20×10 mm bar.
[[nodiscard]] std::vector<PartKind> referencePartKinds();

/// Belt-frame rectangle [m] (x0, y0, width, height) that the camera sees entirely, `marginPx` inside
/// the image border, intersected with the belt |y| ≤ beltWidth/2.
[[nodiscard]] cv::Rect2d visibleBeltArea(const CameraModel &camera, double beltWidth, double marginPx);

/// The image rectangle [px] that covers the belt's visible part (the belt ROI), `marginPx` inside the
/// image border. Pass the belt width plus about 2 × 20 mm: the top of a tall part at the belt edge is
/// seen outside the belt edge's image (perspective), and a part cut by the ROI is ignored.
[[nodiscard]] cv::Rect beltRoiPixels(const CameraModel &camera, double beltWidth, double marginPx);

struct GeneratedPart
{
    ScenePart part;
    int kind = 0;             ///< index into the kinds list (= detector class index)
};

/// `count` parts drawn uniformly over `area` with a clearance of at least `gap` [m] between their
/// bounding circles. Returns fewer parts if they do not fit after many attempts.
[[nodiscard]] std::vector<GeneratedPart> generateParts(const std::vector<PartKind> &kinds, int count,
                                                       const cv::Rect2d &area, double gap, std::uint64_t seed);

/// A scene with those parts on the default belt, with lighting varied per seed (gain ±10 %, offset ±4).
[[nodiscard]] RenderScene makeScene(const std::vector<GeneratedPart> &parts, std::uint64_t seed);

} // namespace deltapick::vision
