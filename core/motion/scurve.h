#pragma once
/// Seven-segment jerk-limited rest-to-rest profile ("S-curve") over a distance L ≥ 0.
///
/// Segments (durations, jerk): [Tj, +j] [Ta − 2Tj, 0] [Tj, −j] [Tv, 0] [Tj, −j] [Ta − 2Tj, 0] [Tj, +j].
/// The acceleration and deceleration phases mirror each other (rest to rest). For a peak velocity vp
/// the acceleration phase lasts
///   Ta = vp/a + a/j,  Tj = a/j       if vp·j ≥ a²   (the acceleration limit a is reached)
///   Ta = 2√(vp/j),    Tj = √(vp/j)   otherwise      (triangular acceleration, peak √(vp·j) < a)
/// and covers vp·Ta/2. If L ≥ vmax·Ta(vmax) the profile cruises at vmax for Tv = L/vmax − Ta;
/// otherwise vp < vmax solves vp·Ta(vp) = L:
///   vp = (a/2)(√(a²/j² + 4L/a) − a/j)   if L ≥ 2a³/j²  (a still reached)
///   vp = (L√j / 2)^(2/3)                otherwise.
/// The result is time-optimal for symmetric limits. L = 0 gives a zero-duration profile.

#include "core/motion/limits.h"
#include "core/motion/result.h"

#include <array>

namespace deltapick::motion {

/// State of a profile at one time.
struct SCurveSample
{
    double position = 0.0;     ///< [unit]
    double velocity = 0.0;     ///< [unit/s]
    double acceleration = 0.0; ///< [unit/s²]
    double jerk = 0.0;         ///< [unit/s³]
};

class SCurve
{
public:
    /// A zero-length profile (duration 0, always at 0).
    SCurve() = default;

    /// Plans a rest-to-rest profile over `distance` [unit] (finite, ≥ 0) within `limits` (each finite
    /// and > 0). Errors name the refused parameter and its value.
    [[nodiscard]] static Result<SCurve> plan(double distance, const AxisLimits &limits);

    /// State at time t [s]; clamped to the ends outside [0, duration()] (NaN counts as 0). The end
    /// state is exactly (distance, 0, 0, 0).
    [[nodiscard]] SCurveSample sample(double t) const;

    [[nodiscard]] double duration() const { return m_duration; } ///< [s]
    [[nodiscard]] double distance() const { return m_distance; } ///< [unit]
    [[nodiscard]] double peakVelocity() const { return m_peakVelocity; } ///< [unit/s]
    [[nodiscard]] double peakAcceleration() const { return m_peakAcceleration; } ///< [unit/s²]
    [[nodiscard]] double jerk() const { return m_jerk; } ///< magnitude of the jerk segments [unit/s³]
    /// Segment durations in order (see the file comment) [s].
    [[nodiscard]] const std::array<double, 7> &segmentDurations() const { return m_segment; }

private:
    double m_distance = 0.0;
    double m_duration = 0.0;
    double m_peakVelocity = 0.0;
    double m_peakAcceleration = 0.0;
    double m_jerk = 0.0;
    std::array<double, 7> m_segment{};
    // Start time and start state of each segment, integrated once so sample() is a lookup and a cubic.
    std::array<double, 7> m_start{};
    std::array<double, 7> m_p0{};
    std::array<double, 7> m_v0{};
    std::array<double, 7> m_a0{};
    std::array<double, 7> m_j{};
};

} // namespace deltapick::motion
