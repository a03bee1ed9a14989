// The simulated mechanism: energy of an unpowered arm, determinism, joint stops, failure handling, and
// the holding-torque check behind the paper's first (direct drive, tripped) and second (1:50) versions.
#include "tests/rig/independent_energy.h"

#include "core/rig/mechanism/holding_torque.h"
#include "core/rig/mechanism/mechanism_sim.h"

#include <QTest>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <random>

#include <time.h>

using namespace deltapick;
using kinematics::JointVector;
using kinematics::PlatformKind;
using kinematics::Pose;

Q_DECLARE_METATYPE(kinematics::PlatformKind)
Q_DECLARE_METATYPE(kinematics::Pose)

namespace {

rig::MechanismParams frictionless()
{
    rig::MechanismParams p;
    p.viscousFriction = 0.0;
    p.coulombFriction = 0.0;
    return p;
}

/// Total energy computed independently of the simulator's dynamics: lumped bodies, kinematics
/// Jacobian, potential from FK, and the stop springs' stored energy.
double independentEnergy(const rig::MechanismSim &sim, const kinematics::DeltaKinematics &kin,
                         const rig::MechanismParams &p, const rig::MechanismSimConfig &cfg)
{
    const rig::MechanismState &s = sim.groundTruth();
    const auto v = rig::testing::potentialEnergy(kin, p, s.q, s.pose);
    double e = rig::testing::kineticEnergy(kin, p, s.q, s.pose, s.qd) + (v ? *v : qQNaN());
    const auto &g = kin.geometry();
    for (int i = 0; i < kin.motorArms(); ++i) {
        const auto ui = std::size_t(i);
        const double over = std::max({0.0, s.q[i] - g.jointMax[ui], g.jointMin[ui] - s.q[i]});
        e += 0.5 * cfg.stops.stiffness * over * over;
    }
    return e;
}

/// A start pose off the axis of symmetry, so the arms fall unevenly and every coupling term works.
Pose startPose(const kinematics::DeltaKinematics &kin)
{
    return Pose{0.06, -0.04, kin.homePose().z + 0.12, 0.2};
}

bool bitIdentical(const rig::MechanismState &a, const rig::MechanismState &b)
{
    return std::memcmp(a.q.data(), b.q.data(), sizeof(double) * 4) == 0
           && std::memcmp(a.qd.data(), b.qd.data(), sizeof(double) * 4) == 0
           && std::memcmp(a.qdd.data(), b.qdd.data(), sizeof(double) * 4) == 0
           && std::memcmp(&a.pose, &b.pose, sizeof(Pose)) == 0;
}

/// Holding controller of the current-limit check: PD on the joint angle, motor-side torque clamped to
/// the motor's continuous rating (what a drive's current limit / I²t allows indefinitely).
rig::JointTorque holdingCommand(const rig::MechanismSim &sim, const JointVector &target, double kp, double kd,
                                double limit)
{
    const rig::MechanismState &s = sim.groundTruth();
    rig::JointTorque tau = kp * (target - s.q) - kd * s.qd;
    return tau.cwiseMax(-limit).cwiseMin(limit);
}

double threadCpuSeconds()
{
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

} // namespace

class TestMechanismSim : public QObject
{
    Q_OBJECT

private slots:
    void unpoweredFrictionlessArm_conservesEnergyUntilItHitsAStop_data()
    {
        QTest::addColumn<PlatformKind>("kind");
        QTest::newRow("articulated-plate") << PlatformKind::ArticulatedPlate;
        QTest::newRow("three-arms-rotary") << PlatformKind::ThreeArmsRotary;
    }
    void unpoweredFrictionlessArm_conservesEnergyUntilItHitsAStop()
    {
        QFETCH(PlatformKind, kind);
        const kinematics::DeltaKinematics kin(kinematics::DeltaGeometry::defaultFor(kind));
        const rig::MechanismParams p = frictionless();
        const rig::MechanismSimConfig cfg;
        rig::MechanismSim sim(kin, p, cfg);
        QVERIFY(sim.resetToPose(startPose(kin)));
        const double e0 = independentEnergy(sim, kin, p, cfg);
        const double z0 = sim.groundTruth().pose.z;
        double worst = 0.0;
        int freeSteps = 0;
        for (int k = 0; k < 500 && !sim.groundTruth().onStop; ++k) {
            QVERIFY(sim.step());
            if (sim.groundTruth().onStop)
                break;
            worst = std::max(worst, std::abs(independentEnergy(sim, kin, p, cfg) - e0));
            ++freeSteps;
        }
        const double drop = z0 - sim.groundTruth().pose.z;
        qInfo("%s: %d free steps at 1 kHz, tool fell %.1f mm, kinetic energy gained %.2f J, |ΔE| max %.2e J",
              kinematics::platformKindName(kind), freeSteps, drop * 1e3, sim.groundTruth().kineticEnergy, worst);
        QVERIFY2(freeSteps >= 300, "the arm should fall freely for at least 0.3 s before reaching a stop");
        QVERIFY2(drop > 0.05, "an unpowered arm must fall");
        // Stated tolerance: 1e-6 J over the free flight (RK4 at 1 ms gives ~1e-10 J).
        QVERIFY2(worst < 1e-6, qPrintable(QStringLiteral("energy drifted by %1 J").arg(worst)));
    }

