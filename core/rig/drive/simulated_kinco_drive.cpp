#include "core/rig/drive/simulated_kinco_drive.h"

#include "core/drives/kinco_units.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace deltapick::rig {

namespace kinco = drives::kinco;
using drives::ds402::State;

namespace {

constexpr double kRpmToRadPerSec = 2.0 * std::numbers::pi / 60.0;

/// Joint speed below which the gear's loss changes side smoothly [rad/s]: keeps the torque continuous
/// through standstill instead of chattering between η and 1/η.
constexpr double kEfficiencyBlendSpeed = 1e-3;

/// Output torque per N × input torque: η when the motor drives the load (τ ω > 0), 1/η when the load
/// drives the motor, blended over ±kEfficiencyBlendSpeed.
double gearEfficiencyFactor(double efficiency, double torque, double jointVelocity)
{
    const double direction = torque >= 0.0 ? jointVelocity : -jointVelocity;
    const double motoring = 0.5 * (1.0 + std::tanh(direction / kEfficiencyBlendSpeed));
    return motoring * efficiency + (1.0 - motoring) / efficiency;
}

const SimulatedKincoDriveConfig &validated(const SimulatedKincoDriveConfig &config)
{
    const auto fail = [](const std::string &field, double value) {
        throw std::invalid_argument("SimulatedKincoDriveConfig: " + field + " = " + std::to_string(value)
                                    + " is out of range");
    };
    const MotorParams &motor = config.train.motor;
    if (config.unitId < 1 || config.unitId > 247)
        fail("unitId", config.unitId);
    if (motor.encoderResolution <= 0)
        fail("train.motor.encoderResolution", motor.encoderResolution);
    if (!(motor.torqueConstant > 0.0))
        fail("train.motor.torqueConstant", motor.torqueConstant);
    if (!(motor.peakTorque > 0.0))
        fail("train.motor.peakTorque", motor.peakTorque);
    if (!(motor.ratedCurrent > 0.0))
        fail("train.motor.ratedCurrent", motor.ratedCurrent);
    if (!(motor.rotorInertia > 0.0))
        fail("train.motor.rotorInertia", motor.rotorInertia);
    if (!(config.train.gear.ratio > 0.0))
        fail("train.gear.ratio", config.train.gear.ratio);
    if (!(config.train.gear.efficiency > 0.0) || config.train.gear.efficiency > 1.0)
        fail("train.gear.efficiency", config.train.gear.efficiency);
    if (!(config.drivePeakCurrent > 0.0))
        fail("drivePeakCurrent", config.drivePeakCurrent);
    return config;
}

} // namespace

SimulatedKincoDrive::SimulatedKincoDrive(SimulatedKincoDriveConfig config)
    : m_config(validated(config))
    , m_twoPiOverRes(2.0 * std::numbers::pi / m_config.train.motor.encoderResolution)
    , m_currentUnitsPerAmp(kinco::currentUnitsPerAmp(m_config.drivePeakCurrent))
    , m_backlash(m_config.train.gear.ratio * m_config.train.gear.backlash, m_config.train.motorSideInertia())
    , m_alarms(m_config.alarms, m_config.train.motor.ratedCurrent, m_config.train.motor.peakCurrent)
{
    const MotorParams &motor = m_config.train.motor;
    const double torqueLimit = std::min(motor.peakTorque, m_config.drivePeakCurrent * motor.torqueConstant);
    m_speedLoop.tune(m_config.speedLoop, m_config.train.motorSideInertia(), torqueLimit);
    m_parameters = defaultParameters();
    m_stored = m_parameters;
}

SimulatedKincoDrive::Parameters SimulatedKincoDrive::defaultParameters() const
{
    const DriveParameterDefaults &d = m_config.parameters;
    const int res = m_config.train.motor.encoderResolution;
    Parameters p;
    const double maxRpm = d.maxSpeedRpm > 0.0 ? d.maxSpeedRpm : m_config.train.motor.maxSpeed;
    p.maxSpeed = static_cast<std::uint16_t>(std::clamp(std::round(maxRpm), 0.0, 65535.0));
    p.profileSpeed = static_cast<std::uint32_t>(std::max(0, kinco::rpmToDec(d.profileSpeedRpm, res)));
    p.profileAcceleration = kinco::rpsPerSecondToAccelDec(d.profileAcceleration, res);
    p.profileDeceleration = kinco::rpsPerSecondToAccelDec(d.profileDeceleration, res);
    p.quickStopDeceleration = kinco::rpsPerSecondToAccelDec(d.quickStopDeceleration, res);
    p.maxFollowingError = d.maxFollowingError;
    p.invertDirection = d.invertDirection ? 1 : 0;
    return p;
}

