#pragma once
/// Static holding torque of the loaded mechanism, joint side and motor side, and whether a drive train
/// can hold it continuously: the check behind the paper's first version (Bonmet 6 N·m direct drive,
/// tripped) against the production one (Kinco SME80S through a 1:50 gearbox).

#include "core/rig/mechanism/delta_dynamics.h"

namespace deltapick::rig {

struct HoldingTorqueReport
{
    ConfigurationStatus status = ConfigurationStatus::NonFinite;
    JointTorque joint = JointTorque::Zero(); ///< joint-side torque that holds the pose, −g(q) [N·m]
    JointTorque motor = JointTorque::Zero(); ///< motor side, τ / (N η) [N·m]
    double worstJoint = 0.0;                 ///< max |joint| [N·m]
    double worstMotor = 0.0;                 ///< max |motor| [N·m]
    int worstAxis = -1;                      ///< 0-based joint of worstMotor
    double ratedTorque = 0.0;                ///< the drive train's continuous motor torque [N·m] (0 = not known)
    double peakTorque = 0.0;                 ///< its peak motor torque [N·m] (0 = not known)

    [[nodiscard]] bool ok() const { return status == ConfigurationStatus::Ok; }
    /// Utilisation of the continuous rating, worstMotor / ratedTorque (infinity when not known).
    [[nodiscard]] double ratedUtilisation() const;
    /// True when every motor holds its share within the continuous rating (holding is a continuous load:
    /// above it the drive's I²t or over-current protection trips).
    [[nodiscard]] bool holdsContinuously() const { return ok() && ratedTorque > 0.0 && worstMotor <= ratedTorque; }
};

/// Holding torque at joint position q (FK warm-started from `guess`) with the dynamics' parameters
/// (payload included). Motor side at standstill uses the driving direction, τ / (N η).
[[nodiscard]] HoldingTorqueReport holdingTorque(const DeltaDynamics &dynamics, const kinematics::JointVector &q,
                                                const kinematics::Pose &guess);
[[nodiscard]] HoldingTorqueReport holdingTorque(const DeltaDynamics &dynamics, const kinematics::JointVector &q);

} // namespace deltapick::rig
