#include "core/teach/reach_check.h"

namespace deltapick::teach {

ReachCheck checkReach(const TeachPoint &point, const kinematics::DeltaKinematics &kinematics,
                      const kinematics::WorkspaceEnvelope &envelope)
{
    const kinematics::Pose &p = point.pose;
    if (!p.isFinite())
        return {false, QStringLiteral("the pose is not a number")};
    if (!envelope.empty() && !envelope.contains(p))
        return {false, QStringLiteral("(%1, %2, %3) mm, φ %4° lies outside the workspace")
                           .arg(p.x * 1e3, 0, 'f', 1)
                           .arg(p.y * 1e3, 0, 'f', 1)
                           .arg(p.z * 1e3, 0, 'f', 1)
                           .arg(p.phi * 180.0 / std::numbers::pi, 0, 'f', 1)};
    const kinematics::IkResult ik = kinematics.inverseChecked(p);
    if (!ik.ok())
        return {false, QString::fromStdString(ik.message())};
    return {true, {}};
}

} // namespace deltapick::teach
