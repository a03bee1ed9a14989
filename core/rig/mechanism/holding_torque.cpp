#include "core/rig/mechanism/holding_torque.h"

#include <cmath>
#include <limits>

namespace deltapick::rig {

double HoldingTorqueReport::ratedUtilisation() const
{
    return ratedTorque > 0.0 ? worstMotor / ratedTorque : std::numeric_limits<double>::infinity();
}

HoldingTorqueReport holdingTorque(const DeltaDynamics &dynamics, const kinematics::JointVector &q,
                                  const kinematics::Pose &guess)
{
    HoldingTorqueReport r;
    const auto &drive = dynamics.params().drive;
    r.ratedTorque = drive.ratedTorque;
    r.peakTorque = drive.peakTorque;
    const DynamicsConfiguration c = dynamics.configure(q, guess);
    r.status = c.status;
    if (!c.ok())
        return r;
    r.joint = dynamics.staticHoldingTorque(c);
    r.motor = dynamics.motorTorqueFromJoint(r.joint, JointRateVector::Zero());
    r.worstJoint = r.joint.cwiseAbs().maxCoeff();
    Eigen::Index axis = 0;
    r.worstMotor = r.motor.cwiseAbs().maxCoeff(&axis);
    r.worstAxis = static_cast<int>(axis);
    return r;
}

HoldingTorqueReport holdingTorque(const DeltaDynamics &dynamics, const kinematics::JointVector &q)
{
    return holdingTorque(dynamics, q, dynamics.kinematics().homePose());
}

} // namespace deltapick::rig