    void unpoweredArmWithFriction_neverGainsEnergy_evenOnItsStops()
    {
        const kinematics::DeltaKinematics kin;
        const rig::MechanismParams p; // default friction
        const rig::MechanismSimConfig cfg;
        rig::MechanismSim sim(kin, p, cfg);
        QVERIFY(sim.resetToPose(startPose(kin)));
        double previous = independentEnergy(sim, kin, p, cfg);
        const double e0 = previous;
        bool touched = false;
        for (int k = 0; k < 1000; ++k) {
            QVERIFY(sim.step());
            touched = touched || sim.groundTruth().onStop;
            const double e = independentEnergy(sim, kin, p, cfg);
            QVERIFY2(e <= previous + 1e-7,
                     qPrintable(QStringLiteral("energy rose by %1 J at t = %2 s").arg(e - previous).arg(sim.groundTruth().time)));
            previous = e;
        }
        QVERIFY2(touched, "the fall should reach a joint stop within 1 s");
        QVERIFY(previous < e0 - 1.0);
    }

    void sameInputs_giveBitIdenticalStates()
    {
        const kinematics::DeltaKinematics kin;
        auto run = [&](std::uint64_t seed, std::vector<rig::MechanismState> &trace) {
            rig::MechanismSim sim(kin);
            std::mt19937_64 rng(seed);
            for (int k = 0; k < 400; ++k) {
                rig::JointTorque tau;
                for (int i = 0; i < 4; ++i)
                    tau[i] = -0.15 + 0.1 * (double(rng() >> 11) * 0x1.0p-53 - 0.5); // about the holding torque
                sim.setMotorTorques(tau);
                sim.step();
                trace.push_back(sim.groundTruth());
            }
            return sim.fault();
        };
        std::vector<rig::MechanismState> a, b, c;
        QCOMPARE(run(7, a), rig::MechanismFault::None);
        QCOMPARE(run(7, b), rig::MechanismFault::None);
        run(8, c);
        for (std::size_t k = 0; k < a.size(); ++k)
            QVERIFY2(bitIdentical(a[k], b[k]), qPrintable(QStringLiteral("runs diverge at step %1").arg(k)));
        QVERIFY2(!bitIdentical(a.back(), c.back()), "a different torque sequence must give a different state");
    }

