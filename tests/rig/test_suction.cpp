// Suction cup: vacuum build-up and decay, the pick rule and its tolerances, held parts following the
// tool, release onto the belt or off it, vacuum switch, payload.
#include "core/rig/cell/suction.h"

#include <QTest>

#include <cmath>

using namespace deltapick;
using rig::Vec3;

Q_DECLARE_METATYPE(rig::Vec3)
Q_DECLARE_METATYPE(rig::PartState)

namespace {

constexpr double kDt = 1e-3;

/// A standing belt with one part (class 0: 40 × 60 × 20 mm, 50 g) and a suction cup.
struct Bench
{
    explicit Bench(const rig::SuctionParams &params = {})
        : world(rig::BeltGeometry{}, rig::defaultPartClasses())
        , suction(params)
    {
        id = world.spawn(0, 0.75, 0.02, 0.4, 0.0, 0.0);
    }
    const rig::Part &part() const { return *world.find(id); }
    /// Centre of the part's top face, robot frame.
    Vec3 top() const { return part().robotPose.position + Vec3(0, 0, world.classOf(part()).height); }
    void hold(const Vec3 &tool, double phi, double seconds)
    {
        for (int k = 0; k < int(std::lround(seconds / kDt)); ++k)
            suction.step(kDt, tool, phi, 0.0, world);
    }
    rig::PartWorld world;
    rig::Suction suction;
    std::uint64_t id = 0;
};

/// The standard pick: valve open 40 ms before touchdown 20 mm above, touch at `offset` from the top
/// centre for 60 ms, lift 50 mm. Returns whether the part is held at the end.
bool pick(Bench &b, const Vec3 &offset)
{
    const Vec3 target = b.top() + offset;
    b.suction.setValveOpen(true);
    b.hold(target + Vec3(0, 0, 0.020), 0.0, 0.040);
    b.hold(target, 0.0, 0.060);
    b.hold(target + Vec3(0, 0, 0.050), 0.0, 0.020);
    return b.suction.heldPart() == b.id;
}

} // namespace

class TestSuction : public QObject
{
    Q_OBJECT

private slots:
    void sealedVacuum_reaches90PercentAtTheBuildTime_andDecaysAtTheDecayTime_data()
    {
        QTest::addColumn<double>("buildTime");
        QTest::addColumn<double>("decayTime");
        QTest::newRow("30 ms / 20 ms") << 0.030 << 0.020;
        QTest::newRow("90 ms / 50 ms") << 0.090 << 0.050;
    }
    void sealedVacuum_reaches90PercentAtTheBuildTime_andDecaysAtTheDecayTime()
    {
        QFETCH(double, buildTime);
        QFETCH(double, decayTime);
        rig::SuctionParams p;
        p.buildTime = buildTime;
        p.decayTime = decayTime;
        p.holdThreshold = 1.01; // never attach: keep the cup sealed on the part, so only v changes
        Bench b(p);
        b.suction.setValveOpen(true);
        b.hold(b.top(), 0.0, buildTime - 0.005);
        QVERIFY(b.suction.vacuum() < 0.9);
        b.hold(b.top(), 0.0, 0.005);
        QVERIFY2(std::abs(b.suction.vacuum() - 0.9) < 1e-9, qPrintable(QString::number(b.suction.vacuum())));
        b.hold(b.top(), 0.0, 10 * buildTime);
        QVERIFY(b.suction.vacuum() > 0.999);
        const double full = b.suction.vacuum();
        b.suction.setValveOpen(false);
        b.hold(b.top(), 0.0, decayTime);
        QVERIFY(std::abs(b.suction.vacuum() - 0.1 * full) < 1e-9);
    }

    void openCup_staysAtTheOpenFlowLevel_soTheSwitchSaysNoPart()
    {
        Bench b;
        b.suction.setValveOpen(true);
        b.hold(b.top() + Vec3(0, 0, 0.05), 0.0, 0.5);
        QVERIFY(std::abs(b.suction.vacuum() - b.suction.params().openFlowLevel) < 1e-6);
        QCOMPARE(b.suction.vacuumSwitch(), std::optional<bool>(false));
        QCOMPARE(b.suction.heldPart(), std::uint64_t(0));
    }

