#include "core/kinematics/arm_solver.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace deltapick::kinematics {

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

/// atan2(s, c) for a unit (c, s): asin where |s| is the smaller component, acos otherwise, so the
/// derivative of the inverse function stays bounded and no precision is lost near 0 or ±π/2.
double angleFromCosSin(double c, double s)
{
    if (std::abs(c) >= std::abs(s)) {
        const double a = std::asin(s);
        if (c >= 0.0)
            return a;
        return s >= 0.0 ? std::numbers::pi - a : -std::numbers::pi - a;
    }
    const double a = std::acos(c);
    return s >= 0.0 ? a : -a;
}

double wrapNear(double angle, double reference)
{
    return reference + std::remainder(angle - reference, kTwoPi);
}

} // namespace

ArmSolution solveArm(const ArmFrame &arm, double upperArm, double forearm, const Vec3 &B, double previous,
                     bool elbowOut)
{
    const Vec3 d = B - arm.axisPoint;
    const double u = d.dot(arm.radial);
    const double w = d.z();
    const double rho2 = u * u + w * w;
    const double K = (d.squaredNorm() + upperArm * upperArm - forearm * forearm) / (2.0 * upperArm);
    if (!(K * K <= rho2) || rho2 == 0.0) // also false for NaN
        return {false, 0.0, armReachMargin(arm, upperArm, forearm, B)};

    // Closed-form cos θ and sin θ of both solutions (θ = −atan2(w, u) ∓ acos(K/ρ)):
    //   elbow out: cos θ = (u K − w R)/ρ²,  sin θ = −(w K + u R)/ρ²
    //   elbow in:  cos θ = (u K + w R)/ρ²,  sin θ = (u R − w K)/ρ²,   R = √(ρ² − K²).
    // Recovering θ from (cos, sin) with asin/acos on the well-conditioned side costs a quarter of
    // libm's atan2 here and keeps full double precision (see angleFromCosSin).
    const double root = std::sqrt(rho2 - K * K);
    const double inv = 1.0 / rho2;
    const double out = angleFromCosSin((u * K - w * root) * inv, -(w * K + u * root) * inv);
    double theta = out;
    if (std::isfinite(previous)) {
        const double in = angleFromCosSin((u * K + w * root) * inv, (u * root - w * K) * inv);
        const double outNear = wrapNear(out, previous);
        const double inNear = wrapNear(in, previous);
        theta = std::abs(outNear - previous) <= std::abs(inNear - previous) ? outNear : inNear;
    } else if (!elbowOut) {
        theta = angleFromCosSin((u * K + w * root) * inv, (u * root - w * K) * inv);
    }
    return {true, theta, 0.0};
}

double armReachMargin(const ArmFrame &arm, double upperArm, double forearm, const Vec3 &B)
{
    const Vec3 d = B - arm.axisPoint;
    const double u = d.dot(arm.radial);
    const double w = d.z();
    const double v = d.dot(arm.tangential);
    const double rho = std::sqrt(u * u + w * w);
    const double dMin = std::sqrt((rho - upperArm) * (rho - upperArm) + v * v);
    const double dMax = std::sqrt((rho + upperArm) * (rho + upperArm) + v * v);
    return std::min(forearm - dMin, dMax - forearm);
}

} // namespace deltapick::kinematics
