#pragma once
/// How good a target pose is, in words an operator can act on: refused (IK failed or a limit is
/// exceeded), near a limit (reachable, but outside the usable workspace, close to a joint limit or
/// close to a singularity), or fine.

#include "core/kinematics/workspace.h"
#include "ui/common/status_colors.h"

#include <QCoreApplication>
#include <QString>

#include <numbers>

namespace deltapick::ui {

struct PoseAssessment
{
    Q_DECLARE_TR_FUNCTIONS(PoseAssessment)

public:
    /// A joint this close to jointMin / jointMax counts as "near its limit" [rad] (5°).
    static constexpr double kJointWarning = 5.0 * std::numbers::pi / 180.0;

    Severity severity = Severity::Ok;
    QString text; ///< one line, e.g. "unreachable: arm 3, out of reach by 12.0 mm"
    int arm = -1; ///< 0-based offending arm, −1 if none

    /// `ik` must be kin.inverseChecked(pose); `jacobian` is only read when ik.ok().
    [[nodiscard]] static PoseAssessment assess(const kinematics::DeltaKinematics &kin,
                                               const kinematics::WorkspaceEnvelope &envelope,
                                               const kinematics::WorkspaceSpec &spec, const kinematics::Pose &pose,
                                               const kinematics::IkResult &ik,
                                               const kinematics::JacobianResult &jacobian);
};

} // namespace deltapick::ui
