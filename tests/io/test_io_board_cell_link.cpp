// The whole loop on the virtual cell: SerialIoBoard → real firmware in simavr → its pins →
// IoBoardCellLink → the cell's conveyor and suction models → back onto the pins → firmware → driver.
// Set-point voltage drives the belt, the belt's encoder counts come back in the status frames, the
// relay opens the valve and a sealed part closes the vacuum switch (pick confirmation).

#include "io_sim_fixture.h"

#include "core/rig/cell/conveyor.h"
#include "core/rig/cell/parts.h"
#include "core/rig/cell/suction.h"
#include "core/rig/ioboard/io_board_cell_link.h"

#include <QtTest>

#include <functional>

using namespace deltapick;

class TestIoBoardCellLink : public QObject
{
    Q_OBJECT

private slots:
    void conveyorAndSuction_followTheDriver()
    {
        rig::ConveyorParams conveyorParams;
        rig::SimulatedIoBoardOptions options = iosim::boardOptions();
        options.outputFullScale = conveyorParams.setPointFullScale;
        iosim::Rig cell(options);
        QVERIFY(cell.up());

        rig::Conveyor conveyor(conveyorParams);
        rig::Suction suction;
        rig::PartClass box;
        box.name = "box";
        rig::PartWorld world(conveyor.geometry(), {box});
        rig::IoBoardCellLink link;
        rig::Vec3 tool(0.0, 0.0, -0.5); // well above the belt

        QElapsedTimer clock;
        clock.start();
        qint64 last = 0;
        // Steps the cell in (wall) real time, as the rig does, until `done` or `timeoutMs`.
        const auto runUntil = [&](const std::function<bool()> &done, int timeoutMs) {
            const qint64 end = clock.elapsed() + timeoutMs;
            while (clock.elapsed() < end) {
                const qint64 now = clock.elapsed();
                const double dt = static_cast<double>(now - last) / 1000.0;
                last = now;
                link.exchange(*cell.board, conveyor, suction);
                conveyor.step(dt);
                world.followBelt(conveyor.position());
                suction.step(dt, tool, 0.0, conveyor.position(), world);
                if (done())
                    return true;
                QTest::qWait(2);
            }
            return false;
        };
        const auto state = [&] { return iosim::describe(*cell.board, *cell.driver); };

        // Belt: 50 % → 2.5 V → 150 mm/s with the default speed controller.
        cell.driver->setConveyorSetpoint(0.5);
        QVERIFY2(runUntil([&] { return std::abs(conveyor.setPoint() - 2.5) < 0.01 && conveyor.speed() > 0.13; },
                          iosim::kEventTimeoutMs),
                 state().constData());
        runUntil([] { return false; }, 500); // ~3000 counts at speed
        cell.driver->setConveyorSetpoint(0.0);
        // The belt coasts to a stop (first-order lag, 0.15 s).
        QVERIFY2(runUntil([&] { return conveyor.setPoint() == 0.0 && std::abs(conveyor.speed()) < 1e-4; },
                          iosim::kEventTimeoutMs),
                 state().constData());
        // Freeze the belt model; every count it made must arrive, as edges, in the firmware's count.
        link.exchange(*cell.board, conveyor, suction);
        const std::int64_t counts = *conveyor.encoderCount();
        QVERIFY(counts > 2000);
        QTRY_COMPARE_WITH_TIMEOUT(static_cast<std::int64_t>(cell.driver->status().encoderCount), counts,
                                  iosim::kEventTimeoutMs);

        // Pick: a part under the cup, valve on, vacuum builds, the switch confirms it.
        const std::uint64_t id = world.spawn(0, 0.75, 0.0, 0.0, 0.0, conveyor.position());
        const rig::Part *part = world.find(id);
        QVERIFY(part);
        tool = part->robotPose.position + rig::Vec3(0.0, 0.0, box.height);
        cell.driver->setValve(true);
        QVERIFY2(runUntil([&] { return suction.valveOpen() && suction.heldPart() == id && cell.driver->status().vacuumPresent; },
                          iosim::kEventTimeoutMs),
                 state().constData());
        cell.driver->setValve(false);
        QVERIFY2(runUntil([&] { return !suction.valveOpen() && !cell.driver->status().vacuumPresent; },
                          iosim::kEventTimeoutMs),
                 state().constData());
    }
};

QTEST_GUILESS_MAIN(TestIoBoardCellLink)
#include "test_io_board_cell_link.moc"
