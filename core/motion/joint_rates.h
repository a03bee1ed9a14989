#pragma once
/// Exact joint velocity, acceleration and jerk for a task-space motion, without finite differences.
///
/// Arm i: e = B_i − E_i with E_i(θ) = A_i + L1 c(θ), c = cos θ r − sin θ ẑ, c' = dc/dθ, c'' = −c.
/// Differentiating the constraint |e|² = L2² once, twice and three times (dots are d/dt, or d/dτ for
/// a normalised shape):
///   θ̇ = e·Ḃ / D,                                          D = L1 e·c'
///   θ̈ = (ė·ė + e·B̈ + L1 (e·c) θ̇²) / D,                   ė = Ḃ − L1 c' θ̇
///   θ⃛ = θ̇³ + (3 ė·ë + e·B⃛ + 3 L1 (e·c) θ̇ θ̈) / D,        ë = B̈ − L1 (c' θ̈ − c θ̇²)
/// with Ḃ = ṗ + b' φ̇, B̈ = p̈ + b'' φ̇² + b' φ̈, B⃛ = p⃛ + b''' φ̇³ + 3 b'' φ̇ φ̈ + b' φ⃛ and
/// b' = ∂B/∂φ from DeltaKinematics::attachmentPoints(). b'' and b''' (a rotation about z for every
/// platform model) come from central differences of b' over φ ± 1e-3 rad: relative error ~1e-7,
/// far below any limit margin. The first line is the Jacobian row of DeltaKinematics::jacobian().
/// ThreeArmsRotary: θ4 = φ + offset, so its rates are those of φ.
/// D = 0 is a serial singularity (arm stretched or folded): the rates are unbounded there.

#include "core/kinematics/delta_kinematics.h"

namespace deltapick::motion {

struct JointRates
{
    kinematics::JointVector velocity = kinematics::JointVector::Zero();     ///< [rad/s] (or rad per unit τ)
    kinematics::JointVector acceleration = kinematics::JointVector::Zero(); ///< [rad/s²]
    kinematics::JointVector jerk = kinematics::JointVector::Zero();         ///< [rad/s³]
};

/// Joint rates at `pose` with joints `joints` (from inverse()) for task derivatives d1, d2, d3 of
/// (x, y, z, φ). Returns false (and leaves `out` zero) at a serial singularity. Allocation-free.
[[nodiscard]] bool jointRates(const kinematics::DeltaKinematics &kin, const kinematics::Pose &pose,
                              const kinematics::JointVector &joints, const Eigen::Vector4d &d1,
                              const Eigen::Vector4d &d2, const Eigen::Vector4d &d3, JointRates &out);

} // namespace deltapick::motion
