#include "core/kinematics/paper_equations.h"

#include <cmath>

namespace deltapick::kinematics::paper {

std::optional<double> printedTheta1(const ArmOneInput &in)
{
    const double b = in.Y + in.R2 * std::sin(in.phi);
    const double aPrinted = in.X + in.R2 * std::cos(in.phi) - in.R1;
    const double m = b * b + aPrinted * aPrinted + in.Z * in.Z + in.L1 * in.L1 - in.L2 * in.L2; // (9)
    const double F2 = 4 * in.L1 * in.L1 * in.Z * in.Z - m * m + 4 * in.L1 * in.L1 * b * b;      // (11)
    if (!(F2 >= 0.0))
        return std::nullopt;
    const double c = (-m * in.Z + b * std::sqrt(F2)) / (2 * in.L1 * (in.Z * in.Z + b * b)); // (10)
    if (!(std::abs(c) <= 1.0))
        return std::nullopt;
    return std::acos(c);
}

PrintedCandidates printedCandidates(const ArmOneInput &in)
{
    PrintedCandidates out;
    const double b = in.Y + in.R2 * std::sin(in.phi);
    const double aPrinted = in.X + in.R2 * std::cos(in.phi) - in.R1;
    const double m = b * b + aPrinted * aPrinted + in.Z * in.Z + in.L1 * in.L1 - in.L2 * in.L2;
    const double F2 = 4 * in.L1 * in.L1 * in.Z * in.Z - m * m + 4 * in.L1 * in.L1 * b * b;
    if (!(F2 >= 0.0))
        return out;
    for (double sign : {1.0, -1.0}) {
        const double c = (-m * in.Z + sign * std::abs(b) * std::sqrt(F2)) / (2 * in.L1 * (in.Z * in.Z + b * b)); // (8)
        if (!(std::abs(c) <= 1.0))
            continue;
        out.theta[std::size_t(out.count++)] = std::acos(c);
        out.theta[std::size_t(out.count++)] = -std::acos(c);
    }
    return out;
}

std::optional<std::array<double, 2>> correctedTheta1(const ArmOneInput &in)
{
    const double a = in.X + in.R2 * std::cos(in.phi + in.beta) - in.R1;
    const double b = in.Y + in.R2 * std::sin(in.phi + in.beta);
    const double m = a * a + b * b + in.Z * in.Z + in.L1 * in.L1 - in.L2 * in.L2;
    const double rho = std::sqrt(a * a + in.Z * in.Z);
    const double c = -m / (2 * in.L1 * rho);
    if (!(std::abs(c) <= 1.0))
        return std::nullopt;
    const double base = std::atan2(a, in.Z);
    const double delta = std::acos(c);
    const double twoPi = 2 * std::acos(-1.0);
    return std::array<double, 2>{std::remainder(base - delta, twoPi), std::remainder(base + delta, twoPi)}; // (−π, π]
}

double constraintResidual(const ArmOneInput &in, double theta1)
{
    const double px = in.R2 * std::cos(in.beta), py = in.R2 * std::sin(in.beta);
    const double cphi = std::cos(in.phi), sphi = std::sin(in.phi);
    const double Px = cphi * px - sphi * py + in.X;
    const double Py = sphi * px + cphi * py + in.Y;
    const double Pz = in.Z;
    const double Cx = in.R1 - in.L1 * std::sin(theta1);
    const double Cz = -in.L1 * std::cos(theta1);
    return std::sqrt((Px - Cx) * (Px - Cx) + Py * Py + (Pz - Cz) * (Pz - Cz)) - in.L2;
}

} // namespace deltapick::kinematics::paper
