#pragma once
/// The conveyor: a belt driven by a DC motor through a speed-controller module whose input is an
/// analogue set-point voltage (the IO board's DAC/PWM output).
///
///     v_cmd = k_v · clamp(u, 0, u_fs)                         u: set-point [V], k_v [mm/s per V]
///     v̇     = clamp((v_cmd − v) / τ, −a_max, a_max)           first-order lag with a ramp limit
///     s     = ∫ v dt                                          belt position [m], only ever increases
/// The lag is integrated exactly over a step (v moves by (v_cmd − v)(1 − e^(−dt/τ))), then limited
/// to a_max dt, so the result does not depend on the step for steps well below τ.
///
/// Encoder (optional): an incremental quadrature encoder on a belt roller, counts = ⌊s · counts/m⌋ as a
/// 64-bit integer, with the A/B channel levels of that count.
/// Stall fault: the belt jams; its speed drops to 0 at once and stays there while the set-point still
/// commands motion, until the fault is cleared (then it ramps up again).

#include "core/rig/cell/belt_geometry.h"

#include <cstdint>
#include <optional>

namespace deltapick::rig {

struct ConveyorEncoderParams
{
    bool fitted = true;
    /// Quadrature counts (4 per line) per metre of belt travel (assumption: 1000-line encoder on a
    /// roller of 100 mm circumference → 40 000 counts/m, 25 µm per count).
    double countsPerMetre = 40000.0;
};

struct ConveyorParams
{
    double setPointFullScale = 5.0;   ///< analogue input range of the speed controller, 5 or 10 [V]
    double mmPerSecondPerVolt = 60.0; ///< belt speed per set-point volt [mm/s per V] (assumption: 300 mm/s at 5 V)
    double timeConstant = 0.15;       ///< τ of speed controller + motor + belt [s] (assumption)
    double maxAcceleration = 0.5;     ///< ramp limit of the speed controller [m/s²] (assumption)
    BeltGeometry geometry;
    ConveyorEncoderParams encoder;
};

struct EncoderChannels
{
    bool a = false;
    bool b = false;
};

class Conveyor
{
public:
    explicit Conveyor(const ConveyorParams &params = {});

    [[nodiscard]] const ConveyorParams &params() const { return m_params; }
    [[nodiscard]] const BeltGeometry &geometry() const { return m_params.geometry; }

    /// Speed-controller input [V]; non-finite values are taken as 0, values are clamped to [0, full scale].
    void setSetPoint(double volts);
    [[nodiscard]] double setPoint() const { return m_setPoint; }
    /// Belt speed the set-point asks for [m/s].
    [[nodiscard]] double commandedSpeed() const;

    void setStallFault(bool stalled);
    [[nodiscard]] bool stalled() const { return m_stalled; }

    /// Advances by dt [s] (ignored unless finite and > 0).
    void step(double dt);

    /// Ground truth: belt speed [m/s], belt position [m], acceleration of the last step [m/s²].
    [[nodiscard]] double speed() const { return m_speed; }
    [[nodiscard]] double position() const { return m_position; }
    [[nodiscard]] double acceleration() const { return m_acceleration; }

    /// What the encoder reports: its count, and A/B levels; std::nullopt when no encoder is fitted.
    [[nodiscard]] std::optional<std::int64_t> encoderCount() const;
    [[nodiscard]] std::optional<EncoderChannels> encoderChannels() const;

private:
    ConveyorParams m_params;
    double m_setPoint = 0.0;
    double m_speed = 0.0;
    double m_position = 0.0;
    double m_acceleration = 0.0;
    bool m_stalled = false;
};

} // namespace deltapick::rig
