#include "core/drives/ds402.h"

namespace deltapick::drives::ds402 {

const char *stateName(State state)
{
    switch (state) {
    case State::NotReadyToSwitchOn: return "not ready to switch on";
    case State::SwitchOnDisabled: return "switch on disabled";
    case State::ReadyToSwitchOn: return "ready to switch on";
    case State::SwitchedOn: return "switched on";
    case State::OperationEnabled: return "operation enabled";
    case State::QuickStopActive: return "quick stop active";
    case State::FaultReactionActive: return "fault reaction active";
    case State::Fault: return "fault";
    }
    return "unknown";
}

std::uint16_t stateBits(State state)
{
    using namespace status;
    switch (state) {
    case State::NotReadyToSwitchOn: return 0;
    case State::SwitchOnDisabled: return SwitchOnDisabledBit;
    case State::ReadyToSwitchOn: return QuickStopBit | ReadyToSwitchOnBit;
    case State::SwitchedOn: return QuickStopBit | SwitchedOnBit | ReadyToSwitchOnBit;
    case State::OperationEnabled: return QuickStopBit | OperationEnabledBit | SwitchedOnBit | ReadyToSwitchOnBit;
    case State::QuickStopActive: return OperationEnabledBit | SwitchedOnBit | ReadyToSwitchOnBit;
    case State::FaultReactionActive: return FaultBit | OperationEnabledBit | SwitchedOnBit | ReadyToSwitchOnBit;
    case State::Fault: return FaultBit;
    }
    return 0;
}

Command decodeCommand(std::uint16_t controlword)
{
    using namespace control;
    if ((controlword & FaultResetBit) != 0)
        return Command::FaultReset;
    if ((controlword & EnableVoltageBit) == 0)
        return Command::DisableVoltage;
    if ((controlword & QuickStopBit) == 0)
        return Command::QuickStop;
    if ((controlword & SwitchOnBit) == 0)
        return Command::Shutdown;
    if ((controlword & EnableOperationBit) == 0)
        return Command::SwitchOn;
    return Command::EnableOperation;
}

StatusInfo decodeStatusword(std::uint16_t statusword)
{
    StatusInfo info;
    const unsigned low4f = statusword & 0x4Fu;
    const unsigned low6f = statusword & 0x6Fu;
    if (low4f == 0x00)
        info.state = State::NotReadyToSwitchOn;
    else if (low4f == 0x40)
        info.state = State::SwitchOnDisabled;
    else if (low6f == 0x21)
        info.state = State::ReadyToSwitchOn;
    else if (low6f == 0x23)
        info.state = State::SwitchedOn;
    else if (low6f == 0x27)
        info.state = State::OperationEnabled;
    else if (low6f == 0x07)
        info.state = State::QuickStopActive;
    else if (low4f == 0x0F)
        info.state = State::FaultReactionActive;
    else if (low4f == 0x08)
        info.state = State::Fault;
    else
        info.state = State::NotReadyToSwitchOn; // undefined bit pattern: treat as not ready
    info.voltageEnabled = (statusword & status::VoltageEnabledBit) != 0;
    info.warning = (statusword & status::WarningBit) != 0;
    info.remote = (statusword & status::RemoteBit) != 0;
    info.targetReached = (statusword & status::TargetReachedBit) != 0;
    info.internalLimit = (statusword & status::InternalLimitBit) != 0;
    info.setPointAcknowledge = (statusword & status::SetPointAcknowledgeBit) != 0;
    info.followingError = (statusword & status::FollowingErrorBit) != 0;
    info.homeFound = (statusword & status::HomeFoundBit) != 0;
    return info;
}

} // namespace deltapick::drives::ds402
