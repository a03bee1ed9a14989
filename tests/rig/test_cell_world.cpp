// The cell world: conveyor + parts + suction stepped together, reproducible for a seed, with counts.
#include "core/rig/cell/cell_world.h"

#include <QTest>

#include <cmath>
#include <cstring>

using namespace deltapick;
using rig::Vec3;

namespace {

constexpr double kDt = 1e-3;

/// A deterministic tool script: sweeps across the belt with the valve pulsing, so suction, release
/// over and off the belt all happen.
void scriptedStep(rig::CellWorld &w, int k)
{
    const double t = k * kDt;
    const Vec3 tool(0.15 * std::sin(0.7 * t), 0.25 * std::sin(0.31 * t), -0.78 + 0.02 * std::cos(3.0 * t));
    w.setValveOpen(std::fmod(t, 0.8) < 0.5);
    w.step(kDt, tool, 0.3 * std::sin(t));
}

/// Parts in a single lane through the tool's x-y position, one per second, belt at 3 V.
rig::CellParams laneParams()
{
    rig::CellParams p;
    p.spawner.mode = rig::SpawnMode::FixedInterval;
    p.spawner.rate = 1.0;
    p.spawner.lateralMin = p.spawner.lateralMax = 0.02;
    p.spawner.angleMin = p.spawner.angleMax = 0.0;
    p.classes = {rig::defaultPartClasses()[0]};
    return p;
}

} // namespace

class TestCellWorld : public QObject
{
    Q_OBJECT

private slots:
    void sameSeed_givesTheSameWorld_anotherSeedDoesNot()
    {
        auto run = [](std::uint64_t seed) {
            rig::CellParams p;
            p.spawner.rate = 2.0;
            p.spawner.seed = seed;
            rig::CellWorld w(p);
            w.setConveyorSetPoint(3.0);
            for (int k = 0; k < 20000; ++k)
                scriptedStep(w, k);
            return w;
        };
        const rig::CellWorld a = run(3), b = run(3), c = run(4);
        QVERIFY(a.counts().spawned > 30);
        QCOMPARE(a.counts().spawned, b.counts().spawned);
        QCOMPARE(a.counts().picked, b.counts().picked);
        QCOMPARE(a.counts().fallen, b.counts().fallen);
        QCOMPARE(a.parts().parts().size(), b.parts().parts().size());
        for (std::size_t i = 0; i < a.parts().parts().size(); ++i) {
            const auto &pa = a.parts().parts()[i], &pb = b.parts().parts()[i];
            QCOMPARE(pa.id, pb.id);
            QCOMPARE(pa.state, pb.state);
            QVERIFY(std::memcmp(pa.robotPose.position.data(), pb.robotPose.position.data(), 3 * sizeof(double)) == 0);
        }
        QCOMPARE(a.encoderCount(), b.encoderCount());
        bool differs = a.parts().parts().size() != c.parts().parts().size();
        for (std::size_t i = 0; !differs && i < a.parts().parts().size(); ++i)
            differs = a.parts().parts()[i].robotPose.position != c.parts().parts()[i].robotPose.position;
        QVERIFY(differs);
    }

    void pickOnTheFly_thenPlace_keepsTheCountsConsistent()
    {
        rig::CellWorld w(laneParams());
        w.setConveyorSetPoint(3.0); // 180 mm/s
        const auto &belt = w.conveyor().geometry();
        const double top = belt.origin.z() + w.parts().classes()[0].height;
        const Vec3 waitAt = belt.toRobot(Vec3(0.75, 0.02, 0.0)) + Vec3(0, 0, top - belt.origin.z());
        const Vec3 placeAt(0.0, 0.35, -0.70); // beside the belt
        int pickedCycles = 0;
        // Wait with the valve open at the part's top height in its lane: the cup seals as a part's
        // centre passes under it. Then carry it beside the belt and let go.
        for (int k = 0; k < 30000; ++k) {
            const bool carrying = w.suction().heldPart() != 0;
            if (!carrying) {
                w.setValveOpen(true);
                w.step(kDt, waitAt, 0.0);
                if (w.suction().heldPart() != 0) {
                    ++pickedCycles;
                    QVERIFY(std::abs(w.payloadMass() - w.parts().classes()[0].mass) < 1e-12);
                    // 300 ms to carry it over, then release.
                    for (int j = 0; j < 300; ++j)
                        w.step(kDt, placeAt, 0.0);
                    w.setValveOpen(false);
                }
            } else {
                w.step(kDt, placeAt, 0.0);
            }
        }
        const rig::PartCounts &c = w.counts();
        qInfo("%.1f s: spawned %llu, picked %llu, placed %llu, fallen %llu, on belt %zu",
              w.time(), static_cast<unsigned long long>(c.spawned), static_cast<unsigned long long>(c.picked),
              static_cast<unsigned long long>(c.placed), static_cast<unsigned long long>(c.fallen),
              w.parts().onBeltCount());
        QVERIFY(c.picked >= 20);
        QCOMPARE(std::uint64_t(pickedCycles), c.picked);
        const std::uint64_t held = w.suction().heldPart() != 0 ? 1 : 0;
        QCOMPARE(c.picked, c.placed + c.returnedToBelt + held);
        QCOMPARE(c.spawned, c.picked - c.returnedToBelt + w.parts().onBeltCount() + c.fallen);
        for (const rig::Part &p : w.parts().parts()) {
            if (p.state == rig::PartState::Placed)
                QVERIFY((p.robotPose.position.head<2>() - placeAt.head<2>()).norm() < 0.01);
        }
    }

    void nobodyPicking_everyPartFallsOffTheEnd()
    {
        rig::CellWorld w(laneParams());
        w.setConveyorSetPoint(5.0);
        for (int k = 0; k < 20000; ++k)
            w.step(kDt, Vec3(0.0, 0.0, -0.5), 0.0); // tool far above the belt
        const rig::PartCounts &c = w.counts();
        QVERIFY(c.fallen >= 14);
        QCOMPARE(c.picked, std::uint64_t(0));
        QCOMPARE(c.spawned, c.fallen + w.parts().onBeltCount());
    }

    void conveyorStall_freezesBeltPartsAndEncoderWhileCommanded()
    {
        rig::CellWorld w(laneParams());
        w.setConveyorSetPoint(3.0);
        for (int k = 0; k < 3000; ++k)
            w.step(kDt, Vec3(0.0, 0.0, -0.5), 0.0);
        QVERIFY(!w.parts().parts().empty());
        w.setConveyorStall(true);
        w.step(kDt, Vec3(0.0, 0.0, -0.5), 0.0);
        const auto count = w.encoderCount();
        const double x = w.parts().parts().front().beltPose.position.x();
        for (int k = 0; k < 1000; ++k)
            w.step(kDt, Vec3(0.0, 0.0, -0.5), 0.0);
        QCOMPARE(w.encoderCount(), count);
        QCOMPARE(w.parts().parts().front().beltPose.position.x(), x);
        QCOMPARE(w.conveyor().speed(), 0.0);
        QVERIFY(w.conveyor().commandedSpeed() > 0.1);
    }
};

QTEST_APPLESS_MAIN(TestCellWorld)
#include "test_cell_world.moc"