    void pick_succeedsOnlyWithinTolerance_data()
    {
        QTest::addColumn<Vec3>("offset");
        QTest::addColumn<bool>("picked");
        QTest::newRow("on the centre") << Vec3(0, 0, 0) << true;
        QTest::newRow("4 mm off in x") << Vec3(0.004, 0, 0) << true;
        QTest::newRow("3 + 3 mm diagonal (4.2 mm)") << Vec3(0.003, 0.003, 0) << true;
        QTest::newRow("6 mm off in y") << Vec3(0, 0.006, 0) << false;
        QTest::newRow("4 + 4 mm diagonal (5.7 mm)") << Vec3(0.004, -0.004, 0) << false;
        QTest::newRow("2.5 mm above the top") << Vec3(0, 0, 0.0025) << true;
        QTest::newRow("2 mm pressed in") << Vec3(0, 0, -0.002) << true;
        QTest::newRow("4 mm above the top") << Vec3(0, 0, 0.004) << false;
    }
    void pick_succeedsOnlyWithinTolerance()
    {
        QFETCH(Vec3, offset);
        QFETCH(bool, picked);
        Bench b;
        QCOMPARE(pick(b, offset), picked);
        QCOMPARE(b.part().state, picked ? rig::PartState::Held : rig::PartState::OnBelt);
        QCOMPARE(b.world.counts().picked, std::uint64_t(picked ? 1 : 0));
        QCOMPARE(b.suction.vacuumSwitch(), std::optional<bool>(picked));
    }

    void lostAirSupply_buildsNoVacuumAndPicksNothing()
    {
        Bench b;
        b.suction.setSupplyLost(true);
        QVERIFY(!pick(b, Vec3(0, 0, 0)));
        QCOMPARE(b.suction.vacuum(), 0.0);
        QCOMPARE(b.suction.vacuumSwitch(), std::optional<bool>(false));
        b.suction.setSupplyLost(false);
        QVERIFY(pick(b, Vec3(0, 0, 0)));
    }

    void noPick_withoutVacuum_orWithATouchTooShortForItToBuild()
    {
        Bench closed;
        closed.hold(closed.top(), 0.0, 0.3); // valve never opened
        QCOMPARE(closed.suction.heldPart(), std::uint64_t(0));
        QCOMPARE(closed.suction.vacuum(), 0.0);

        Bench brief;
        brief.suction.setValveOpen(true); // opened only at touchdown, gone after 5 ms
        brief.hold(brief.top(), 0.0, 0.005);
        brief.hold(brief.top() + Vec3(0, 0, 0.05), 0.0, 0.1);
        QCOMPARE(brief.suction.heldPart(), std::uint64_t(0));
        QCOMPARE(brief.part().state, rig::PartState::OnBelt);
    }

    void heldPart_followsTheToolKeepingItsOffsetAndRotation()
    {
        Bench b;
        const Vec3 offset(0.003, 0.0, 0.0);
        QVERIFY(pick(b, offset));
        const rig::PartPose before = b.part().robotPose;
        // Tool at the pick was top_centre + offset; the part's centre sits −offset from the tool, and
        // its base one part height below.
        const Vec3 toolNow(0.2, -0.1, -0.65);
        const double phi = 0.7;
        b.hold(toolNow, phi, 0.010);
        const rig::PartPose after = b.part().robotPose;
        const double c = std::cos(phi), s = std::sin(phi);
        const Vec3 rel(-offset.x(), -offset.y(), -0.020);
        const Vec3 expected = toolNow + Vec3(c * rel.x() - s * rel.y(), s * rel.x() + c * rel.y(), rel.z());
        QVERIFY2((after.position - expected).norm() < 1e-12,
                 qPrintable(QStringLiteral("part at %1 %2 %3").arg(after.position.x()).arg(after.position.y()).arg(after.position.z())));
        QVERIFY(std::abs(after.angle - (before.angle + phi)) < 1e-12);
        QCOMPARE(b.suction.payloadMass(b.world), b.world.classOf(b.part()).mass);
    }