double SimulatedKincoDrive::decToMotorRadPerSec(double dec) const
{
    return dec / kinco::decPerRpm(m_config.train.motor.encoderResolution) * kRpmToRadPerSec;
}

double SimulatedKincoDrive::accelDecToMotorRadPerSec2(std::uint32_t dec) const
{
    return kinco::accelDecToRpsPerSecond(dec, m_config.train.motor.encoderResolution) * 2.0 * std::numbers::pi;
}

void SimulatedKincoDrive::resetSetPoints()
{
    m_ramp.reset(m_motorSpeed);
    m_profile.reset(static_cast<double>(m_encoderPosition));
}

void SimulatedKincoDrive::trip(std::uint16_t errorBits)
{
    m_errorState = static_cast<std::uint16_t>(m_errorState | errorBits);
    m_stateMachine.fault();
    m_speedLoop.reset();
}

SimulatedKincoDrive::SpeedReference SimulatedKincoDrive::speedReferenceFor(double dt)
{
    const double maxSpeed = m_parameters.maxSpeed * kRpmToRadPerSec;
    const auto ramped = [&](double target, double acceleration, double deceleration) {
        const double before = m_ramp.value();
        const double speed = m_ramp.update(dt, std::clamp(target, -maxSpeed, maxSpeed), acceleration, deceleration);
        return SpeedReference{speed, (speed - before) / dt};
    };
    if (m_stateMachine.state() == State::QuickStopActive) {
        const double rate = accelDecToMotorRadPerSec2(m_parameters.quickStopDeceleration);
        const SpeedReference reference = ramped(0.0, rate, rate);
        if (reference.speed == 0.0 && std::abs(m_motorSpeed) < m_config.standstillRpm * kRpmToRadPerSec)
            m_stateMachine.quickStopFinished(m_config.quickStopHolds);
        return reference;
    }
    switch (static_cast<kinco::OperationMode>(m_mode)) {
    case kinco::OperationMode::Velocity:
        return ramped(decToMotorRadPerSec(m_targetVelocity), accelDecToMotorRadPerSec2(m_parameters.profileAcceleration),
                      accelDecToMotorRadPerSec2(m_parameters.profileDeceleration));
    case kinco::OperationMode::VelocityImmediate: {
        // No set-point generator: the step goes to the PI as it is, without feed-forward.
        const double speed = std::clamp(decToMotorRadPerSec(m_targetVelocity), -maxSpeed, maxSpeed);
        m_ramp.reset(speed);
        return {speed, 0.0};
    }
    case kinco::OperationMode::ProfilePosition: {
        const int res = m_config.train.motor.encoderResolution;
        const double incPerRad = 1.0 / m_twoPiOverRes;
        const double profileSpeed = std::min(decToMotorRadPerSec(m_parameters.profileSpeed), maxSpeed) * incPerRad;
        const double acc = kinco::accelDecToRpsPerSecond(m_parameters.profileAcceleration, res) * res;
        const double dec = kinco::accelDecToRpsPerSecond(m_parameters.profileDeceleration, res) * res;
        const double before = m_profile.velocity();
        m_profile.update(dt, profileSpeed, acc, dec);
        const double error = m_profile.position() - static_cast<double>(m_encoderPosition);
        const double speed = (m_profile.velocity() + m_config.positionGain * error) * m_twoPiOverRes;
        m_ramp.reset(speed);
        return {std::clamp(speed, -maxSpeed, maxSpeed), (m_profile.velocity() - before) / dt * m_twoPiOverRes};
    }
    case kinco::OperationMode::Torque:
    case kinco::OperationMode::Homing:
    default:
        m_ramp.reset(0.0);
        return {0.0, 0.0};
    }
}

