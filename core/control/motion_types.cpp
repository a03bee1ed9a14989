#include "core/control/motion_types.h"

namespace deltapick::control {

const char *motionStateName(MotionState state)
{
    switch (state) {
    case MotionState::Disconnected: return "disconnected";
    case MotionState::Connected: return "connected";
    case MotionState::Enabled: return "enabled";
    case MotionState::Moving: return "moving";
    case MotionState::Stopping: return "stopping";
    case MotionState::Fault: return "fault";
    case MotionState::EStop: return "e-stop";
    }
    return "?";
}

JointLimiterConfig MotionConfig::limiterConfig() const
{
    JointLimiterConfig c;
    c.positionMin = geometry.jointMin;
    c.positionMax = geometry.jointMax;
    if (geometry.platform == kinematics::PlatformKind::ThreeArmsRotary) {
        c.positionMin[3] = -geometry.rotaryJointLimit;
        c.positionMax[3] = geometry.rotaryJointLimit;
    }
    c.maxVelocity = driveTrain.jointMaxVelocity();
    c.maxAcceleration = driveTrain.jointMaxAcceleration;
    return c;
}

} // namespace deltapick::control
