#pragma once
/// Whether the robot can go to a taught point: the same checks the cell makes before a manual move.

#include "core/kinematics/delta_kinematics.h"
#include "core/kinematics/workspace.h"
#include "core/teach/teach_types.h"

#include <QString>

namespace deltapick::teach {

struct ReachCheck
{
    bool ok = false;
    QString reason; ///< why not (empty when ok), e.g. "(800.0, 0.0, -700.0) mm lies outside the workspace"
};

/// Finite pose, inside the workspace envelope (skipped when the envelope is empty) and accepted by
/// inverseChecked (reach, joint, tool-rotation and ball-joint limits).
[[nodiscard]] ReachCheck checkReach(const TeachPoint &point, const kinematics::DeltaKinematics &kinematics,
                                    const kinematics::WorkspaceEnvelope &envelope);

} // namespace deltapick::teach
