#include "core/rig/drive/ds402_state_machine.h"

namespace deltapick::rig {

using drives::ds402::Command;
using drives::ds402::State;

bool Ds402StateMachine::torqueEnabled() const
{
    return m_state == State::OperationEnabled || m_state == State::QuickStopActive;
}

Ds402StateMachine::Transition Ds402StateMachine::onControlword(std::uint16_t controlword)
{
    namespace control = drives::ds402::control;
    Transition result;
    const bool resetEdge = (controlword & control::FaultResetBit) != 0
                        && (m_lastControlword & control::FaultResetBit) == 0;
    m_lastControlword = controlword;
    const Command command = drives::ds402::decodeCommand(controlword);

    switch (m_state) {
    case State::Fault:
    case State::FaultReactionActive:
        result.faultResetRequested = resetEdge;
        break;
    case State::NotReadyToSwitchOn:
        break;
    case State::SwitchOnDisabled:
        if (command == Command::Shutdown)
            m_state = State::ReadyToSwitchOn;
        break;
    case State::ReadyToSwitchOn:
        if (command == Command::SwitchOn)
            m_state = State::SwitchedOn;
        else if (command == Command::EnableOperation)
            m_state = State::OperationEnabled;
        else if (command == Command::DisableVoltage || command == Command::QuickStop)
            m_state = State::SwitchOnDisabled;
        break;
    case State::SwitchedOn:
        if (command == Command::EnableOperation)
            m_state = State::OperationEnabled;
        else if (command == Command::Shutdown)
            m_state = State::ReadyToSwitchOn;
        else if (command == Command::DisableVoltage || command == Command::QuickStop)
            m_state = State::SwitchOnDisabled;
        break;
    case State::OperationEnabled:
        if (command == Command::SwitchOn)
            m_state = State::SwitchedOn;
        else if (command == Command::Shutdown)
            m_state = State::ReadyToSwitchOn;
        else if (command == Command::DisableVoltage)
            m_state = State::SwitchOnDisabled;
        else if (command == Command::QuickStop)
            m_state = State::QuickStopActive;
        break;
    case State::QuickStopActive:
        if (command == Command::EnableOperation)
            m_state = State::OperationEnabled;
        else if (command == Command::DisableVoltage)
            m_state = State::SwitchOnDisabled;
        break;
    }
    return result;
}

void Ds402StateMachine::resetFault()
{
    if (m_state == State::Fault || m_state == State::FaultReactionActive)
        m_state = State::SwitchOnDisabled;
}

void Ds402StateMachine::quickStopFinished(bool hold)
{
    if (m_state == State::QuickStopActive && !hold)
        m_state = State::SwitchOnDisabled;
}

void Ds402StateMachine::powerCycle()
{
    m_state = State::SwitchOnDisabled;
    m_lastControlword = 0;
}

} // namespace deltapick::rig
