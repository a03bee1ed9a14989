// The Modbus side of SimulatedKincoDrive: the register server over the Kinco table, with the refusal
// policy of RegisterPolicy. Everything here runs with m_mutex held.

#include "core/rig/drive/simulated_kinco_drive.h"

#include "core/drives/kinco_units.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace deltapick::rig {

namespace kinco = drives::kinco;
namespace ds402 = drives::ds402;
using kinco::RegisterId;
using modbus::ExceptionCode;

std::optional<modbus::Bytes> SimulatedKincoDrive::handleRequestPdu(std::span<const std::uint8_t> pdu, bool broadcast)
{
    const std::lock_guard lock(m_mutex);
    if (broadcast) {
        // Broadcast writes are executed, never answered; broadcast reads are meaningless and ignored.
        if (!pdu.empty() && pdu[0] != modbus::fc::ReadHoldingRegisters)
            (void)modbus::serveHoldingRegisterRequest(pdu, *this, m_config.registers.exceptionStyle);
        return std::nullopt;
    }
    return modbus::serveHoldingRegisterRequest(pdu, *this, m_config.registers.exceptionStyle);
}

std::optional<ExceptionCode> SimulatedKincoDrive::readHoldingRegisters(std::uint16_t start,
                                                                       std::span<std::uint16_t> out)
{
    const RegisterPolicy &policy = m_config.registers;
    std::size_t i = 0;
    while (i < out.size()) {
        const auto address = static_cast<std::uint16_t>(start + i);
        const auto hit = kinco::findRegister(address);
        if (!hit)
            return policy.unknownAddress;
        const kinco::RegisterInfo &info = *hit->info;
        const std::size_t wordsLeftInObject = info.words - hit->wordOffset;
        const bool partial = hit->wordOffset != 0 || out.size() - i < wordsLeftInObject;
        if (partial && !policy.allowPartialObjectAccess)
            return policy.unknownAddress;
        const std::uint32_t value = registerValue(info.id);
        const auto words = kinco::splitLowWordFirst(value);
        for (std::size_t w = hit->wordOffset; w < info.words && i < out.size(); ++w, ++i)
            out[i] = words[w];
    }
    return std::nullopt;
}

std::optional<ExceptionCode> SimulatedKincoDrive::writeHoldingRegisters(std::uint8_t functionCode,
                                                                        std::uint16_t start,
                                                                        std::span<const std::uint16_t> values)
{
    (void)functionCode; // FC 0x06 and 0x10 behave alike; a 1-word write to a 32-bit object is "partial"
    const RegisterPolicy &policy = m_config.registers;
    struct PendingWrite
    {
        const kinco::RegisterInfo *info;
        std::uint32_t value;
    };
    std::vector<PendingWrite> pending;

    // Validate everything first: a refused request changes nothing.
    std::size_t i = 0;
    while (i < values.size()) {
        const auto address = static_cast<std::uint16_t>(start + i);
        const auto hit = kinco::findRegister(address);
        if (!hit)
            return policy.unknownAddress;
        const kinco::RegisterInfo &info = *hit->info;
        const std::size_t wordsLeftInObject = info.words - hit->wordOffset;
        const bool partial = hit->wordOffset != 0 || values.size() - i < wordsLeftInObject;
        if (partial && !policy.allowPartialObjectAccess)
            return policy.unknownAddress;
        auto words = kinco::splitLowWordFirst(registerValue(info.id));
        for (std::size_t w = hit->wordOffset; w < info.words && i < values.size(); ++w, ++i)
            words[w] = values[i];
        const std::uint32_t value = info.words == 1 ? words[0] : kinco::joinLowWordFirst(words[0], words[1]);
        if (info.access == kinco::Access::ReadOnly) {
            if (!policy.acknowledgeReadOnlyWrites)
                return policy.readOnlyWrite;
            continue; // acknowledged and ignored
        }
        if (const auto refusal = validateWrite(info, value))
            return refusal;
        pending.push_back({&info, value});
    }
    for (const PendingWrite &write : pending)
        applyWrite(write.info->id, write.value);
    return std::nullopt;
}

std::optional<ExceptionCode> SimulatedKincoDrive::validateWrite(const kinco::RegisterInfo &info,
                                                                std::uint32_t value) const
{
    const ExceptionCode invalid = m_config.registers.invalidValue;
    switch (info.id) {
    case RegisterId::OperationMode: {
        const auto mode = kinco::decodeOperationMode(static_cast<std::uint16_t>(value));
        // Torque (4) and homing (6) exist on the drive but are not simulated: refused, not faked.
        if (!mode || (*mode != 1 && *mode != 3 && *mode != -3))
            return invalid;
        return std::nullopt;
    }
    case RegisterId::InvertDirection:
        return value <= 1 ? std::nullopt : std::optional(invalid);
    case RegisterId::StoreParameters:
        return value == kinco::kStoreAllParameters ? std::nullopt : std::optional(invalid);
    case RegisterId::ProfileAcceleration:
    case RegisterId::ProfileDeceleration:
    case RegisterId::QuickStopDeceleration:
        return value > 0 ? std::nullopt : std::optional(invalid);
    default:
        return std::nullopt;
    }
}

