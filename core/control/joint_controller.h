#pragma once
/// Joint-space position controller whose output is a velocity command, for drives in speed mode.
///
/// Per joint and per cycle k (period T_k measured, not nominal):
///     e_k   = q_d(t_k) − q_k                                         [rad]  (paper's laws)
///     e_k   = q_d(t_{k+d}) − q̂_{k+d},  q̂_{k+d} = q_k + T_k Σ_{j=1..d} u_{k−j}   (FF+PID: delay compensation,
///             the commands already on their way are added to the measurement, as in a Smith predictor)
///     u_k   = FF + Kp e_k + Ki I_k + Kd D_k                          [rad/s]
///     FF    = (q_d(t_{k+d+1}) − q_d(t_{k+d})) / T_k    (velocity feed-forward, d = bus delay [cycles])
///     I_k   = I_{k−1} + e_k T_k, frozen while the output saturates in the direction of e (anti-windup)
///     D_k   = raw:      (e_k − e_{k−1}) / T_k
///             filtered: D_k = D_{k−1} + (T_k / (τ_d + T_k)) ((e_k − e_{k−1}) / T_k − D_{k−1})
///     u_k is clamped to ±maxVelocity; the drive gets rpm = N · 60/(2π) · u_k.
///
/// The laws of the paper (Table 4) are the special cases without feed-forward: P, PD with raw
/// difference, PD with a first-order filtered derivative, PID. DeltaPick's default is feed-forward +
/// delay compensation + PID with anti-windup and output clamp.
/// Gains: Kp [1/s], Ki [1/s²], Kd [—], τ_d [s]. A gain of 0 disables its term. maxVelocity = 0
/// disables the clamp (never used in production: the limiter stage clamps again).
/// reset() clears the integrator and the derivative memory; call it whenever motion (re)starts.

#include <array>
#include <string_view>

namespace deltapick::control {

enum class ControlLaw {
    P,                ///< paper: P only
    PdRaw,            ///< paper: PD with a raw difference derivative
    PdFiltered,       ///< paper: PD with a first-order low-pass filtered derivative
    Pid,              ///< paper: PID (filtered derivative)
    FeedForwardPid,   ///< DeltaPick default: velocity feed-forward + delay compensation + PID
};

[[nodiscard]] std::string_view controlLawName(ControlLaw law);

struct ControllerGains
{
    ControlLaw law = ControlLaw::FeedForwardPid;
    double kp = 20.0;            ///< [1/s]
    double ki = 40.0;            ///< [1/s²]
    double kd = 0.0;             ///< [—]
    double derivativeTau = 0.02; ///< τ_d of the derivative filter [s]
    double maxVelocity = 6.28;   ///< output clamp [rad/s]; 0 = none
    double integralLimit = 0.05; ///< |I| bound [rad·s]; 0 = none
    int delayCycles = 1;         ///< d: cycles between sampling q and the command taking effect (0-3)
};

/// What one cycle knows about one joint.
struct JointControlInput
{
    double desired = 0.0;     ///< q_d at the sample time of the measurement [rad]
    double desiredNext = 0.0; ///< q_d(t_{k+d}) [rad]: where the joint must be when the command acts
    double desiredAfter = 0.0;///< q_d(t_{k+d+1}) [rad]
    double measured = 0.0;    ///< q_k [rad]
    double period = 0.0;      ///< measured cycle period T_k [s]
    /// FF+PID: time from the measurement until this command takes effect [s]. When ≥ 0 the prediction
    /// is q̂ = q_k + horizon · u_{k−1} (the previous command still acts until then); when < 0 the
    /// controller assumes delayCycles whole periods.
    double horizon = -1.0;
};

class JointController
{
public:
    explicit JointController(const ControllerGains &gains = {}) : m_gains(gains) {}

    void setGains(const ControllerGains &gains) { m_gains = gains; }
    [[nodiscard]] const ControllerGains &gains() const { return m_gains; }
    void reset();

    /// Velocity command [rad/s]. Non-finite input or a non-positive period gives 0 and leaves the state
    /// unchanged (the caller reports the fault).
    [[nodiscard]] double update(const JointControlInput &in);

    [[nodiscard]] double lastError() const { return m_lastError; }
    [[nodiscard]] double integral() const { return m_integral; }

private:
    ControllerGains m_gains;
    double m_integral = 0.0;
    double m_lastError = 0.0;
    double m_derivative = 0.0;
    bool m_hasLast = false;
    std::array<double, 3> m_pending{}; ///< u_{k−1}, u_{k−2}, u_{k−3}
};

} // namespace deltapick::control
