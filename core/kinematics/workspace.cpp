#include "core/kinematics/workspace.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace deltapick::kinematics {

bool poseUsable(const DeltaKinematics &kin, const Pose &pose, const WorkspaceSpec &spec)
{
    const IkResult ik = kin.inverseChecked(pose);
    if (!ik.ok())
        return false;
    const JacobianResult j = kin.jacobian(pose, ik.joints);
    return j.ok && j.serialMeasure >= spec.minSerialMeasure && j.parallelMeasure >= spec.minParallelMeasure;
}

WorkspaceEnvelope WorkspaceEnvelope::compute(const DeltaKinematics &kin, const WorkspaceSpec &spec)
{
    WorkspaceEnvelope env;
    env.m_zStep = spec.zStep;
    env.m_maxPhi = 0.0;
    for (double phi : spec.phiSamples)
        env.m_maxPhi = std::max(env.m_maxPhi, std::abs(phi));

    std::vector<double> radii;
    std::vector<double> zs;
    for (double z = spec.zTop; z >= spec.zBottom - 1e-12; z -= spec.zStep) {
        double r = -1.0; // -1: not even the axis is usable
        for (double rad = 0.0; rad <= spec.maxRadius + 1e-12; rad += spec.radialStep) {
            bool ringOk = true;
            const int n = rad == 0.0 ? 1 : spec.azimuthSamples;
            for (int k = 0; k < n && ringOk; ++k) {
                const double a = 2 * std::numbers::pi * k / n;
                for (double phi : spec.phiSamples) {
                    if (!poseUsable(kin, Pose{rad * std::cos(a), rad * std::sin(a), z, phi}, spec)) {
                        ringOk = false;
                        break;
                    }
                }
            }
            if (!ringOk)
                break;
            r = rad;
        }
        zs.push_back(z);
        radii.push_back(r);
    }
    // Keep the contiguous run of usable slices around the largest disc.
    if (radii.empty())
        return env;
    const auto best = std::size_t(std::max_element(radii.begin(), radii.end()) - radii.begin());
    if (radii[best] < 0.0)
        return env;
    std::size_t first = best, last = best;
    while (first > 0 && radii[first - 1] >= 0.0)
        --first;
    while (last + 1 < radii.size() && radii[last + 1] >= 0.0)
        ++last;
    env.m_zTop = zs[first];
    env.m_zBottom = zs[last];
    env.m_radius.assign(radii.begin() + std::ptrdiff_t(first), radii.begin() + std::ptrdiff_t(last) + 1);
    return env;
}

double WorkspaceEnvelope::radiusAt(double z) const
{
    if (m_radius.empty() || !(z <= m_zTop + 1e-12) || !(z >= m_zBottom - 1e-12))
        return 0.0;
    // Conservative: the smaller radius of the two slices around z.
    const double s = (m_zTop - z) / m_zStep;
    const auto i = std::size_t(std::clamp(std::floor(s), 0.0, double(m_radius.size() - 1)));
    const auto j = std::min(i + 1, m_radius.size() - 1);
    const bool onSlice = std::abs(s - std::round(s)) < 1e-9;
    if (onSlice)
        return m_radius[std::size_t(std::lround(s))];
    return std::min(m_radius[i], m_radius[j]);
}

bool WorkspaceEnvelope::contains(const Pose &pose) const
{
    return margin(pose) >= 0.0;
}

double WorkspaceEnvelope::margin(const Pose &pose) const
{
    if (!pose.isFinite() || m_radius.empty())
        return -1.0;
    if (std::abs(pose.phi) > m_maxPhi + 1e-12)
        return -(std::abs(pose.phi) - m_maxPhi) * 0.01; // rad past the limit, reported as ~cm per rad
    const double vertical = std::min(m_zTop - pose.z, pose.z - m_zBottom);
    if (vertical < 0.0)
        return vertical;
    const double side = radiusAt(pose.z) - std::hypot(pose.x, pose.y);
    return std::min(vertical, side);
}

TestCube largestTestCube(const WorkspaceEnvelope &env)
{
    TestCube best;
    if (env.empty())
        return best;
    const auto &r = env.radii();
    const std::size_t n = r.size();
    // For every run of slices [i, j], the cube of height (j - i)·step fits if its corner radius
    // side/√2 is within min r over the run.
    for (std::size_t i = 0; i < n; ++i) {
        double minR = r[i];
        for (std::size_t j = i; j < n; ++j) {
            minR = std::min(minR, r[j]);
            const double height = double(j - i) * env.zStep();
            const double side = std::min(height, minR * std::numbers::sqrt2);
            if (side > best.side) {
                best.side = side;
                best.centreZ = env.zTop() - (double(i) + double(j)) * 0.5 * env.zStep();
            }
            if (minR * std::numbers::sqrt2 < height)
                break;
        }
    }
    return best;
}

std::vector<Pose> TestCube::isoPoses() const
{
    // ISO 9283: P1 at the centre, P2..P5 on the diagonal plane at 10 % of the diagonal from the corners.
    const double h = side / 2.0;
    const double inset = 0.1 * side * std::numbers::sqrt3; // 10 % of the space diagonal
    const double k = h - inset / std::numbers::sqrt3;      // per-axis coordinate after the inset
    return {
        Pose{0, 0, centreZ, 0},
        Pose{k, k, centreZ + k, 0},
        Pose{-k, -k, centreZ + k, 0},
        Pose{-k, -k, centreZ - k, 0},
        Pose{k, k, centreZ - k, 0},
    };
}

} // namespace deltapick::kinematics
