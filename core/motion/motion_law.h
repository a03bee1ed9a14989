#pragma once
/// Normalised rest-to-rest motion laws s(τ), τ ∈ [0, 1], s(0) = 0, s(1) = 1, with zero velocity and
/// zero acceleration at both ends, so any sequence of them is continuous in position, velocity and
/// acceleration.
///
///   Polynomial345:   s = 10τ³ − 15τ⁴ + 6τ⁵                 jerk jumps at the ends
///   Polynomial4567:  s = 35τ⁴ − 84τ⁵ + 70τ⁶ − 20τ⁷         jerk also zero at the ends
///   Cycloidal:       s = τ − sin(2πτ) / (2π)               jerk jumps at the ends
///
/// A move of length L [unit] in T [s] along a law has velocity L s'(τ)/T, acceleration L s''(τ)/T²
/// and jerk L s'''(τ)/T³. With the peak coefficients Cv = max s', Ca = max |s''|, Cj = max |s'''|
/// the shortest duration under limits v, a, j is
///   T = max(Cv L / v, √(Ca L / a), ∛(Cj L / j)).

#include "core/motion/limits.h"
#include "core/motion/result.h"

namespace deltapick::motion {

enum class MotionLaw { Polynomial345, Polynomial4567, Cycloidal };

[[nodiscard]] const char *motionLawName(MotionLaw law);

/// s and its derivatives with respect to τ (not time).
struct LawSample
{
    double s = 0.0;
    double ds = 0.0;   ///< s'
    double dds = 0.0;  ///< s''
    double ddds = 0.0; ///< s'''
};

/// Exact peak coefficients of a law (see the file comment).
struct LawPeaks
{
    double velocity = 0.0;     ///< Cv = max s'
    double acceleration = 0.0; ///< Ca = max |s''|
    double jerk = 0.0;         ///< Cj = max |s'''|
};

/// Evaluates the law at τ. τ outside [0, 1] is clamped (the motion is at rest there); NaN counts as 0.
[[nodiscard]] LawSample sampleLaw(MotionLaw law, double tau);

/// 345: (15/8, 10/√3, 60); 4567: (35/16, 84/(5√5), 105/2); cycloidal: (2, 2π, 4π²).
[[nodiscard]] LawPeaks lawPeaks(MotionLaw law);

/// Shortest duration [s] of a move of `distance` [unit] (sign ignored) along `law` within `limits`
/// [unit/s, unit/s², unit/s³]. 0 for a zero distance. Errors name the refused parameter.
[[nodiscard]] Result<double> minimumLawDuration(MotionLaw law, double distance, const AxisLimits &limits);

} // namespace deltapick::motion
