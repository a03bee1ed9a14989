#pragma once
/// Helpers shared by the cell tests that run a whole cell in real time.

#include "core/cell/cell_controller.h"

#include <QElapsedTimer>
#include <QTest>

namespace deltapick::celltest {

/// Spins the event loop until the cell is in `state` or `ms` have passed; whether it got there.
inline bool waitForState(cell::CellController *c, cell::CellState state, int ms)
{
    QElapsedTimer t;
    t.start();
    while (c->state() != state && t.elapsed() < ms)
        QTest::qWait(20);
    return c->state() == state;
}

} // namespace deltapick::celltest