double SimulatedKincoDrive::update(double dt, const DriveFeedback &feedback)
{
    const std::lock_guard lock(m_mutex);
    if (!(dt > 0.0))
        return m_motorTorque; // no time passed: keep the last command
    const GearParams &gear = m_config.train.gear;
    const double sign = m_parameters.invertDirection != 0 ? -1.0 : 1.0;

    const double motorAngle = gear.ratio * feedback.jointAngle + m_backlash.play();
    const double motorSpeed = gear.ratio * feedback.jointVelocity + m_backlash.playVelocity();
    m_motorSpeed = sign * motorSpeed;
    m_encoderPosition = static_cast<std::int64_t>(std::llround(sign * motorAngle / m_twoPiOverRes))
                      + feedback.encoderOffset + m_encoderJump;

    double torque = 0.0;
    bool checkFollowing = false;
    double followingError = 0.0;
    if (m_stateMachine.torqueEnabled()) {
        const SpeedReference reference = speedReferenceFor(dt);
        m_speedReference = reference.speed;
        torque = m_speedLoop.update(dt, reference.speed, m_motorSpeed, reference.acceleration);
        if (m_stateMachine.state() == State::OperationEnabled
            && m_mode == static_cast<std::int8_t>(kinco::OperationMode::ProfilePosition)) {
            checkFollowing = true;
            followingError = m_profile.position() - static_cast<double>(m_encoderPosition);
        }
    } else {
        m_speedLoop.reset();
        resetSetPoints();
        m_speedReference = 0.0;
    }
    if (!m_stateMachine.torqueEnabled())
        torque = 0.0; // the quick stop has just finished

    m_current = torque / m_config.train.motor.torqueConstant;
    const double window = m_parameters.maxFollowingError;
    m_followingErrorFlag = checkFollowing && window > 0.0 && std::abs(followingError) > window;
    const std::uint16_t tripped = m_alarms.update(dt, m_current, checkFollowing, followingError, window);
    if (tripped != 0) {
        trip(tripped);
        torque = 0.0;
        m_current = 0.0;
    }

    m_targetReached = false;
    if (m_stateMachine.state() == State::OperationEnabled) {
        const auto mode = static_cast<kinco::OperationMode>(m_mode);
        if (mode == kinco::OperationMode::Velocity || mode == kinco::OperationMode::VelocityImmediate) {
            m_targetReached = std::abs(m_motorSpeed - decToMotorRadPerSec(m_targetVelocity))
                            <= m_config.speedWindowRpm * kRpmToRadPerSec;
        } else if (mode == kinco::OperationMode::ProfilePosition) {
            m_targetReached = m_profile.finished() && std::abs(followingError) <= m_config.positionWindow;
        }
    }

    m_motorTorque = sign * torque;
    const double transmitted = m_backlash.update(dt, m_motorTorque);
    m_jointTorque = gear.ratio * transmitted * gearEfficiencyFactor(gear.efficiency, transmitted, feedback.jointVelocity);
    return m_motorTorque;
}

double SimulatedKincoDrive::jointTorque() const
{
    const std::lock_guard lock(m_mutex);
    return m_jointTorque;
}

void SimulatedKincoDrive::injectAlarm(std::uint16_t errorBits)
{
    const std::lock_guard lock(m_mutex);
    if (errorBits != 0)
        trip(errorBits);
}

void SimulatedKincoDrive::injectEncoderJump(std::int64_t increments)
{
    const std::lock_guard lock(m_mutex);
    m_encoderJump += increments;
    m_encoderPosition += increments;
}

void SimulatedKincoDrive::powerCycle()
{
    const std::lock_guard lock(m_mutex);
    m_parameters = m_stored;
    m_stateMachine.powerCycle();
    m_alarms = AlarmMonitor(m_config.alarms, m_config.train.motor.ratedCurrent, m_config.train.motor.peakCurrent);
    m_speedLoop.reset();
    m_backlash.reset(m_backlash.play());
    m_controlword = 0;
    m_mode = 0;
    m_targetVelocity = 0;
    m_targetPosition = 0;
    m_errorState = 0;
    m_setPointAcknowledge = false;
    m_followingErrorFlag = false;
    m_targetReached = false;
    m_motorTorque = 0.0;
    m_jointTorque = 0.0;
    m_current = 0.0;
    resetSetPoints();
}

DriveSnapshot SimulatedKincoDrive::snapshot() const
{
    const std::lock_guard lock(m_mutex);
    DriveSnapshot s;
    s.state = m_stateMachine.state();
    s.statusword = statusword();
    s.controlword = m_controlword;
    s.errorState = m_errorState;
    s.operationMode = m_mode;
    s.targetVelocity = m_targetVelocity;
    s.encoderPosition = m_encoderPosition;
    s.actualSpeed = static_cast<std::int32_t>(registerValue(kinco::RegisterId::ActualSpeed));
    s.actualCurrentUnits = static_cast<std::int16_t>(registerValue(kinco::RegisterId::ActualCurrent));
    s.speedReference = m_speedReference;
    s.motorSpeed = m_motorSpeed;
    s.motorTorque = m_motorTorque;
    s.jointTorque = m_jointTorque;
    s.current = m_current;
    s.i2tLevel = m_alarms.i2tLevel();
    s.play = m_backlash.play();
    s.storeCount = m_storeCount;
    return s;
}

} // namespace deltapick::rig
