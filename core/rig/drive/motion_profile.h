#pragma once
/// Set-point generators of the drive: the speed ramp of velocity mode 3 and the trapezoidal move of
/// profile position mode 1. Units are whatever the caller uses consistently (the drive uses motor
/// rad/s and encoder increments).

namespace deltapick::rig {

/// Rate-limits a speed set-point: `acceleration` when |speed| grows, `deceleration` when it shrinks
/// (crossing zero decelerates to 0 first). A limit ≤ 0 means "no limit" (step change).
class VelocityRamp
{
public:
    double update(double dt, double target, double acceleration, double deceleration);
    void reset(double value) { m_value = value; }
    [[nodiscard]] double value() const { return m_value; }

private:
    double m_value = 0.0;
};

/// Online trapezoidal move toward a target: accelerate, cruise at maxVelocity, and brake on
/// v = √(2 · deceleration · distance to go) so it lands on the target. A new target can be set at any
/// time; the move continues from the current position and velocity.
class PositionProfile
{
public:
    /// At rest at `position`, target = position.
    void reset(double position);
    void setTarget(double target);
    void update(double dt, double maxVelocity, double acceleration, double deceleration);

    [[nodiscard]] double position() const { return m_position; }
    [[nodiscard]] double velocity() const { return m_velocity; }
    [[nodiscard]] double target() const { return m_target; }
    [[nodiscard]] bool finished() const { return m_position == m_target && m_velocity == 0.0; }

private:
    double m_position = 0.0;
    double m_velocity = 0.0;
    double m_target = 0.0;
};

} // namespace deltapick::rig
