#pragma once
/// A simulated Kinco FD422 servo drive: the drive's electronics only.
///
/// It serves the Kinco register map (core/drives/kinco_registers.h) as Modbus holding registers, runs
/// the DS402 state machine, the speed ramp / profile generator, the PI speed loop with its torque limit
/// and the alarms. It does NOT own the mechanism: each control step the plant passes the measured joint
/// angle and speed in, and gets the motor torque back:
///
///     const double motorTorque = drive.update(dt, plant.feedback());   // [N·m] at the motor shaft
///     plant.step(dt, drive.jointTorque());                             // [N·m] after the gearbox
///
/// jointTorque() is the motor torque through the gearbox: N η τ when the motor drives the load,
/// N τ / η when the load drives the motor, 0 while the backlash gap is crossed. A plant that applies the
/// gear itself may use the returned motor torque instead. The plant's inertia must include the
/// reflected rotor and gearbox inertia, DriveTrainParams::reflectedInertia().
///
/// Registers derived from the plant: actual position = round((N θ + play) · res / 2π) + encoder offset
/// + injected jumps (32-bit, wrapping); actual speed in DEC from N ω; actual current = τ / Kt in the
/// drive's units. With invert direction = 1 every drive-side sign is flipped.
///
/// Thread-safety: every public member may be called from any thread. One mutex guards the whole
/// drive state; update() (plant thread, 1 kHz) and handleRequestPdu() (bus thread, one transaction)
/// each hold it for a few microseconds, so a multi-register write is applied atomically between two
/// control steps, as in a real drive. The mutex inherits priority: the plant and bus threads run
/// real-time, snapshot() readers (camera, ground truth) may not.

#include "core/drives/ds402.h"
#include "core/drives/kinco_registers.h"
#include "core/platform/priority_inheritance_mutex.h"
#include "core/modbus/register_server.h"
#include "core/modbus/slave_device.h"
#include "core/rig/drive/drive_alarms.h"
#include "core/rig/drive/ds402_state_machine.h"
#include "core/rig/drive/gear_backlash.h"
#include "core/rig/drive/motion_profile.h"
#include "core/rig/drive/simulated_kinco_drive_config.h"
#include "core/rig/drive/speed_loop.h"

#include <cstdint>
#include <mutex>
#include <optional>

namespace deltapick::rig {

/// What the plant measured at the joint this step.
struct DriveFeedback
{
    double jointAngle = 0.0;        ///< [rad]
    double jointVelocity = 0.0;     ///< [rad/s]
    std::int64_t encoderOffset = 0; ///< encoder reading at joint angle 0 [increments]
};

/// A consistent copy of the drive's state for tests, logs and the UI.
struct DriveSnapshot
{
    drives::ds402::State state = drives::ds402::State::SwitchOnDisabled;
    std::uint16_t statusword = 0;
    std::uint16_t controlword = 0;
    std::uint16_t errorState = 0;
    std::int8_t operationMode = 0;
    std::int32_t targetVelocity = 0;   ///< [DEC]
    std::int64_t encoderPosition = 0;  ///< drive-side increments, not wrapped
    std::int32_t actualSpeed = 0;      ///< [DEC]
    std::int16_t actualCurrentUnits = 0;
    double speedReference = 0.0;       ///< [motor rad/s], drive side
    double motorSpeed = 0.0;           ///< [motor rad/s], drive side
    double motorTorque = 0.0;          ///< [N·m] at the motor shaft, plant side
    double jointTorque = 0.0;          ///< [N·m] after the gearbox, plant side
    double current = 0.0;              ///< [A], drive side
    double i2tLevel = 0.0;             ///< 1.0 = I²t trip level
    double play = 0.0;                 ///< backlash play [motor rad]
    std::uint64_t storeCount = 0;      ///< "store parameters" executed
};

class SimulatedKincoDrive final : public modbus::SlaveDevice, private modbus::HoldingRegisterMap
{
public:
    explicit SimulatedKincoDrive(SimulatedKincoDriveConfig config = {});

    [[nodiscard]] const SimulatedKincoDriveConfig &config() const { return m_config; }

    // Modbus side (bus threads)
    [[nodiscard]] std::uint8_t unitId() const override { return m_config.unitId; }
    [[nodiscard]] std::optional<modbus::Bytes> handleRequestPdu(std::span<const std::uint8_t> pdu,
                                                                bool broadcast) override;

