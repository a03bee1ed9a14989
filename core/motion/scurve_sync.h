#pragma once
/// Synchronised S-curves: several axes, each with its own distance and limits, start and finish
/// together.
///
/// Two methods:
/// - Proportional (default): every axis follows one normalised profile u(t) ∈ [0, 1], axis i at
///   L_i·u(t). The profile is an S-curve over distance 1 planned with the tightest normalised limits
///   v* = min_i vmax_i/|L_i|, a* = min_i amax_i/|L_i|, j* = min_i jmax_i/|L_i|, so axis i moves at
///   most |L_i|·v* ≤ vmax_i (same for a, j). The axes stay proportional: in axis space the motion is
///   a straight line. When one axis is the slowest in every limit this is exactly "plan the slowest
///   axis, scale the others by L_i / L_slow"; when different axes bind different limits it is a bit
///   longer than the slowest single-axis profile, which is what proportionality costs.
/// - Stretched: each axis gets its own time-optimal S-curve of duration T_i; the slowest one sets
///   T = max T_i and every other profile is replayed slower, p_i(t·T_i/T). With k = T_i/T ≤ 1 its
///   velocity scales by k, acceleration by k², jerk by k³, so its limits still hold. The axes start
///   and stop together but do not stay proportional.
///
/// Distances are signed (the sign is the direction); limits must be finite and > 0 for every axis,
/// including axes that do not move.

#include "core/motion/scurve.h"

#include <cstddef>
#include <span>
#include <vector>

namespace deltapick::motion {

enum class SyncMethod { Proportional, Stretched };

class SyncedSCurves
{
public:
    /// Plans `distances.size()` axes. `limits` has one entry per axis, or a single entry shared by
    /// all axes. Errors name the axis, e.g. "maxJerk[2] = 0: must be finite and > 0".
    [[nodiscard]] static Result<SyncedSCurves> plan(std::span<const double> distances,
                                                    std::span<const AxisLimits> limits,
                                                    SyncMethod method = SyncMethod::Proportional);

    [[nodiscard]] std::size_t axisCount() const { return m_distance.size(); }
    [[nodiscard]] double duration() const { return m_duration; } ///< [s], common to all axes
    [[nodiscard]] SyncMethod method() const { return m_method; }

    /// State of one axis at time t [s] (signed), clamped like SCurve::sample(). Allocation-free.
    [[nodiscard]] SCurveSample sample(std::size_t axis, double t) const;

private:
    SyncMethod m_method = SyncMethod::Proportional;
    double m_duration = 0.0;
    std::vector<double> m_distance;
    SCurve m_unit;                ///< Proportional: the shared profile over distance 1
    std::vector<SCurve> m_axis;   ///< Stretched: each axis' own profile over |L_i|
    std::vector<double> m_stretch; ///< Stretched: k_i = T_i / T
};

} // namespace deltapick::motion
