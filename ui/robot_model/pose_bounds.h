#pragma once
/// The box of poses the explorer lets an operator dial in, derived from the workspace envelope.

#include "core/kinematics/geometry.h"
#include "core/kinematics/workspace.h"

namespace deltapick::ui {

/// Axis-aligned range of target poses in the base frame (z up, so z < 0 below the base).
/// Deliberately larger than the usable workspace so the operator can explore past its edge and see
/// the limit and "unreachable" states.
struct PoseBounds
{
    double xMin = -0.5; ///< [m]
    double xMax = 0.5;  ///< [m]
    double yMin = -0.5; ///< [m]
    double yMax = 0.5;  ///< [m]
    double zMin = -1.0; ///< [m]
    double zMax = 0.0;  ///< [m]
    double phiMax = 3.4; ///< |φ| bound [rad]

    [[nodiscard]] bool contains(const kinematics::Pose &pose) const;
    /// The nearest pose inside the bounds (a non-finite coordinate becomes the centre of its range).
    [[nodiscard]] kinematics::Pose clamp(const kinematics::Pose &pose) const;

    /// Bounds around an envelope: x and y span ±1.25 · max r(z), z the envelope's height plus 20 % above
    /// and below (never above the base plane z = 0), φ the tool-rotation limit plus 15°. Ranges are
    /// rounded outwards to 50 mm / 5°. An empty envelope gives bounds from the link lengths alone.
    [[nodiscard]] static PoseBounds around(const kinematics::WorkspaceEnvelope &envelope,
                                           const kinematics::DeltaGeometry &geometry);
};

} // namespace deltapick::ui
