// The virtual rig's world keeps the wall clock's time when its plant thread is held off for a while, as
// a busy PC (two cores under AddressSanitizer) does: the camera stamps its frames and the conveyor's
// encoder reports on the wall clock, so a world that falls behind is a belt that paused, and the cell's
// belt-synchronous picks land behind their parts (the one-hour ASan soak's "picks at no part").
#include "realtime_probe.h"

#include "core/rig/assembly/virtual_rig.h"

#include <QTest>

#include <atomic>
#include <chrono>
#include <thread>

using namespace deltapick;
using namespace std::chrono_literals;

class TestRigClock : public QObject
{
    Q_OBJECT

private slots:
    void plantHeldOff_catchesUp_andTheBeltDoesNotPause()
    {
        rig::VirtualRigConfig config;
        config.withCell = true;
        std::atomic<int> steps{0};
        // Inside the plant step (rig lock held): step 300 holds the thread for 120 ms.
        config.onStep = [&steps](double) {
            if (++steps == 300)
                std::this_thread::sleep_for(120ms);
        };
        rig::VirtualRig rig(config);
        std::string why;
        const auto t0 = std::chrono::steady_clock::now();
        QVERIFY2(rig.start(&why), why.c_str());
        QVERIFY(QTest::qWaitFor([&] { return steps.load() > 300; }, 5000));
        std::this_thread::sleep_for(300ms);
        double worldTime = 0.0;
        rig.withCell([&](rig::CellWorld &w) { worldTime = w.time(); });
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        qInfo("world %.3f s after %.3f s of wall time (start-up included); %llu overruns, %.3f s lost", worldTime, wall,
              static_cast<unsigned long long>(rig.overruns()), rig.lostTime());
        QCOMPARE(rig.overruns(), std::uint64_t(0));
        QCOMPARE(rig.lostTime(), 0.0);
        // The world ran no longer than the wall clock, and lost at most the scheduling slack (not the 120 ms).
        QVERIFY(worldTime <= wall + 0.002);
        QVERIFY2(worldTime > wall - 0.080, qPrintable(QStringLiteral("world %1 s, wall %2 s").arg(worldTime).arg(wall)));
        rig.stop();
    }

    void rigThreads_runUnderSchedFifo_whereAllowed_neverFreeRunning()
    {
        // The plant, the drives' buses and the IO board stand for hardware with processors of its own: no
        // load on the PC may hold them off (issue #9). A free-running rig never sleeps and stays at normal
        // priority.
        const bool allowed = test::realTimeAllowed(40);
        const auto runs = [](const rig::VirtualRigConfig &config, bool realTime) {
            rig::VirtualRig rig(config);
            std::string why;
            QVERIFY2(rig.start(&why), why.c_str());
            if (realTime) {
                QTRY_VERIFY(rig.realTime());
            } else {
                QTest::qWait(200);
                QVERIFY(!rig.realTime());
            }
            rig.stop();
        };
        rig::VirtualRigConfig config;
        config.withCell = false;
        QCOMPARE(config.realTimePriority, 40);
        runs(config, allowed);
        if (rig::VirtualRig::hasIoBoard()) {
            rig::VirtualRigConfig withBoard = config; // the board's simulator thread counts too
            withBoard.withCell = true;
            withBoard.withIoBoard = true;
            runs(withBoard, allowed);
        }
        config.freeRunning = true;
        runs(config, false);
    }
};

QTEST_GUILESS_MAIN(TestRigClock)
#include "test_rig_clock.moc"