void SimulatedKincoDrive::applyWrite(RegisterId id, std::uint32_t value)
{
    const auto word = static_cast<std::uint16_t>(value);
    switch (id) {
    case RegisterId::Controlword:
        applyControlword(word);
        break;
    case RegisterId::OperationMode:
        m_mode = *kinco::decodeOperationMode(word);
        m_setPointAcknowledge = false;
        resetSetPoints(); // bumpless: the new mode starts from the actual speed and position
        break;
    case RegisterId::TargetVelocity:
        m_targetVelocity = static_cast<std::int32_t>(value);
        break;
    case RegisterId::TargetPosition:
        m_targetPosition = static_cast<std::int32_t>(value);
        break;
    case RegisterId::ProfileSpeed:
        m_parameters.profileSpeed = value;
        break;
    case RegisterId::MaxSpeed:
        m_parameters.maxSpeed = word;
        break;
    case RegisterId::ProfileAcceleration:
        m_parameters.profileAcceleration = value;
        break;
    case RegisterId::ProfileDeceleration:
        m_parameters.profileDeceleration = value;
        break;
    case RegisterId::QuickStopDeceleration:
        m_parameters.quickStopDeceleration = value;
        break;
    case RegisterId::InvertDirection:
        m_parameters.invertDirection = word;
        break;
    case RegisterId::MaxFollowingError:
        m_parameters.maxFollowingError = value;
        break;
    case RegisterId::StoreParameters:
        m_stored = m_parameters;
        ++m_storeCount;
        break;
    case RegisterId::Statusword:
    case RegisterId::ActualPosition:
    case RegisterId::ActualSpeed:
    case RegisterId::ActualCurrent:
    case RegisterId::ErrorState:
        break; // read-only, filtered out before
    }
}

void SimulatedKincoDrive::applyControlword(std::uint16_t controlword)
{
    namespace control = ds402::control;
    const std::uint16_t previous = m_controlword;
    m_controlword = controlword;
    const ds402::State before = m_stateMachine.state();
    const auto transition = m_stateMachine.onControlword(controlword);
    if (transition.faultResetRequested && m_alarms.resetAllowed()) {
        m_stateMachine.resetFault();
        m_errorState = 0;
        m_followingErrorFlag = false;
        m_alarms.clearTimers();
    }
    const ds402::State after = m_stateMachine.state();
    if (after == ds402::State::OperationEnabled && before != ds402::State::OperationEnabled
        && before != ds402::State::QuickStopActive)
        resetSetPoints();

    const bool newSetPoint = (controlword & control::NewSetPointBit) != 0;
    if (!newSetPoint)
        m_setPointAcknowledge = false;
    const bool edge = newSetPoint && (previous & control::NewSetPointBit) == 0;
    if (edge && after == ds402::State::OperationEnabled
        && m_mode == static_cast<std::int8_t>(kinco::OperationMode::ProfilePosition)) {
        const bool relative = (controlword & control::RelativeBit) != 0;
        const double target = relative ? m_profile.target() + m_targetPosition : static_cast<double>(m_targetPosition);
        m_profile.setTarget(target);
        m_setPointAcknowledge = true;
    }
}

std::uint16_t SimulatedKincoDrive::statusword() const
{
    namespace status = ds402::status;
    unsigned word = ds402::stateBits(m_stateMachine.state()) | status::VoltageEnabledBit;
    if (m_targetReached)
        word |= status::TargetReachedBit;
    if (m_setPointAcknowledge)
        word |= status::SetPointAcknowledgeBit;
    if (m_followingErrorFlag || (m_errorState & kinco::error_bit::FollowingError) != 0)
        word |= status::FollowingErrorBit;
    if (m_alarms.i2tLevel() > m_config.alarms.i2tResetRatio)
        word |= status::WarningBit;
    return static_cast<std::uint16_t>(word);
}

std::uint32_t SimulatedKincoDrive::registerValue(RegisterId id) const
{
    const int res = m_config.train.motor.encoderResolution;
    switch (id) {
    case RegisterId::Controlword: return m_controlword;
    case RegisterId::Statusword: return statusword();
    case RegisterId::OperationMode:
        return kinco::encodeOperationMode(m_mode, m_config.registers.signExtendOperationMode);
    case RegisterId::ActualPosition:
        return static_cast<std::uint32_t>(static_cast<std::uint64_t>(m_encoderPosition) & 0xFFFF'FFFFu);
    case RegisterId::ActualSpeed:
        return static_cast<std::uint32_t>(kinco::rpmToDec(m_motorSpeed * 60.0 / (2.0 * std::numbers::pi), res));
    case RegisterId::ActualCurrent: {
        const double units = std::clamp(std::round(m_current * m_currentUnitsPerAmp), -32768.0, 32767.0);
        return static_cast<std::uint16_t>(static_cast<std::int16_t>(units));
    }
    case RegisterId::TargetVelocity: return static_cast<std::uint32_t>(m_targetVelocity);
    case RegisterId::TargetPosition: return static_cast<std::uint32_t>(m_targetPosition);
    case RegisterId::ProfileSpeed: return m_parameters.profileSpeed;
    case RegisterId::MaxSpeed: return m_parameters.maxSpeed;
    case RegisterId::ProfileAcceleration: return m_parameters.profileAcceleration;
    case RegisterId::ProfileDeceleration: return m_parameters.profileDeceleration;
    case RegisterId::QuickStopDeceleration: return m_parameters.quickStopDeceleration;
    case RegisterId::InvertDirection: return m_parameters.invertDirection;
    case RegisterId::MaxFollowingError: return m_parameters.maxFollowingError;
    case RegisterId::ErrorState: return m_errorState;
    case RegisterId::StoreParameters: return 0;
    }
    return 0;
}

} // namespace deltapick::rig
