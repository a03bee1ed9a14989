#include "ui/cell_view/cell_commands.h"

namespace deltapick::ui {

using cell::CellState;

CellCommands CellCommands::forState(CellState state)
{
    CellCommands c;
    c.start = state == CellState::Stopped || state == CellState::Manual;
    c.pause = state == CellState::Running;
    c.resume = state == CellState::Paused;
    c.stop = state != CellState::Stopped && state != CellState::Stopping;
    c.recover = state == CellState::Fault || state == CellState::EStop;
    return c;
}

CellCommands CellCommands::unavailable() { return {}; }

} // namespace deltapick::ui