    // Plant side (plant thread)
    /// One control step of `dt` [s] (≤ 1 ms recommended). Returns the motor torque [N·m], 0 unless
    /// operation is enabled (or a quick stop is braking).
    double update(double dt, const DriveFeedback &feedback);
    /// Torque the gearbox delivered to the joint during the last update() [N·m].
    [[nodiscard]] double jointTorque() const;

    // Fault injection (any thread)
    /// Raises error-state bits as if the drive had detected them: fault, torque off.
    void injectAlarm(std::uint16_t errorBits);
    /// Adds `increments` to the encoder reading from now on (a miscount or a glitch).
    void injectEncoderJump(std::int64_t increments);

    /// Power off and on: stored parameters are restored, errors cleared, state switch-on disabled.
    void powerCycle();

    [[nodiscard]] DriveSnapshot snapshot() const;

private:
    struct Parameters
    {
        std::uint16_t maxSpeed = 0;          ///< [rpm]
        std::uint32_t profileSpeed = 0;      ///< [DEC]
        std::uint32_t profileAcceleration = 0; ///< accel DEC
        std::uint32_t profileDeceleration = 0;
        std::uint32_t quickStopDeceleration = 0;
        std::uint32_t maxFollowingError = 0; ///< [increments]
        std::uint16_t invertDirection = 0;
    };

    // HoldingRegisterMap (called with m_mutex held)
    std::optional<modbus::ExceptionCode> readHoldingRegisters(std::uint16_t start,
                                                              std::span<std::uint16_t> out) override;
    std::optional<modbus::ExceptionCode> writeHoldingRegisters(std::uint8_t functionCode, std::uint16_t start,
                                                               std::span<const std::uint16_t> values) override;

    // register helpers (m_mutex held)
    [[nodiscard]] std::uint32_t registerValue(drives::kinco::RegisterId id) const;
    [[nodiscard]] std::optional<modbus::ExceptionCode> validateWrite(const drives::kinco::RegisterInfo &info,
                                                                     std::uint32_t value) const;
    void applyWrite(drives::kinco::RegisterId id, std::uint32_t value);
    void applyControlword(std::uint16_t controlword);
    [[nodiscard]] std::uint16_t statusword() const;

    // control helpers (m_mutex held)
    [[nodiscard]] Parameters defaultParameters() const;
    void resetSetPoints();
    void trip(std::uint16_t errorBits);
    [[nodiscard]] double decToMotorRadPerSec(double dec) const;
    [[nodiscard]] double accelDecToMotorRadPerSec2(std::uint32_t dec) const;
    struct SpeedReference
    {
        double speed = 0.0;        ///< [motor rad/s]
        double acceleration = 0.0; ///< of the set-point generator, for the feed-forward [rad/s²]
    };
    [[nodiscard]] SpeedReference speedReferenceFor(double dt);

    const SimulatedKincoDriveConfig m_config;
    const double m_twoPiOverRes;  ///< motor rad per increment
    const double m_currentUnitsPerAmp;

    mutable platform::PriorityInheritanceMutex m_mutex;
    Ds402StateMachine m_stateMachine;
    SpeedLoop m_speedLoop;
    VelocityRamp m_ramp;
    PositionProfile m_profile;
    GearBacklash m_backlash;
    AlarmMonitor m_alarms;

    Parameters m_parameters;
    Parameters m_stored;
    std::uint16_t m_controlword = 0;
    std::int8_t m_mode = 0;
    std::int32_t m_targetVelocity = 0;
    std::int32_t m_targetPosition = 0;
    std::uint16_t m_errorState = 0;
    bool m_setPointAcknowledge = false;
    bool m_followingErrorFlag = false;
    bool m_targetReached = false;
    std::uint64_t m_storeCount = 0;

    std::int64_t m_encoderJump = 0;
    std::int64_t m_encoderPosition = 0; ///< drive side, with offset and jumps
    double m_motorSpeed = 0.0;          ///< drive side [rad/s]
    double m_speedReference = 0.0;      ///< drive side [rad/s]
    double m_motorTorque = 0.0;         ///< plant side [N·m]
    double m_jointTorque = 0.0;         ///< plant side [N·m]
    double m_current = 0.0;             ///< drive side [A]
};

} // namespace deltapick::rig
