#pragma once
/// Timed motion in task space, and motion shapes whose timing scales with one duration.
///
/// A Trajectory gives pose, velocity and acceleration for t ∈ [0, duration()]; outside that interval
/// it rests at its end points (velocity and acceleration 0), so a caller may over- or under-run it.
///
/// A MotionShape is a motion in normalised time τ ∈ [0, 1] (path + motion law, goal post). Played
/// in a duration T it gives x(t) = x(t/T), ẋ = x'(τ)/T, ẍ = x''(τ)/T², x⃛ = x'''(τ)/T³: that is the
/// property the time scaling of time_scaling.h uses to find the shortest T in one pass.

#include "core/kinematics/types.h"
#include "core/motion/result.h"

#include <Eigen/Core>

#include <memory>

namespace deltapick::motion {

struct TrajectorySample
{
    kinematics::Pose pose;                                  ///< [m, m, m, rad]
    Eigen::Vector4d velocity = Eigen::Vector4d::Zero();     ///< (ẋ, ẏ, ż, φ̇) [m/s, rad/s]
    Eigen::Vector4d acceleration = Eigen::Vector4d::Zero(); ///< [m/s², rad/s²]
};

class Trajectory
{
public:
    virtual ~Trajectory() = default;
    [[nodiscard]] virtual double duration() const = 0; ///< [s]
    /// State at t [s], clamped to the end points outside [0, duration()]; NaN counts as 0.
    [[nodiscard]] virtual TrajectorySample sample(double t) const = 0;

protected:
    Trajectory() = default;
    Trajectory(const Trajectory &) = default;
    Trajectory &operator=(const Trajectory &) = default;
};

/// Pose and derivatives with respect to normalised time τ.
struct ShapeSample
{
    kinematics::Pose pose;
    Eigen::Vector4d d1 = Eigen::Vector4d::Zero(); ///< dx/dτ
    Eigen::Vector4d d2 = Eigen::Vector4d::Zero(); ///< d²x/dτ²
    Eigen::Vector4d d3 = Eigen::Vector4d::Zero(); ///< d³x/dτ³
};

class MotionShape
{
public:
    virtual ~MotionShape() = default;
    /// Shape at τ, clamped to [0, 1] (at rest at both ends: d1 = d2 = 0 there); NaN counts as 0.
    [[nodiscard]] virtual ShapeSample sampleShape(double tau) const = 0;

protected:
    MotionShape() = default;
    MotionShape(const MotionShape &) = default;
    MotionShape &operator=(const MotionShape &) = default;
};

/// Converts a shape sample at τ = t/T to a trajectory sample (helper for shape-based trajectories).
[[nodiscard]] TrajectorySample sampleScaled(const MotionShape &shape, double duration, double t);

/// Any MotionShape played in a fixed duration.
class ScaledTrajectory final : public Trajectory
{
public:
    /// Refuses a null shape and a duration [s] that is not finite and > 0 (time_scaling.h finds the
    /// shortest duration the joint limits allow).
    [[nodiscard]] static Result<ScaledTrajectory> create(std::shared_ptr<const MotionShape> shape, double duration);
    [[nodiscard]] double duration() const override { return m_duration; }
    [[nodiscard]] TrajectorySample sample(double t) const override;
    [[nodiscard]] const MotionShape &shape() const { return *m_shape; }

private:
    ScaledTrajectory(std::shared_ptr<const MotionShape> shape, double duration);
    std::shared_ptr<const MotionShape> m_shape;
    double m_duration;
};

} // namespace deltapick::motion
