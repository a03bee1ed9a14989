#pragma once
/// The drive's speed controller: PI from speed error to torque, with a torque (current) limit.
///
///   e = ω_ref − ω                                    [rad/s, motor side]
///   τ = Kp e + I + k_ff J α_ref,   I += Ki e dt      [N·m]
///   τ clamped to ±τ_max; while clamped, I only integrates errors that pull τ back inside
///   (conditional integration, so the loop does not wind up during a current-limited acceleration).
///
/// Tuning from a bandwidth: Kp = J ω_c, Ki = Kp · r ω_c, with J the inertia the drive is tuned for
/// (rotor + gearbox + estimated load, motor side). For the rigid plant the closed loop has its
/// crossover near ω_c (τ ≈ 1/ω_c) and a PI zero at r ω_c. The acceleration feed-forward k_ff J α_ref
/// (α_ref from the drive's own ramp or profile) lets the loop follow ramps without the slow lag and
/// overshoot a PI alone has. Kp = 0 disables the loop.

namespace deltapick::rig {

struct SpeedLoopParams
{
    double bandwidth = 100.0;    ///< ω_c [rad/s]: ≈ 10 ms speed-loop time constant (control-dynamics.md)
    double integralRatio = 0.25; ///< r: PI zero at r ω_c (0 = P only)
    /// Load inertia the drive is tuned for, in multiples of rotor + gearbox (assumption: 0.5, i.e. about
    /// 0.3 kg·m² at the joint behind the 1:50 Apex; Kinco calls it the inertia ratio).
    double inertiaRatio = 0.5;
    double accelerationFeedforward = 1.0; ///< k_ff: fraction of J α_ref added as torque (0 = none)
};

class SpeedLoop
{
public:
    /// `kp` [N·m·s/rad], `ki` [N·m/rad], `torqueLimit` [N·m] (> 0), `feedforwardInertia` k_ff J [kg·m²].
    void configure(double kp, double ki, double torqueLimit, double feedforwardInertia = 0.0);
    /// Gains from `params` for a motor-side inertia `motorSideInertia` [kg·m²].
    void tune(const SpeedLoopParams &params, double motorSideInertia, double torqueLimit);

    /// One step of `dt` [s]: torque [N·m] for reference and measured motor speed [rad/s], and the
    /// reference's acceleration [rad/s²] for the feed-forward.
    double update(double dt, double reference, double measured, double referenceAcceleration = 0.0);
    /// Clears the integrator (drive disabled).
    void reset() { m_integral = 0.0; }

    [[nodiscard]] double kp() const { return m_kp; }
    [[nodiscard]] double ki() const { return m_ki; }
    [[nodiscard]] double torqueLimit() const { return m_limit; }
    [[nodiscard]] bool saturated() const { return m_saturated; }

private:
    double m_kp = 0.0;
    double m_ki = 0.0;
    double m_limit = 0.0;
    double m_feedforwardInertia = 0.0;
    double m_integral = 0.0;
    bool m_saturated = false;
};

} // namespace deltapick::rig
