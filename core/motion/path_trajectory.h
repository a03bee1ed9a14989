#pragma once
/// A geometric path timed by a motion law (fixed duration) or by an S-curve along its length.
///
/// With s(t) the path parameter, the task-space derivatives follow the chain rule:
///   ẋ = p'(s) ṡ,  ẍ = p''(s) ṡ² + p'(s) s̈,  x⃛ = p'''(s) ṡ³ + 3 p''(s) ṡ s̈ + p'(s) s⃛.
/// Law timing: s = law(t/T). S-curve timing: s = u(t), u an S-curve over distance 1 whose limits are
/// the tightest of the path's linear limits divided by its length and angular limits divided by its
/// rotation (the proportional method of scurve_sync.h), so the tool-centre speed along the path and
/// the tool rotation rate each stay within their limits.

#include "core/motion/motion_law.h"
#include "core/motion/path.h"
#include "core/motion/scurve.h"
#include "core/motion/trajectory.h"

#include <memory>

namespace deltapick::motion {

/// Chain rule above: the shape of `p` under a timing with derivatives (s1, s2, s3) of s.
[[nodiscard]] ShapeSample composePath(const PathSample &p, double s1, double s2, double s3);

/// A path timed by a normalised motion law: x(τ) = path(law(τ)). Scale it with ScaledTrajectory or
/// find its shortest duration with time_scaling.h.
class PathShape final : public MotionShape
{
public:
    /// `path` must not be null.
    PathShape(std::shared_ptr<const Path> path, MotionLaw law);
    [[nodiscard]] ShapeSample sampleShape(double tau) const override;
    [[nodiscard]] const Path &path() const { return *m_path; }
    [[nodiscard]] MotionLaw law() const { return m_law; }

private:
    std::shared_ptr<const Path> m_path;
    MotionLaw m_law;
};

class PathTrajectory final : public Trajectory
{
public:
    enum class Timing { Law, SCurve };

    /// The path in `duration` [s] (finite, > 0) along `law`.
    [[nodiscard]] static Result<PathTrajectory> withLaw(std::shared_ptr<const Path> path, MotionLaw law,
                                                        double duration);
    /// The path as fast as `linear` [m/s, m/s², m/s³] (tool-centre speed along the path) and
    /// `angular` [rad/s, rad/s², rad/s³] (tool rotation) allow. Both limit sets must be valid.
    [[nodiscard]] static Result<PathTrajectory> withSCurve(std::shared_ptr<const Path> path, const AxisLimits &linear,
                                                           const AxisLimits &angular);

    [[nodiscard]] double duration() const override { return m_duration; }
    [[nodiscard]] TrajectorySample sample(double t) const override;

    [[nodiscard]] const Path &path() const { return *m_path; }
    [[nodiscard]] Timing timing() const { return m_timing; }
    /// Path parameter and its time derivatives at t: (s, ṡ, s̈, s⃛) [1, 1/s, 1/s², 1/s³].
    [[nodiscard]] SCurveSample parameter(double t) const;

private:
    PathTrajectory(std::shared_ptr<const Path> path, Timing timing, MotionLaw law, double duration, SCurve profile);

    std::shared_ptr<const Path> m_path;
    Timing m_timing;
    MotionLaw m_law;
    double m_duration;
    SCurve m_profile; ///< S-curve timing over distance 1
};

} // namespace deltapick::motion
