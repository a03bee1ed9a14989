#include "core/motion/motion_law.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace deltapick::motion {

const char *motionLawName(MotionLaw law)
{
    switch (law) {
    case MotionLaw::Polynomial345: return "polynomial 3-4-5";
    case MotionLaw::Polynomial4567: return "polynomial 4-5-6-7";
    case MotionLaw::Cycloidal: return "cycloidal";
    }
    return "unknown";
}

namespace {

LawSample evaluate(MotionLaw law, double tau)
{
    if (!(tau > 0.0)) // also catches NaN
        return {0.0, 0.0, 0.0, 0.0};
    if (tau >= 1.0)
        return {1.0, 0.0, 0.0, 0.0};
    const double t = tau;
    const double t2 = t * t;
    switch (law) {
    case MotionLaw::Polynomial345: {
        const double u = 1.0 - t;
        return {t2 * t * (10.0 - 15.0 * t + 6.0 * t2),
                30.0 * t2 * u * u,
                60.0 * t * u * (1.0 - 2.0 * t),
                60.0 - 360.0 * t + 360.0 * t2};
    }
    case MotionLaw::Polynomial4567: {
        const double u = 1.0 - t;
        const double t3 = t2 * t;
        return {t2 * t2 * (35.0 - 84.0 * t + 70.0 * t2 - 20.0 * t3),
                140.0 * t3 * u * u * u,
                420.0 * t2 * u * u * (1.0 - 2.0 * t),
                // d/dτ of 420 τ²(1−τ)²(1−2τ) = 840 τ(1−τ)(1 − 5τ + 5τ²)
                840.0 * t * u * (1.0 - 5.0 * t + 5.0 * t2)};
    }
    case MotionLaw::Cycloidal: {
        constexpr double w = 2.0 * std::numbers::pi;
        const double sn = std::sin(w * t), cs = std::cos(w * t);
        return {t - sn / w, 1.0 - cs, w * sn, w * w * cs};
    }
    }
    return {0.0, 0.0, 0.0, 0.0};
}

} // namespace

LawSample sampleLaw(MotionLaw law, double tau)
{
    // Every law is point-symmetric, s(τ) = 1 − s(1 − τ). Evaluating the second half through the first
    // avoids the cancellation of the polynomial coefficients near τ = 1 (35 − 84 + 70 − 20 = 1 loses
    // ~100 ulp), so the end is as exact as the start and the symmetry holds to the last bit.
    if (tau > 0.5) {
        const LawSample m = evaluate(law, 1.0 - tau);
        return {std::clamp(1.0 - m.s, 0.0, 1.0), m.ds, -m.dds, m.ddds};
    }
    LawSample l = evaluate(law, tau);
    // The polynomials can round an ulp outside [0, 1] near the ends; callers rely on s ∈ [0, 1]
    // (a goal post must not dip under the pick plane by an ulp either).
    l.s = std::clamp(l.s, 0.0, 1.0);
    return l;
}

LawPeaks lawPeaks(MotionLaw law)
{
    switch (law) {
    case MotionLaw::Polynomial345:
        // s'' = 60τ(1−τ)(1−2τ) peaks where τ(1−τ) = 1/6, 1−2τ = 1/√3; s''' peaks at the ends.
        return {15.0 / 8.0, 10.0 / std::numbers::sqrt3, 60.0};
    case MotionLaw::Polynomial4567:
        // With u = τ − 1/2: s'' ∝ u(1/4 − u²)² peaks at u² = 1/20; |s'''| peaks at τ = 1/2.
        return {35.0 / 16.0, 84.0 / (5.0 * std::sqrt(5.0)), 52.5};
    case MotionLaw::Cycloidal:
        return {2.0, 2.0 * std::numbers::pi, 4.0 * std::numbers::pi * std::numbers::pi};
    }
    return {};
}

Result<double> minimumLawDuration(MotionLaw law, double distance, const AxisLimits &limits)
{
    if (auto e = requireFinite("distance", distance))
        return *e;
    if (auto e = requirePositive("maxVelocity", limits.maxVelocity))
        return *e;
    if (auto e = requirePositive("maxAcceleration", limits.maxAcceleration))
        return *e;
    if (auto e = requirePositive("maxJerk", limits.maxJerk))
        return *e;
    const double L = std::abs(distance);
    const LawPeaks c = lawPeaks(law);
    return std::max({c.velocity * L / limits.maxVelocity, std::sqrt(c.acceleration * L / limits.maxAcceleration),
                     std::cbrt(c.jerk * L / limits.maxJerk)});
}

} // namespace deltapick::motion