    void stepCost_isAtLeastTwentyTimesRealTimeAt1kHz()
    {
        const kinematics::DeltaKinematics kin;
        rig::MechanismSim sim(kin);
        sim.setMotorTorques(rig::JointTorque::Constant(-0.14));
        constexpr int steps = 500;
        // CPU time of this thread, so other work on a shared build host does not count against us.
        const double cpu0 = threadCpuSeconds();
        const auto t0 = std::chrono::steady_clock::now();
        for (int k = 0; k < steps; ++k)
            sim.step();
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double perStep = (threadCpuSeconds() - cpu0) / steps;
        const double factor = sim.stepSize() / perStep;
        qInfo("mechanism step (RK4, 4 FK + 5 dynamics evaluations): %.1f µs CPU, %.0f× real time at 1 kHz "
              "(wall clock: %.0f×)", perStep * 1e6, factor, sim.stepSize() * steps / wall);
        QCOMPARE(sim.fault(), rig::MechanismFault::None);
#if defined(NDEBUG)
        QVERIFY2(factor >= 20.0, "the mechanism must run at least 20× real time at 1 kHz in optimised builds");
#endif
    }

    void drivingHardIntoBothStops_staysFiniteAndRestsOnTheStop_data()
    {
        QTest::addColumn<double>("motorTorque");
        QTest::newRow("down, peak torque") << 7.1;
        QTest::newRow("up, peak torque") << -7.1;
    }
    void drivingHardIntoBothStops_staysFiniteAndRestsOnTheStop()
    {
        QFETCH(double, motorTorque);
        const kinematics::DeltaKinematics kin;
        rig::MechanismSim sim(kin);
        sim.setMotorTorques(rig::JointTorque::Constant(motorTorque));
        for (int k = 0; k < 800; ++k)
            sim.step();
        const rig::MechanismState &s = sim.groundTruth();
        QVERIFY(s.q.allFinite() && s.qd.allFinite() && s.pose.isFinite());
        QCOMPARE(sim.fault(), rig::MechanismFault::None);
        QVERIFY(s.onStop);
        const auto &g = kin.geometry();
        // At rest on the stop: penetration ≈ joint torque / k (peak torque × N η ≈ 330 N·m → ≈ 0.16 rad
        // at most against 2000 N·m/rad), velocity settled.
        for (int i = 0; i < 4; ++i) {
            const auto ui = std::size_t(i);
            const double over = motorTorque > 0 ? s.q[i] - g.jointMax[ui] : g.jointMin[ui] - s.q[i];
            QVERIFY2(over > 0.0 && over < 0.2, qPrintable(QStringLiteral("joint %1 penetration %2 rad").arg(i + 1).arg(over)));
            QVERIFY(std::abs(s.qd[i]) < 1e-2);
        }
    }

    void unassemblablePosition_freezesAtLastGoodStateWithFault()
    {
        // The paper's rigid plate hangs next to a parallel singularity: left alone it slides into a
        // joint position with no assembly. The simulator must stop there, finite, and say why.
        const kinematics::DeltaKinematics kin(kinematics::DeltaGeometry::defaultFor(PlatformKind::PaperRigid));
        rig::MechanismSim sim(kin, frictionless());
        QVERIFY(sim.resetToPose(startPose(kin)));
        int failed = 0;
        for (int k = 0; k < 300; ++k)
            failed += sim.step() ? 0 : 1;
        QVERIFY(failed > 0);
        QVERIFY(sim.fault() == rig::MechanismFault::NoAssembly || sim.fault() == rig::MechanismFault::Singular);
        const rig::MechanismState frozen = sim.groundTruth();
        QVERIFY(frozen.q.allFinite() && frozen.pose.isFinite());
        QVERIFY(frozen.qd.isZero(0.0));
        QVERIFY(!sim.step());
        QVERIFY(sim.groundTruth().q == frozen.q);
        QVERIFY(std::abs(sim.groundTruth().time - 0.301) < 1e-12); // time still advances
        qInfo("paper-rigid: %s", sim.faultMessage().c_str());
    }

