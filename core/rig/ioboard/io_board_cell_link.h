#pragma once
/// Wires a SimulatedIoBoard's pins to the virtual cell's conveyor and suction models. Call
/// exchange() once per cell step, before stepping the models:
///   D6 PWM → set-point voltage          → Conveyor::setSetPoint
///   D7 relay                             → Suction::setValveOpen
///   Suction::vacuumSwitch()              → D8 (no switch fitted: the input stays open)
///   Conveyor encoder count increments    → quadrature edges on D2/D3 (no encoder: none)
/// Give the board the conveyor's set-point full scale (SimulatedIoBoardOptions::outputFullScale
/// = ConveyorParams::setPointFullScale), as the wiring of a real cell would.
/// Not thread-safe: one owner (the cell's stepping thread); the board itself may be shared.

#include <cstdint>
#include <optional>

namespace deltapick::rig {

class Conveyor;
class SimulatedIoBoard;
class Suction;

class IoBoardCellLink
{
public:
    void exchange(SimulatedIoBoard &board, Conveyor &conveyor, Suction &suction);
    /// Forget the encoder reference (after the conveyor model was reset).
    void resetEncoderReference() { m_lastEncoderCount.reset(); }

private:
    std::optional<std::int64_t> m_lastEncoderCount;
};

} // namespace deltapick::rig
