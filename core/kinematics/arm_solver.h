#pragma once
/// Closed-form inverse kinematics of one rotary delta arm.
///
/// The arm turns about a motor axis through A (tangential to the base circle). With r the radial unit
/// vector of the arm and ẑ up, the elbow is E(θ) = A + L1 (cos θ r − sin θ ẑ). The forearm joins E to
/// the platform attachment point B with |B − E| = L2. With d = B − A, u = d·r, w = d·ẑ and
/// K = (|d|² + L1² − L2²) / (2 L1) the constraint is u cos θ − w sin θ = K, so
///     θ = −atan2(w, u) ∓ acos(K / √(u² + w²))     (elbow out: −, elbow in: +)
/// which exists iff K² ≤ u² + w². This is the corrected form of the paper's eqs. (8)-(11).

#include "core/kinematics/types.h"

namespace deltapick::kinematics {

struct ArmFrame
{
    Vec3 axisPoint;  ///< A: point of the motor axis in the arm's vertical plane [m]
    Vec3 radial;     ///< r: unit vector from the base centre towards the arm
    Vec3 tangential; ///< t = ẑ × r: direction of the motor axis
};

struct ArmSolution
{
    bool reachable = false;
    double theta = 0.0;  ///< [rad], valid when reachable
    double margin = 0.0; ///< signed distance of B from the arm's reach limit [m]; < 0 when unreachable
};

/// Solves one arm. If `previous` is finite, the branch nearest to it is taken (continuity); otherwise
/// `elbowOut` selects the branch. Never returns NaN: an unreachable point gives reachable = false and
/// a negative margin.
[[nodiscard]] ArmSolution solveArm(const ArmFrame &arm, double upperArm, double forearm, const Vec3 &B,
                                   double previous, bool elbowOut);

/// Signed reach margin of point B for one arm [m]: min(L2 − d_min, d_max − L2), where d_min / d_max are
/// the nearest and farthest distances from B to the elbow circle. Positive inside the reach.
[[nodiscard]] double armReachMargin(const ArmFrame &arm, double upperArm, double forearm, const Vec3 &B);

/// Elbow position for joint angle θ.
[[nodiscard]] inline Vec3 elbowPosition(const ArmFrame &arm, double upperArm, double theta)
{
    return arm.axisPoint + upperArm * (std::cos(theta) * arm.radial - std::sin(theta) * Vec3::UnitZ());
}

/// ∂E/∂θ.
[[nodiscard]] inline Vec3 elbowDerivative(const ArmFrame &arm, double upperArm, double theta)
{
    return -upperArm * (std::sin(theta) * arm.radial + std::cos(theta) * Vec3::UnitZ());
}

} // namespace deltapick::kinematics
