#pragma once
/// Where the belt is and how big it is.
///
/// Belt frame: origin on the belt's centre line at its upstream end, on the belt surface; x along the
/// direction of travel, y across (left when looking downstream), z up. The belt plane is horizontal in
/// the robot base frame (a tilted belt is not modelled); the belt frame is placed in the robot frame by
/// a yaw about z and the position of its origin. Running the belt the other way round the robot means
/// turning this frame by π: in the belt frame parts always travel towards +x.

#include <Eigen/Core>

#include <cmath>

namespace deltapick::rig {

using Vec3 = Eigen::Vector3d;

struct BeltGeometry
{
    double length = 1.5; ///< upstream end to downstream end along x [m] (assumption)
    double width = 0.30; ///< across y, centred on the centre line [m] (assumption)
    /// Belt-frame origin in the robot base frame [m] (assumption: the belt passes under the robot, its
    /// surface 0.80 m below the motor plane, its middle under the base centre).
    Vec3 origin{-0.75, 0.0, -0.80};
    double yaw = 0.0; ///< angle of the belt's x axis from the robot's x axis, about z [rad]

    [[nodiscard]] Vec3 toRobot(const Vec3 &beltPoint) const
    {
        const double c = std::cos(yaw), s = std::sin(yaw);
        return origin + Vec3(c * beltPoint.x() - s * beltPoint.y(), s * beltPoint.x() + c * beltPoint.y(), beltPoint.z());
    }
    [[nodiscard]] Vec3 toBelt(const Vec3 &robotPoint) const
    {
        const Vec3 d = robotPoint - origin;
        const double c = std::cos(yaw), s = std::sin(yaw);
        return {c * d.x() + s * d.y(), -s * d.x() + c * d.y(), d.z()};
    }
    /// Belt-frame angle → robot-frame angle about z [rad].
    [[nodiscard]] double angleToRobot(double beltAngle) const { return beltAngle + yaw; }
    [[nodiscard]] double angleToBelt(double robotAngle) const { return robotAngle - yaw; }
    /// True when a belt-frame point lies over the belt's surface (0 ≤ x ≤ length, |y| ≤ width / 2).
    [[nodiscard]] bool overBelt(const Vec3 &beltPoint) const
    {
        return beltPoint.x() >= 0.0 && beltPoint.x() <= length && std::abs(beltPoint.y()) <= 0.5 * width;
    }
};

} // namespace deltapick::rig
