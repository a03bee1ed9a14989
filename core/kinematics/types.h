#pragma once
/// Basic value types of the kinematics core.
///
/// Frames and units (used everywhere in core/):
/// - Base frame: origin at the centre of the plane that contains the motor axes, z up, so every
///   working pose has z < 0. x points towards arm 1 (azimuth 0).
/// - Units: metres, radians, seconds. Conversions to mm, degrees or rpm happen at the edges (UI, drives).
/// - Joint angle θ_i (DeltaPick convention): 0 = upper arm horizontal pointing radially outwards,
///   positive = rotating the elbow downwards. The paper's convention (0 = hanging straight down,
///   C1 = (R1 − L1 sin θ, 0, −L1 cos θ)) is θ_paper = θ − π/2; see paperFromJoint().

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

namespace deltapick::kinematics {

using Vec3 = Eigen::Vector3d;
using JointVector = Eigen::Vector4d; ///< θ1..θ4 [rad]

/// Tool pose: position of the tool centre point [m] and tool rotation φ about z [rad].
struct Pose
{
    double x = 0.0;
    double y = 0.0;
    double z = 0.0;
    double phi = 0.0;

    [[nodiscard]] Vec3 position() const { return {x, y, z}; }
    [[nodiscard]] Eigen::Vector4d vector() const { return {x, y, z, phi}; }
    [[nodiscard]] static Pose fromVector(const Eigen::Vector4d &v) { return {v[0], v[1], v[2], v[3]}; }
    [[nodiscard]] bool isFinite() const
    {
        return std::isfinite(x) && std::isfinite(y) && std::isfinite(z) && std::isfinite(phi);
    }
};

/// Converts between the paper's joint angle convention and DeltaPick's.
[[nodiscard]] constexpr double paperFromJoint(double theta) { return theta - std::numbers::pi / 2.0; }
[[nodiscard]] constexpr double jointFromPaper(double thetaPaper) { return thetaPaper + std::numbers::pi / 2.0; }

[[nodiscard]] inline bool allFinite(const JointVector &q) { return q.allFinite(); }

} // namespace deltapick::kinematics