    void jointSideHoldingTorque_keepsTheLoadedArmStill_andReportsItsMotorSide()
    {
        const kinematics::DeltaKinematics kin;
        rig::MechanismParams p;
        p.payloadMass = 1.0;
        rig::MechanismSim sim(kin, p);
        QVERIFY(sim.resetToPose(Pose{0.1, -0.05, kin.homePose().z, 0.4}));
        const JointVector q0 = sim.groundTruth().q;
        const rig::JointTorque hold = *sim.dynamics().staticHoldingTorque(q0);
        sim.setJointTorques(hold);
        for (int k = 0; k < 200; ++k)
            QVERIFY(sim.step());
        const double drift = (sim.groundTruth().q - q0).cwiseAbs().maxCoeff();
        QVERIFY2(drift < 1e-9, qPrintable(QStringLiteral("drifted %1 rad").arg(drift)));
        QVERIFY((sim.groundTruth().driveTorque - hold).norm() < 1e-12);
        const double N = p.drive.gearRatio, eta = p.drive.efficiency;
        QVERIFY((sim.groundTruth().motorTorque - hold / (N * eta)).norm() < 1e-9);
        // Without the holding torque the same arm falls.
        sim.setJointTorques(rig::JointTorque::Zero());
        for (int k = 0; k < 50; ++k)
            sim.step();
        QVERIFY(sim.groundTruth().pose.z < kin.homePose().z - 1e-3);
    }

    void droppingThePayload_makesTheSameTorqueLiftTheArm()
    {
        const kinematics::DeltaKinematics kin;
        rig::MechanismParams p = frictionless(); // 1 kg less is ≈ 0.9 N·m per joint: below Coulomb friction
        p.payloadMass = 1.0;
        rig::MechanismSim sim(kin, p);
        const double z0 = sim.groundTruth().pose.z;
        sim.setJointTorques(*sim.dynamics().staticHoldingTorque(sim.groundTruth().q));
        sim.setPayloadMass(0.0); // the part is released, the drives still push as if loaded
        for (int k = 0; k < 200; ++k)
            sim.step();
        // ≈ 9.8 N against the joint and plate inertia seen at the plate (≈ 25 kg): several mm in 0.2 s.
        qInfo("rose %.2f mm in 0.2 s", (sim.groundTruth().pose.z - z0) * 1e3);
        QVERIFY(sim.groundTruth().pose.z > z0 + 2e-3);
    }

    void nonFiniteTorqueCommand_isReplacedByZeroAndFlagged()
    {
        const kinematics::DeltaKinematics kin;
        rig::MechanismSim sim(kin);
        sim.setMotorTorque(2, qQNaN());
        QCOMPARE(sim.fault(), rig::MechanismFault::NonFiniteCommand);
        QCOMPARE(sim.groundTruth().motorTorque[2], 0.0);
        QVERIFY(sim.step());
        QVERIFY(sim.groundTruth().q.allFinite());
        sim.clearFault();
        QCOMPARE(sim.fault(), rig::MechanismFault::None);
    }

