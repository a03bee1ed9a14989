#pragma once
/// The DS402 power state machine of a simulated drive (CiA 402 part 2, figure "state machine").
///
///   switch-on disabled --0x06--> ready to switch on --0x07--> switched on --0x0F--> operation enabled
///   ready to switch on --0x0F--> operation enabled (transitions 3 + 4 in one write, as Kinco accepts)
///   operation enabled --0x07--> switched on, --0x06--> ready, --bit1=0--> switch-on disabled
///   operation enabled --0x0B (quick stop)--> quick stop active --ramp done--> switch-on disabled
///                                            (or stays, holding 0, with quickStopHolds; 0x0F resumes)
///   any state --alarm--> fault (the fault reaction is instantaneous: torque off)
///   fault --rising edge of bit 7--> switch-on disabled, if the drive allows the reset
///
/// Pure logic, no locking; the drive owns it under its mutex.

#include "core/drives/ds402.h"

#include <cstdint>

namespace deltapick::rig {

class Ds402StateMachine
{
public:
    /// Starts in switch-on disabled (power-up finished).
    Ds402StateMachine() = default;

    [[nodiscard]] drives::ds402::State state() const { return m_state; }
    /// True where the power stage is on: operation enabled and quick stop active.
    [[nodiscard]] bool torqueEnabled() const;

    /// Result of a controlword write.
    struct Transition
    {
        bool faultResetRequested = false; ///< bit 7 rose while in fault (the caller decides)
    };
    /// Applies a controlword. A fault-reset edge in Fault only requests the reset: call resetFault().
    Transition onControlword(std::uint16_t controlword);
    /// Fault → switch-on disabled.
    void resetFault();
    /// An alarm: → Fault.
    void fault() { m_state = drives::ds402::State::Fault; }
    /// The quick-stop ramp reached standstill: → switch-on disabled unless `hold`.
    void quickStopFinished(bool hold);
    /// Back to power-up state (switch-on disabled, no controlword history).
    void powerCycle();

private:
    drives::ds402::State m_state = drives::ds402::State::SwitchOnDisabled;
    std::uint16_t m_lastControlword = 0;
};

} // namespace deltapick::rig
