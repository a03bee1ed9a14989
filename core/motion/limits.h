#pragma once
/// Drive-train limits that bound every trajectory, jog and control command.
///
/// Defaults are the lab robot's: Kinco SME80S motors rated 3000 rpm, Apex PEII 120 gearboxes 1:50
/// (paper, section 2). The joint acceleration and jerk limits are DeltaPick assumptions sized from
/// the motor's peak torque through the gearbox against the arm inertia (docs/geometry.md).

#include <numbers>

namespace deltapick::motion {

struct DriveTrain
{
    double motorMaxRpm = 3000.0;          ///< motor speed limit [rpm] (SME80S rated speed)
    double gearRatio = 50.0;              ///< N: motor turns per joint turn (Apex PEII 120, 1:50)
    double jointMaxAcceleration = 150.0;  ///< [rad/s²] (assumption, docs/geometry.md)
    double jointMaxJerk = 3000.0;         ///< [rad/s³] (assumption)

    /// Joint speed limit [rad/s]: motorMaxRpm / N in rad/s (6.28 rad/s for 3000 rpm and 1:50).
    [[nodiscard]] double jointMaxVelocity() const { return motorMaxRpm * 2.0 * std::numbers::pi / 60.0 / gearRatio; }
    /// Motor rpm for a joint speed [rad/s] (477.5 rpm per rad/s at 1:50).
    [[nodiscard]] double motorRpmFromJoint(double jointRadPerSec) const
    {
        return jointRadPerSec * gearRatio * 60.0 / (2.0 * std::numbers::pi);
    }
};

/// Limits of one axis of a planned profile (S-curve, motion-law duration). Unlike JointLimits every
/// field is required: a profile cannot be planned against "no limit", so 0 is refused, not ignored.
struct AxisLimits
{
    double maxVelocity = 0.0;     ///< [unit/s], finite and > 0
    double maxAcceleration = 0.0; ///< [unit/s²], finite and > 0
    double maxJerk = 0.0;         ///< [unit/s³], finite and > 0
};

/// Limits applied sample by sample to joint motion. A limit of 0 means "not checked".
struct JointLimits
{
    double maxVelocity = 0.0;     ///< [rad/s]
    double maxAcceleration = 0.0; ///< [rad/s²]
    double maxJerk = 0.0;         ///< [rad/s³]

    [[nodiscard]] static JointLimits from(const DriveTrain &d)
    {
        return {d.jointMaxVelocity(), d.jointMaxAcceleration, d.jointMaxJerk};
    }
};

} // namespace deltapick::motion
