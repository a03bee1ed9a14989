#pragma once
// Small helpers shared by the vision tests. Every input is seeded.

#include "core/vision/calibration/belt_mapping.h"
#include "core/vision/calibration/virtual_calibration.h"
#include "core/vision/camera_model.h"
#include "core/vision/detection_types.h"
#include "core/vision/scene_generator.h"
#include "core/vision/scene_renderer.h"

#include <cmath>
#include <numbers>

namespace deltapick::vision::testing {

inline constexpr double kDegree = std::numbers::pi / 180.0;

/// Long-axis angle difference [rad], modulo π.
inline double axisDifference(double a, double b)
{
    double d = std::fmod(a - b, std::numbers::pi);
    if (d > std::numbers::pi / 2)
        d -= std::numbers::pi;
    if (d < -std::numbers::pi / 2)
        d += std::numbers::pi;
    return std::abs(d);
}

inline constexpr double kTrueScale = 2e-5; ///< [m/count] the virtual rig's conveyor scale in these tests

} // namespace deltapick::vision::testing
