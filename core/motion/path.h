#pragma once
/// Geometric paths in task space (x, y, z, φ), parameterised by s ∈ [0, 1].
///
/// A path is pure geometry: timing comes from a motion law or an S-curve (path_trajectory.h). Every
/// path here has constant speed in s: |d(x, y, z)/ds| = length() and dφ/ds = φ(1) − φ(0), so timing
/// s(t) along the length is also timing along the arc length. Paths do not validate their numbers:
/// a NaN in a pose comes out of sample() as NaN and the trajectory check refuses it (NonFinite).

#include "core/kinematics/types.h"

#include <Eigen/Core>

#include <numbers>

namespace deltapick::motion {

/// Pose and derivatives with respect to the path parameter s.
struct PathSample
{
    kinematics::Pose pose;                      ///< [m, m, m, rad]
    Eigen::Vector4d d1 = Eigen::Vector4d::Zero(); ///< d(x, y, z, φ)/ds [m, rad]
    Eigen::Vector4d d2 = Eigen::Vector4d::Zero(); ///< d²(x, y, z, φ)/ds²
    Eigen::Vector4d d3 = Eigen::Vector4d::Zero(); ///< d³(x, y, z, φ)/ds³ (for joint jerk)
};

class Path
{
public:
    virtual ~Path() = default;
    /// Pose and derivatives at s; s outside [0, 1] is clamped (derivatives stay those of the end).
    [[nodiscard]] virtual PathSample sample(double s) const = 0;
    /// Length of the tool-centre path [m] (= |dp/ds|, constant along the path).
    [[nodiscard]] virtual double length() const = 0;
    /// |φ(1) − φ(0)| [rad]; φ is linear in s.
    [[nodiscard]] virtual double rotation() const = 0;

    [[nodiscard]] kinematics::Pose startPose() const { return sample(0.0).pose; }
    [[nodiscard]] kinematics::Pose endPose() const { return sample(1.0).pose; }

protected:
    Path() = default;
    Path(const Path &) = default;
    Path &operator=(const Path &) = default;
};

/// Straight line between two poses, φ interpolated linearly.
class LinePath final : public Path
{
public:
    LinePath(const kinematics::Pose &start, const kinematics::Pose &end);
    [[nodiscard]] PathSample sample(double s) const override;
    [[nodiscard]] double length() const override;
    [[nodiscard]] double rotation() const override;

private:
    Eigen::Vector4d m_start;
    Eigen::Vector4d m_delta;
};

/// A pure vertical move of `dz` [m] from `start` (the paper's z test), x, y, φ fixed.
[[nodiscard]] LinePath zMovePath(const kinematics::Pose &start, double dz);

/// Circle or helix about a vertical axis.
struct ArcSpec
{
    double centreX = 0.0;    ///< [m]
    double centreY = 0.0;    ///< [m]
    double z = -0.6;         ///< height at s = 0 [m]
    double radius = 0.100;   ///< [m] (the paper's circle: 100 mm)
    double startAngle = 0.0; ///< azimuth of the start point from +x [rad]
    double sweep = 2.0 * std::numbers::pi; ///< signed swept angle [rad], > 0 counter-clockwise seen from above
    double rise = 0.0;       ///< z(1) − z(0) [m]: 0 for a circle, ≠ 0 for a helix
    double phiStart = 0.0;   ///< tool rotation at s = 0 [rad]
    double phiEnd = 0.0;     ///< tool rotation at s = 1 [rad]
};

/// p(s) = (cx + r cos(α0 + Δα s), cy + r sin(α0 + Δα s), z0 + Δz s), φ(s) = φ0 + (φ1 − φ0) s.
class ArcPath final : public Path
{
public:
    explicit ArcPath(const ArcSpec &spec);
    [[nodiscard]] PathSample sample(double s) const override;
    [[nodiscard]] double length() const override; ///< √((r Δα)² + Δz²)
    [[nodiscard]] double rotation() const override;
    [[nodiscard]] const ArcSpec &spec() const { return m_spec; }

private:
    ArcSpec m_spec;
};

/// Circle at constant height `z` [m] (the paper's path: radius 0.1 m, one full turn).
[[nodiscard]] ArcPath circlePath(double centreX, double centreY, double z, double radius = 0.100,
                                 double startAngle = 0.0, double sweep = 2.0 * std::numbers::pi);

/// Helix: the circle above plus a linear rise of `rise` [m] over the sweep.
[[nodiscard]] ArcPath helixPath(double centreX, double centreY, double z, double radius, double startAngle,
                                double sweep, double rise);

} // namespace deltapick::motion
