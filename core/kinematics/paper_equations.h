#pragma once
/// The paper's inverse kinematics of arm 1, kept to reproduce it and to show its error.
///
/// Paper (Rouhollahi et al. 2019), arm 1 in its own plane, paper joint convention (θ = 0 hangs down):
///   P1 = (R2 cos β, R2 sin β, 0), β = π/12                       (3)
///   P1' = Rot_z(φ) P1 + [X Y Z]ᵀ                                 (4)
///   C1 = (R1 − L1 sin θ1, 0, −L1 cos θ1)                          (5)
///   |C1 P1'| = L2                                                 (7)
/// and the printed closed form (8)-(11), with b = Y + R2 sin φ, m as in (9):
///   θ1 = acos{ (−m Z + b F) / (2 L1 [Z² + b²]) },  F = √(4 L1² Z² − m² + 4 L1² b²)
/// The printed form puts the out-of-plane offset b where the in-plane offset a = X + R2 cos(φ+β) − R1
/// belongs and drops β, so it does not satisfy (7). The corrected form is
///   θ1 = atan2(a, Z) ± acos(−m / (2 L1 √(a² + Z²))).

#include <array>
#include <optional>

namespace deltapick::kinematics::paper {

struct ArmOneInput
{
    double X = 0, Y = 0, Z = 0, phi = 0; ///< pose [m, rad]
    double R1 = 0, R2 = 0, L1 = 0, L2 = 0; ///< geometry [m]
    double beta = 0; ///< attachment offset of eq. (3) [rad]
};

/// Eq. (10) exactly as printed (β dropped as in the paper). Paper convention. Empty when the printed
/// square root or arccosine has no real value.
[[nodiscard]] std::optional<double> printedTheta1(const ArmOneInput &in);

/// Every angle the printed eqs. (8)/(10) can give: both signs of the ± in (8), and ±acos because
/// acos alone loses the sign of θ1. Up to four candidates; `count` says how many are real.
struct PrintedCandidates
{
    std::array<double, 4> theta{};
    int count = 0;
};
[[nodiscard]] PrintedCandidates printedCandidates(const ArmOneInput &in);

/// Corrected closed form, both branches, paper convention. Empty when unreachable.
[[nodiscard]] std::optional<std::array<double, 2>> correctedTheta1(const ArmOneInput &in);

/// Constraint (7) residual |C1(θ1) P1'| − L2 [m] using eqs. (3)-(6) with β.
[[nodiscard]] double constraintResidual(const ArmOneInput &in, double theta1Paper);

} // namespace deltapick::kinematics::paper
