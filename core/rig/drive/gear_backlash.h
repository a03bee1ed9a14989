#pragma once
/// Backlash of the gearbox, seen from the motor shaft.
///
/// The motor angle is N·θ_joint + p, where the play p lies in [−g/2, +g/2] with g = N × backlash
/// [motor rad]. While the teeth touch (p at a stop and the motor torque pressing into it) the torque
/// goes through the gear. Otherwise the rotor turns freely across the gap: p̈ = τ_m / J_rotor, and no
/// torque reaches the joint. Reaching a stop is an inelastic impact (ṗ = 0). The joint's own
/// acceleration during the crossing is neglected (it is N² times slower to accelerate than the rotor).

namespace deltapick::rig {

class GearBacklash
{
public:
    /// `gap` [motor rad] = gear ratio × output backlash; `rotorInertia` [kg·m²] rotor + gearbox input.
    GearBacklash(double gap, double rotorInertia);

    /// Advances the play by `dt` [s] under `motorTorque` [N·m]; returns the torque the gear takes
    /// from the motor [N·m] (the motor torque in contact, 0 while crossing the gap).
    double update(double dt, double motorTorque);

    /// Motor angle minus N × joint angle [motor rad].
    [[nodiscard]] double play() const { return m_play; }
    /// Its rate [motor rad/s].
    [[nodiscard]] double playVelocity() const { return m_playVelocity; }
    [[nodiscard]] double gap() const { return m_gap; }
    /// Play at a given value, at rest.
    void reset(double play = 0.0);

private:
    double m_gap;
    double m_inertia;
    double m_play = 0.0;
    double m_playVelocity = 0.0;
};

} // namespace deltapick::rig
