#include "ui/robot_model/pose_bounds.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace deltapick::ui {

namespace {

constexpr double kRound = 0.05;                                  // [m]
constexpr double kPhiExtra = 15.0 * std::numbers::pi / 180.0;    // [rad]
constexpr double kPhiRound = 5.0 * std::numbers::pi / 180.0;     // [rad]

double roundUp(double v, double step) { return std::ceil(v / step - 1e-9) * step; }
double roundDown(double v, double step) { return std::floor(v / step + 1e-9) * step; }

double clampFinite(double v, double lo, double hi)
{
    return std::isfinite(v) ? std::clamp(v, lo, hi) : 0.5 * (lo + hi);
}

} // namespace

bool PoseBounds::contains(const kinematics::Pose &p) const
{
    return p.x >= xMin && p.x <= xMax && p.y >= yMin && p.y <= yMax && p.z >= zMin && p.z <= zMax
        && std::abs(p.phi) <= phiMax;
}

kinematics::Pose PoseBounds::clamp(const kinematics::Pose &p) const
{
    return {clampFinite(p.x, xMin, xMax), clampFinite(p.y, yMin, yMax), clampFinite(p.z, zMin, zMax),
            clampFinite(p.phi, -phiMax, phiMax)};
}

PoseBounds PoseBounds::around(const kinematics::WorkspaceEnvelope &envelope, const kinematics::DeltaGeometry &g)
{
    PoseBounds b;
    const double reach = g.upperArm + g.forearm;
    double half = 0.5 * reach;
    double zLow = -reach - kRound;
    double zHigh = 0.0;
    if (!envelope.empty()) {
        const auto &radii = envelope.radii();
        const double maxRadius = *std::max_element(radii.begin(), radii.end());
        const double height = std::max(envelope.zTop() - envelope.zBottom(), 0.1);
        half = std::max(1.25 * maxRadius, 0.1);
        zLow = envelope.zBottom() - 0.2 * height;
        zHigh = std::min(0.0, envelope.zTop() + 0.2 * height);
    }
    half = roundUp(half, kRound);
    b.xMin = b.yMin = -half;
    b.xMax = b.yMax = half;
    b.zMin = roundDown(zLow, kRound);
    b.zMax = std::min(0.0, roundUp(zHigh, kRound));
    b.phiMax = std::min(roundUp(g.toolRotationLimit + kPhiExtra, kPhiRound), 2.0 * std::numbers::pi);
    return b;
}

} // namespace deltapick::ui