    void closingTheValve_releasesThePart_ontoTheBeltOrPlacedOffIt_data()
    {
        QTest::addColumn<Vec3>("releaseAt");
        QTest::addColumn<rig::PartState>("state");
        QTest::newRow("over the belt") << Vec3(0.10, 0.05, -0.70) << rig::PartState::OnBelt;
        QTest::newRow("beside the belt") << Vec3(0.10, 0.40, -0.70) << rig::PartState::Placed;
    }
    void closingTheValve_releasesThePart_ontoTheBeltOrPlacedOffIt()
    {
        QFETCH(Vec3, releaseAt);
        QFETCH(rig::PartState, state);
        Bench b;
        QVERIFY(pick(b, Vec3::Zero()));
        b.hold(releaseAt, 0.0, 0.05);
        b.suction.setValveOpen(false);
        int steps = 0;
        while (b.suction.heldPart() != 0 && steps < 100) {
            b.hold(releaseAt, 0.0, kDt);
            ++steps;
        }
        qInfo("released %d ms after the valve closed", steps);
        QVERIFY(steps > 0 && steps < 20);
        QCOMPARE(b.part().state, state);
        QCOMPARE(b.suction.payloadMass(b.world), 0.0);
        if (state == rig::PartState::OnBelt) {
            // Dropped onto the belt surface under the release point.
            QVERIFY(std::abs(b.part().robotPose.position.z() - b.world.belt().origin.z()) < 1e-12);
            QVERIFY((b.part().robotPose.position.head<2>() - releaseAt.head<2>()).norm() < 1e-12);
            QCOMPARE(b.world.counts().returnedToBelt, std::uint64_t(1));
        } else {
            QVERIFY((b.part().robotPose.position - (releaseAt - Vec3(0, 0, 0.020))).norm() < 1e-12);
            QCOMPARE(b.world.counts().placed, std::uint64_t(1));
        }
        QCOMPARE(b.suction.vacuumSwitch(), std::optional<bool>(false));
    }

    void placedPart_isNotSuckedUpAgain_whenTheValveOpensWhereItWasReleased()
    {
        // The next drop at the same place: a part released beside the belt is in its bin, out of the
        // cup's reach. (It stayed contactable, so a valve opened at the drop point picked it up again and
        // the rig's ground truth counted it placed twice, or placed and then fallen: placed + fallen
        // exceeded spawned in the ASan soak.)
        Bench b;
        QVERIFY(pick(b, Vec3::Zero()));
        const Vec3 dropAt(0.10, 0.40, -0.70);
        b.hold(dropAt, 0.0, 0.05);
        b.suction.setValveOpen(false);
        b.hold(dropAt, 0.0, 0.05);
        QCOMPARE(b.part().state, rig::PartState::Placed);
        b.suction.setValveOpen(true);
        b.hold(dropAt, 0.0, 0.10);
        QCOMPARE(b.suction.heldPart(), std::uint64_t(0));
        QCOMPARE(b.part().state, rig::PartState::Placed);
        QCOMPARE(b.world.counts().picked, std::uint64_t(1));
        QVERIFY(!b.world.attach(b.id, dropAt, 0.0));
        QCOMPARE(b.suction.vacuumSwitch(), std::optional<bool>(false)); // an open cup: no part
    }

    void vacuumSwitch_hasHysteresis_andIsAbsentWhenNotFitted()
    {
        rig::SuctionParams p;
        p.holdThreshold = 1.01; // keep sealed without attaching
        p.decayTime = 0.2;      // slow enough that 1 ms steps land inside the hysteresis band
        Bench b(p);
        b.suction.setValveOpen(true);
        for (int k = 0; k < 1000 && b.suction.vacuumSwitch() != std::optional<bool>(true); ++k)
            b.hold(b.top(), 0.0, kDt);
        QVERIFY(b.suction.vacuum() >= p.switchThreshold);
        b.hold(b.top(), 0.0, 0.2);
        b.suction.setValveOpen(false);
        while (b.suction.vacuum() >= p.switchThreshold - 0.5 * p.switchHysteresis)
            b.hold(b.top(), 0.0, kDt);
        QCOMPARE(b.suction.vacuumSwitch(), std::optional<bool>(true)); // below threshold, inside the band
        while (b.suction.vacuum() >= p.switchThreshold - p.switchHysteresis)
            b.hold(b.top(), 0.0, kDt);
        b.hold(b.top(), 0.0, kDt);
        QCOMPARE(b.suction.vacuumSwitch(), std::optional<bool>(false));

        rig::SuctionParams none;
        none.switchFitted = false;
        Bench n(none);
        QVERIFY(!n.suction.vacuumSwitch().has_value());
    }
};

QTEST_APPLESS_MAIN(TestSuction)
#include "test_suction.moc"