    void holdingTorque_gearedSme80sHoldsLoadedArm_bonmetDirectDriveCannot_data()
    {
        QTest::addColumn<Pose>("pose");
        const kinematics::DeltaKinematics kin;
        const double z0 = kin.homePose().z;
        QTest::newRow("workspace centre") << kin.homePose();
        QTest::newRow("pick over the belt, 150 mm out") << Pose{0.15, 0.0, z0, 0.0};
        QTest::newRow("100 mm up, diagonal, turned") << Pose{0.10, 0.10, z0 + 0.10, 0.3};
        QTest::newRow("-y, 50 mm down") << Pose{0.0, -0.12, z0 - 0.05, 0.0};
    }
    void holdingTorque_gearedSme80sHoldsLoadedArm_bonmetDirectDriveCannot()
    {
        QFETCH(Pose, pose);
        const kinematics::DeltaKinematics kin;
        const kinematics::IkResult ik = kin.inverse(pose);
        QVERIFY(ik.ok());
        rig::MechanismParams geared;
        geared.payloadMass = 1.0; // the benchmark's heavy payload
        rig::MechanismParams direct = geared;
        direct.drive = rig::JointDriveParams::bonmetDirect();
        const auto g = rig::holdingTorque(rig::DeltaDynamics(kin, geared), ik.joints, pose);
        const auto b = rig::holdingTorque(rig::DeltaDynamics(kin, direct), ik.joints, pose);
        QVERIFY(g.ok() && b.ok());
        qInfo("1 kg payload at (%.0f, %.0f, %.0f) mm: joint %.2f N·m on arm %d; geared SME80S motor side %.3f N·m "
              "(%.1f %% of 2.39 rated); Bonmet direct drive %.2f N·m (%.0f %% of 6 rated)",
              pose.x * 1e3, pose.y * 1e3, pose.z * 1e3, g.worstJoint, g.worstAxis + 1, g.worstMotor,
              100.0 * g.ratedUtilisation(), b.worstMotor, 100.0 * b.ratedUtilisation());
        QCOMPARE(g.worstJoint, b.worstJoint); // same mechanism, same load: only the drive train differs
        QVERIFY(g.holdsContinuously());
        QVERIFY(g.worstMotor < g.peakTorque);
        QVERIFY2(!b.holdsContinuously() && b.worstMotor > 6.0, "the Bonmet direct drive should not hold the loaded arm");
    }

    void currentLimitedHold_gearedKeepsThePose_directDriveSags()
    {
        const kinematics::DeltaKinematics kin;
        const Pose pick{0.15, 0.0, kin.homePose().z, 0.0};
        const kinematics::IkResult ik = kin.inverse(pick);
        QVERIFY(ik.ok());
        rig::MechanismParams geared;
        geared.payloadMass = 1.0;
        rig::MechanismParams direct = geared;
        direct.drive = rig::JointDriveParams::bonmetDirect();
        direct.coulombFriction = 0.05; // no gearbox: bearing friction only
        direct.viscousFriction = 0.01;

        // PD gains chosen per drive train for the same closed-loop stiffness at the joint
        // (≈ 7000 N·m/rad, ≈ 110 rad/s against the geared arm's inertia), torque limited to the rating.
        auto hold = [&](const rig::MechanismParams &p) {
            rig::MechanismSim sim(kin, p);
            if (sim.reset(ik.joints) != rig::ConfigurationStatus::Ok)
                return std::make_pair(qQNaN(), 0.0);
            const double transmission = p.drive.gearRatio * p.drive.efficiency;
            const double kp = 7000.0 / transmission, kd = 120.0 / transmission;
            constexpr int steps = 500; // 0.5 s
            double saturated = 0.0;
            for (int k = 0; k < steps; ++k) {
                const rig::JointTorque tau = holdingCommand(sim, ik.joints, kp, kd, p.drive.ratedTorque);
                saturated += (tau.cwiseAbs().array() >= p.drive.ratedTorque).any() ? 1.0 : 0.0;
                sim.setMotorTorques(tau);
                sim.step();
            }
            const double sag = pick.z - sim.groundTruth().pose.z;
            return std::make_pair(sag, saturated / steps);
        };
        const auto [gearedSag, gearedSaturated] = hold(geared);
        const auto [directSag, directSaturated] = hold(direct);
        qInfo("0.5 s hold at 150 mm out with 1 kg, torque limited to the rating: geared sags %.3f mm (saturated %.0f %% "
              "of the time), Bonmet direct drive sags %.1f mm (saturated %.0f %%)",
              gearedSag * 1e3, 100.0 * gearedSaturated, directSag * 1e3, 100.0 * directSaturated);
        QVERIFY(std::abs(gearedSag) < 0.5e-3);
        QCOMPARE(gearedSaturated, 0.0);
        QVERIFY(directSag > 0.010);
        QVERIFY(directSaturated > 0.9);
    }
};

QTEST_APPLESS_MAIN(TestMechanismSim)
#include "test_mechanism_sim.moc"
