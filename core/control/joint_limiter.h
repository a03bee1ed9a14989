#pragma once
/// The one limiter stage between every motion source (trajectory, jog, teach, production) and the
/// drives. It works on joint velocity commands, so it is the last word before a speed reaches a drive.
///
/// enforce() changes the commanded joint velocities so that, for each joint:
///  1. |v| ≤ maxVelocity;
///  2. |v − v_prev| ≤ maxAcceleration · dt (no step the drive's speed loop would turn into a torque spike);
///  3. the joint can still stop before its soft limit after holding the command for one cycle:
///     towards a limit at distance d, v·dt + v²/(2a) ≤ d with a = maxAcceleration, and v = 0 at or past
///     the limit (moving back out is allowed);
///  4. a non-finite command becomes 0.
/// Rule 3 wins over rule 2: braking for a limit may exceed the acceleration bound (safety first).
/// It returns true if anything was changed and says which joint and why.

#include <Eigen/Core>

#include <array>

namespace deltapick::control {

struct JointLimiterConfig
{
    std::array<double, 4> positionMin{-0.6, -0.6, -0.6, -0.6}; ///< soft limits [rad]
    std::array<double, 4> positionMax{1.5, 1.5, 1.5, 1.5};     ///< [rad]
    double maxVelocity = 6.28;      ///< [rad/s]
    double maxAcceleration = 150.0; ///< [rad/s²]
};

enum class LimitReason { None, NonFinite, Velocity, Acceleration, SoftLimit };

struct LimiterReport
{
    bool changed = false;
    int joint = -1;                  ///< first joint that was changed
    LimitReason reason = LimitReason::None;
};

class JointLimiter
{
public:
    explicit JointLimiter(const JointLimiterConfig &config = {}) : m_config(config) {}
    void setConfig(const JointLimiterConfig &config) { m_config = config; }
    [[nodiscard]] const JointLimiterConfig &config() const { return m_config; }

    /// position: current joint angles [rad]; previous: last velocity command sent [rad/s];
    /// desired: velocity command to limit in place [rad/s]; dt: cycle period [s].
    LimiterReport enforce(const Eigen::Vector4d &position, const Eigen::Vector4d &previous, Eigen::Vector4d &desired,
                          double dt) const;

    /// Distance to the nearest soft limit of a joint [rad] (negative when past it).
    [[nodiscard]] double softLimitMargin(int joint, double position) const;

private:
    JointLimiterConfig m_config;
};

} // namespace deltapick::control
