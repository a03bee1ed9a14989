#pragma once
/// Reachable workspace: a sampled map, a fast envelope for soft limits, and the ISO 9283 test cube.
///
/// A pose counts as usable when inverseChecked() accepts it (reach, joint, tool-rotation and
/// ball-joint limits) and the Jacobian is well conditioned: both singularity measures above the
/// thresholds of WorkspaceSpec. The envelope is a stack of discs: for each z slice the largest radius
/// r(z) such that every sampled point within r(z) of the axis is usable for all the sampled φ. Its
/// contains() is a table lookup and an interpolation, cheap enough for every jog and control cycle.

#include "core/kinematics/delta_kinematics.h"

#include <vector>

namespace deltapick::kinematics {

struct WorkspaceSpec
{
    double zTop = -0.05;       ///< highest slice [m]
    double zBottom = -1.0;     ///< lowest slice [m]
    double zStep = 0.01;       ///< slice spacing [m]
    double radialStep = 0.005; ///< [m]
    double maxRadius = 0.8;    ///< [m]
    int azimuthSamples = 48;
    std::vector<double> phiSamples{-1.5, 0.0, 1.5}; ///< tool rotations that must all be usable [rad]
    double minSerialMeasure = 0.08;
    double minParallelMeasure = 1e-4;
};

/// True when the pose passes every check of the spec.
[[nodiscard]] bool poseUsable(const DeltaKinematics &kin, const Pose &pose, const WorkspaceSpec &spec);

class WorkspaceEnvelope
{
public:
    WorkspaceEnvelope() = default;
    /// Samples the workspace (O(slices · radii · azimuths · φ) IK calls; ~0.1 s for the defaults).
    static WorkspaceEnvelope compute(const DeltaKinematics &kin, const WorkspaceSpec &spec = {});

    [[nodiscard]] bool empty() const { return m_radius.empty(); }
    /// Radius of the usable disc at height z [m]; 0 outside [zBottom, zTop] or where none is usable.
    [[nodiscard]] double radiusAt(double z) const;
    /// Fast soft-limit check: inside the envelope (including tool rotation within ±toolRotation).
    [[nodiscard]] bool contains(const Pose &pose) const;
    /// Signed distance to the envelope's side wall or floor/ceiling [m] (positive inside).
    [[nodiscard]] double margin(const Pose &pose) const;

    [[nodiscard]] double zTop() const { return m_zTop; }
    [[nodiscard]] double zBottom() const { return m_zBottom; }
    [[nodiscard]] double zStep() const { return m_zStep; }
    [[nodiscard]] const std::vector<double> &radii() const { return m_radius; }
    [[nodiscard]] double maxPhi() const { return m_maxPhi; }

private:
    double m_zTop = 0.0;    ///< first slice with a usable disc
    double m_zBottom = 0.0; ///< last slice with a usable disc
    double m_zStep = 0.01;
    double m_maxPhi = 0.0;
    std::vector<double> m_radius; ///< r(z) from zTop downwards
};

/// Largest cube centred on the z axis, axis-aligned, inside the envelope (ISO 9283 §5.2 test cube).
struct TestCube
{
    double centreZ = 0.0; ///< [m]
    double side = 0.0;    ///< [m]; 0 when no cube fits
    /// The five ISO 9283 measuring poses P1..P5 (centre, then four corners on the diagonal plane,
    /// inset by 10 % of the diagonal as the standard suggests).
    [[nodiscard]] std::vector<Pose> isoPoses() const;
};

[[nodiscard]] TestCube largestTestCube(const WorkspaceEnvelope &envelope);

} // namespace deltapick::kinematics
