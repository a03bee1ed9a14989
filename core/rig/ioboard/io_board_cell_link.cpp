#include "core/rig/ioboard/io_board_cell_link.h"

#include "core/rig/cell/conveyor.h"
#include "core/rig/cell/suction.h"
#include "core/rig/ioboard/simulated_io_board.h"

namespace deltapick::rig {

void IoBoardCellLink::exchange(SimulatedIoBoard &board, Conveyor &conveyor, Suction &suction)
{
    conveyor.setSetPoint(board.conveyorSetpointVolts());
    suction.setValveOpen(board.valveRelay());
    board.setVacuumSwitch(suction.vacuumSwitch().value_or(false));
    if (const auto count = conveyor.encoderCount()) {
        if (m_lastEncoderCount)
            board.addEncoderCounts(*count - *m_lastEncoderCount);
        m_lastEncoderCount = count;
    }
}

} // namespace deltapick::rig
