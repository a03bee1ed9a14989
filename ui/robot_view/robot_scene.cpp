#include "ui/robot_view/robot_scene.h"

#include <algorithm>
#include <cmath>

namespace deltapick::ui {

using namespace kinematics;

namespace {

/// The envelope's r(z) sampled on its own slices.
std::vector<std::pair<double, double>> profile(const WorkspaceEnvelope &env)
{
    std::vector<std::pair<double, double>> out;
    const auto &radii = env.radii();
    out.reserve(radii.size());
    for (std::size_t i = 0; i < radii.size(); ++i)
        out.emplace_back(env.zTop() - double(i) * env.zStep(), radii[i]);
    return out;
}

} // namespace

void RobotScene::setWorkspace(const DeltaKinematics &kin, const WorkspaceEnvelope &env, const TestCube &testCube,
                              const PoseBounds &bounds)
{
    const DeltaGeometry &g = kin.geometry();
    arms = kin.motorArms();
    platform = g.platform;
    baseRadius = g.baseRadius;
    for (int i = 0; i < 4; ++i) {
        armRadial[std::size_t(i)] = kin.arm(i).radial;
        armTangential[std::size_t(i)] = kin.arm(i).tangential;
    }
    envelope = profile(env);
    envelopeMaxRadius = 0.0;
    for (const auto &slice : envelope)
        envelopeMaxRadius = std::max(envelopeMaxRadius, slice.second);
    cube = testCube;

    // Room for the base, the motors and the upper arms at any joint angle, and for every target.
    const double armReach = g.baseRadius + g.upperArm;
    const double elbowHigh = g.upperArm * std::sin(std::max(0.0, -*std::min_element(g.jointMin.begin(), g.jointMin.end())));
    halfWidth = std::max({bounds.xMax, -bounds.xMin, bounds.yMax, -bounds.yMin, armReach}) + 0.04;
    zTop = std::max(bounds.zMax, elbowHigh) + 0.06;
    zBottom = bounds.zMin - 0.06;

    mechanism.reset();
    mechanismCurrent = false;
    state = RobotViewState::Empty;
}

double RobotScene::radiusAt(double z) const
{
    if (envelope.size() == 1)
        return std::abs(z - envelope.front().first) < 1e-9 ? envelope.front().second : 0.0;
    for (std::size_t i = 0; i + 1 < envelope.size(); ++i) {
        const double z0 = envelope[i].first, z1 = envelope[i + 1].first;
        if (z <= z0 + 1e-9 && z >= z1 - 1e-9)
            return std::min(envelope[i].second, envelope[i + 1].second);
    }
    return 0.0;
}

void RobotScene::setPose(const DeltaKinematics &kin, const RobotPoseState &s)
{
    target = s;
    const bool finite = s.pose.isFinite();
    radiusAtTarget = 0.0;
    targetAttach = {};
    if (finite) {
        std::array<Vec3, 4> dB;
        kin.attachmentPoints(s.pose, targetAttach, dB);
        radiusAtTarget = radiusAt(s.pose.z);
    }

    if (s.ok && finite && s.joints.allFinite()) {
        mechanism = kin.mechanism(s.pose, s.joints);
        mechanismPose = s.pose;
        mechanismCurrent = true;
        state = s.severity == Severity::Ok ? RobotViewState::Reachable : RobotViewState::NearLimit;
    } else {
        mechanismCurrent = false;
        target.ok = false;
        target.severity = Severity::Error;
        state = RobotViewState::Unreachable;
    }
}

} // namespace deltapick::ui
