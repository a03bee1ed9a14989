#pragma once
/// Helpers shared by the cell tests that run a whole cell in real time.

#include "core/cell/cell_controller.h"
#include "core/headless/virtual_cell.h"

#include <QElapsedTimer>
#include <QString>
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

/// A virtual cell for tests about the robot: practically no parts, its calibration and fault recordings
/// kept in `directory` (a temporary one: nothing of the user's is read or written).
inline headless::VirtualCellOptions robotCellOptions(const QString &directory)
{
    headless::VirtualCellOptions o;
    o.partRate = 0.0001;
    o.calibrationDirectory = directory + QStringLiteral("/calibration");
    o.faultRecordingDirectory = directory + QStringLiteral("/fault-recordings");
    return o;
}

} // namespace deltapick::celltest
