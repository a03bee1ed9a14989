// Codourey-style delta dynamics: static torques against virtual work of the potential energy, mass
// matrix against the kinetic energy of the lumped bodies, velocity terms against second differences
// of forward kinematics, and the inverse/forward dynamics round trip — for every platform model.
#include "tests/rig/independent_energy.h"

#include "core/rig/mechanism/delta_dynamics.h"

#include <QTest>

#include <Eigen/Eigenvalues>

#include <cstdint>
#include <random>
#include <span>

using namespace deltapick;
using kinematics::JointVector;
using kinematics::PlatformKind;
using kinematics::Pose;

Q_DECLARE_METATYPE(kinematics::Pose)
Q_DECLARE_METATYPE(kinematics::PlatformKind)

namespace {

/// Parameters with a payload and every term switched on, so no contribution can hide behind a zero.
rig::MechanismParams loadedParams()
{
    rig::MechanismParams p;
    p.payloadMass = 0.5;
    return p;
}

/// Poses relative to each model's home height.
struct PoseRow
{
    const char *name;
    double x, y, dz, phi;
};

constexpr PoseRow kPoses[] = {
    {"centre-ish", 0.05, 0.03, 0.0, 0.3},
    {"+x", 0.12, 0.0, 0.0, 0.0},
    {"-y high", 0.0, -0.12, 0.10, -0.4},
    {"-x+y low", -0.10, 0.08, -0.10, 0.6},
    {"corner", 0.13, 0.13, 0.05, 0.0},
    {"far -y turned", -0.05, -0.15, 0.0, 1.0},
};

/// The paper's rigid plate is parallel-singular on the whole z axis (tested separately) and badly
/// conditioned almost everywhere (|det Â| ~ 1e-4); these are poses where |det Â| > 0.05, near the
/// diagonals of the workspace, so the finite-difference references stay accurate.
constexpr PoseRow kPaperPoses[] = {
    {"diagonal low", 0.15, 0.15, -0.15, -0.5},
    {"diagonal", 0.15, 0.15, 0.0, 0.0},
    {"-x+y", -0.15, 0.15, -0.10, -0.25},
    {"+x-y", 0.15, -0.15, -0.10, 0.0},
    {"-x+y turned", -0.15, 0.15, -0.05, -0.5},
    {"far corner", 0.20, 0.20, -0.15, -0.25},
};

constexpr PlatformKind kKinds[] = {PlatformKind::ArticulatedPlate, PlatformKind::PaperRigid, PlatformKind::ThreeArmsRotary};

void addPoseRows()
{
    QTest::addColumn<PlatformKind>("kind");
    QTest::addColumn<Pose>("pose");
    for (PlatformKind kind : kKinds) {
        const kinematics::DeltaKinematics kin(kinematics::DeltaGeometry::defaultFor(kind));
        const double z0 = kin.homePose().z;
        const bool paper = kind == PlatformKind::PaperRigid;
        for (const PoseRow &r : paper ? std::span<const PoseRow>(kPaperPoses) : std::span<const PoseRow>(kPoses)) {
            QTest::addRow("%s %s", kinematics::platformKindName(kind), r.name)
                << kind << Pose{r.x, r.y, z0 + r.dz, r.phi};
        }
        if (kind != PlatformKind::PaperRigid)
            QTest::addRow("%s home", kinematics::platformKindName(kind)) << kind << kin.homePose();
    }
}

struct Fixture
{
    kinematics::DeltaKinematics kin;
    rig::DeltaDynamics dyn;
    rig::DynamicsConfiguration config;
};

/// IK → configure; fails the calling test if the pose is refused.
bool makeFixture(PlatformKind kind, const Pose &pose, std::optional<Fixture> &out)
{
    kinematics::DeltaKinematics kin(kinematics::DeltaGeometry::defaultFor(kind));
    const kinematics::IkResult ik = kin.inverse(pose);
    if (!ik.ok()) {
        qWarning("IK refused: %s", ik.message().c_str());
        return false;
    }
    rig::DeltaDynamics dyn(kin, loadedParams());
    const rig::DynamicsConfiguration c = dyn.configure(ik.joints, pose);
    if (!c.ok()) {
        qWarning("configuration refused: %s", rig::configurationStatusName(c.status));
        return false;
    }
    out.emplace(Fixture{kin, dyn, c});
    return true;
}

Eigen::Vector4d randomVector(std::mt19937_64 &rng, double scale)
{
    Eigen::Vector4d v;
    for (int i = 0; i < 4; ++i)
        v[i] = scale * (2.0 * double(rng() >> 11) * 0x1.0p-53 - 1.0);
    return v;
}

Eigen::Vector4d poseVector(const kinematics::FkResult &fk)
{
    return fk.pose.vector();
}

} // namespace

class TestDeltaDynamics : public QObject
{
    Q_OBJECT

private slots:
    void staticHoldingTorque_matchesVirtualWorkOfPotentialEnergy_data() { addPoseRows(); }
    void staticHoldingTorque_matchesVirtualWorkOfPotentialEnergy()
    {
        QFETCH(PlatformKind, kind);
        QFETCH(Pose, pose);
        std::optional<Fixture> f;
        QVERIFY(makeFixture(kind, pose, f));
        const JointVector q = f->config.q;
        const rig::JointTorque tau = f->dyn.staticHoldingTorque(f->config);

        // Virtual work: the holding torque balances gravity, τ_i = ∂V/∂q_i, by central differences of a
        // potential computed from FK and the raw masses.
        constexpr double h = 1e-6;
        for (int i = 0; i < 4; ++i) {
            JointVector qp = q, qm = q;
            qp[i] += h;
            qm[i] -= h;
            const auto vp = rig::testing::potentialEnergy(f->kin, f->dyn.params(), qp, pose);
            const auto vm = rig::testing::potentialEnergy(f->kin, f->dyn.params(), qm, pose);
            QVERIFY(vp && vm);
            const double expected = (*vp - *vm) / (2.0 * h);
            const double tolerance = 2e-5 + 1e-6 * std::abs(expected);
            if (std::abs(tau[i] - expected) > tolerance)
                QFAIL(qPrintable(QStringLiteral("joint %1: holding torque %2 N·m, virtual work %3 N·m")
                                     .arg(i + 1).arg(tau[i], 0, 'g', 10).arg(expected, 0, 'g', 10)));
        }
        // Gravity pulls the elbows down, so every arm needs a lifting (negative) torque.
        for (int i = 0; i < f->kin.motorArms(); ++i)
            QVERIFY2(tau[i] < 0.0 || kind == PlatformKind::PaperRigid, "an arm joint does not lift");
    }

    void paperRigidPlate_onTheZAxis_isReportedParallelSingular()
    {
        const kinematics::DeltaKinematics kin(kinematics::DeltaGeometry::defaultFor(PlatformKind::PaperRigid));
        const rig::DeltaDynamics dyn(kin);
        const kinematics::IkResult ik = kin.inverse(kin.homePose());
        QVERIFY(ik.ok());
        const rig::DynamicsConfiguration c = dyn.configure(ik.joints, kin.homePose());
        QCOMPARE(c.status, rig::ConfigurationStatus::ParallelSingular);
        QVERIFY(!dyn.staticHoldingTorque(ik.joints).has_value());
    }

    void massMatrix_isSymmetricPositiveDefinite_data() { addPoseRows(); }
    void massMatrix_isSymmetricPositiveDefinite()
    {
        QFETCH(PlatformKind, kind);
        QFETCH(Pose, pose);
        std::optional<Fixture> f;
        QVERIFY(makeFixture(kind, pose, f));
        const Eigen::Matrix4d M = f->dyn.massMatrix(f->config);
        QVERIFY((M - M.transpose()).cwiseAbs().maxCoeff() <= 1e-12 * M.cwiseAbs().maxCoeff());
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(M);
        // M = diag(own-axis inertias) + a positive semi-definite plate term: its smallest eigenvalue can
        // never be below the smallest own-axis inertia.
        const double minOwn = rig::testing::lumpedModel(f->kin, f->dyn.params()).jointInertia.minCoeff();
        QVERIFY2(eig.eigenvalues().minCoeff() >= minOwn * (1.0 - 1e-12),
                 qPrintable(QStringLiteral("min eigenvalue %1 < %2").arg(eig.eigenvalues().minCoeff()).arg(minOwn)));
    }

    void massMatrix_matchesKineticEnergyOfLumpedBodies_data() { addPoseRows(); }
    void massMatrix_matchesKineticEnergyOfLumpedBodies()
    {
        QFETCH(PlatformKind, kind);
        QFETCH(Pose, pose);
        std::optional<Fixture> f;
        QVERIFY(makeFixture(kind, pose, f));
        std::mt19937_64 rng(20240611);
        for (int trial = 0; trial < 5; ++trial) {
            const Eigen::Vector4d qd = randomVector(rng, 2.0);
            // Tool velocity by central differences of FK along q̇ (no Jacobian involved).
            constexpr double h = 1e-6;
            const auto fp = f->kin.forward(f->config.q + h * qd, pose);
            const auto fm = f->kin.forward(f->config.q - h * qd, pose);
            QVERIFY(fp.ok() && fm.ok());
            const Eigen::Vector4d xd = (poseVector(fp) - poseVector(fm)) / (2.0 * h);
            const auto m = rig::testing::lumpedModel(f->kin, f->dyn.params());
            double expected = 0.5 * m.travellingMass * xd.head<3>().squaredNorm()
                              + 0.5 * f->dyn.params().toolInertia * xd[3] * xd[3];
            for (int i = 0; i < 4; ++i)
                expected += 0.5 * m.jointInertia[i] * qd[i] * qd[i];
            const double actual = f->dyn.kineticEnergy(f->config, qd);
            QVERIFY2(std::abs(actual - expected) <= 1e-6 * std::abs(expected) + 1e-9,
                     qPrintable(QStringLiteral("½ q̇ᵀMq̇ = %1 J, bodies %2 J").arg(actual, 0, 'g', 12).arg(expected, 0, 'g', 12)));
        }
    }

    void toolAcceleration_matchesSecondDifferenceOfForwardKinematics_data() { addPoseRows(); }
    void toolAcceleration_matchesSecondDifferenceOfForwardKinematics()
    {
        QFETCH(PlatformKind, kind);
        QFETCH(Pose, pose);
        std::optional<Fixture> f;
        QVERIFY(makeFixture(kind, pose, f));
        std::mt19937_64 rng(77);
        for (int trial = 0; trial < 5; ++trial) {
            const Eigen::Vector4d qd = randomVector(rng, 1.5);
            const Eigen::Vector4d qdd = randomVector(rng, 20.0);
            // x(t) along q(t) = q + q̇ t + ½ q̈ t²; ẍ(0) by a second central difference.
            constexpr double h = 1e-5;
            auto at = [&](double t) { return f->kin.forward(f->config.q + qd * t + 0.5 * qdd * t * t, pose); };
            const auto fp = at(h), f0 = at(0.0), fm = at(-h);
            QVERIFY(fp.ok() && f0.ok() && fm.ok());
            const Eigen::Vector4d expected = (poseVector(fp) - 2.0 * poseVector(f0) + poseVector(fm)) / (h * h);
            const Eigen::Vector4d actual = f->dyn.toolAcceleration(f->config, qd, qdd);
            const double error = (actual - expected).norm();
            const double scale = expected.norm();
            // Truncation O(h²) plus round-off ε|x|/h² ≈ 1e-6: 1e-4 relative is a wide margin except on the
            // paper's plate, whose huge φ sensitivity makes the truncation term reach ~1e-5.
            QVERIFY2(error <= 1e-4 * scale + 1e-5,
                     qPrintable(QStringLiteral("ẍ error %1 of %2").arg(error).arg(scale)));
            // The velocity-product term matters here: without it the check must fail.
            const Eigen::Vector4d withoutBias = f->config.Jx * qdd;
            QVERIFY((withoutBias - expected).norm() > 10.0 * error);
        }
    }

    void inverseThenForwardDynamics_roundTrips_data() { addPoseRows(); }
    void inverseThenForwardDynamics_roundTrips()
    {
        QFETCH(PlatformKind, kind);
        QFETCH(Pose, pose);
        std::optional<Fixture> f;
        QVERIFY(makeFixture(kind, pose, f));
        std::mt19937_64 rng(4242);
        for (int trial = 0; trial < 10; ++trial) {
            const Eigen::Vector4d qd = randomVector(rng, 3.0);
            const Eigen::Vector4d qdd = randomVector(rng, 50.0);
            const rig::JointTorque tau = f->dyn.inverseDynamics(f->config, qd, qdd);
            QVERIFY(tau.allFinite());
            const rig::JointRateVector back = f->dyn.forwardDynamics(f->config, qd, tau);
            QVERIFY2((back - qdd).norm() <= 1e-8 * qdd.norm(),
                     qPrintable(QStringLiteral("q̈ %1 came back with error %2").arg(qdd.norm()).arg((back - qdd).norm())));
        }
    }

    void frictionTorque_opposesMotionAndSaturatesAtCoulomb()
    {
        const kinematics::DeltaKinematics kin;
        const rig::MechanismParams p;
        const rig::DeltaDynamics dyn(kin, p);
        const rig::JointTorque f = dyn.frictionTorque(Eigen::Vector4d(1.0, -1.0, 0.0, 0.5));
        QCOMPARE(f[2], 0.0);
        QVERIFY(std::abs(f[0] - (p.viscousFriction + p.coulombFriction)) < 1e-9);
        QVERIFY(std::abs(f[1] + (p.viscousFriction + p.coulombFriction)) < 1e-9);
        QVERIFY(f[3] > 0.0);
    }

    void motorTorqueFromJoint_dividesByRatioAndEfficiencyOnlyWhenMotorDrives()
    {
        const kinematics::DeltaKinematics kin;
        const rig::MechanismParams p;
        const rig::DeltaDynamics dyn(kin, p);
        const double N = p.drive.gearRatio, eta = p.drive.efficiency;
        const rig::JointTorque m = dyn.motorTorqueFromJoint(Eigen::Vector4d(10.0, 10.0, -10.0, 10.0),
                                                            Eigen::Vector4d(1.0, -1.0, 1.0, 0.0));
        QVERIFY(std::abs(m[0] - 10.0 / (N * eta)) < 1e-12); // motor drives
        QVERIFY(std::abs(m[1] - 10.0 * eta / N) < 1e-12);   // load drives
        QVERIFY(std::abs(m[2] + 10.0 * eta / N) < 1e-12);   // load drives
        QVERIFY(std::abs(m[3] - 10.0 / (N * eta)) < 1e-12); // standstill: holding, as if driving
        // And back: at speed, the joint receives N η τ_m while the motor drives.
        const rig::JointTorque j = dyn.jointTorqueFromMotor(Eigen::Vector4d(1.0, 1.0, 0.0, 0.0),
                                                            Eigen::Vector4d(1.0, -1.0, 0.0, 0.0));
        QVERIFY(std::abs(j[0] - N * eta) < 1e-9);
        QVERIFY(std::abs(j[1] - N / eta) < 1e-9);
    }

    void payloadMass_raisesHoldingTorqueByItsWeightThroughJx()
    {
        const kinematics::DeltaKinematics kin;
        rig::DeltaDynamics dyn(kin);
        const kinematics::IkResult ik = kin.inverse(kin.homePose());
        QVERIFY(ik.ok());
        const rig::DynamicsConfiguration c = dyn.configure(ik.joints, kin.homePose());
        const rig::JointTorque empty = dyn.staticHoldingTorque(c);
        dyn.setPayloadMass(2.0);
        const rig::JointTorque loaded = dyn.staticHoldingTorque(c);
        const Eigen::Vector4d expected = c.Jx.transpose() * Eigen::Vector4d(0.0, 0.0, 2.0 * 9.81, 0.0);
        QVERIFY((loaded - empty - expected).norm() < 1e-9);
        dyn.setPayloadMass(-1.0); // refused as negative: no payload
        QVERIFY((dyn.staticHoldingTorque(c) - empty).norm() < 1e-12);
    }

    void autonoxRl5Preset_reproducesThePublishedInertiaSplit()
    {
        // control-dynamics notes: gearbox alone 0.63 kg·m² vs 0.26 for arm + pin (RL5, N = 55).
        const rig::MechanismParams p = rig::MechanismParams::autonoxRl5();
        const kinematics::DeltaGeometry g = rig::autonoxRl5Geometry();
        QVERIFY(!kinematics::validate(g).has_value());
        QVERIFY(!rig::validate(p).has_value());
        QVERIFY(std::abs(55.0 * 55.0 * p.drive.gearboxInertia - 0.63) < 0.01);
        QVERIFY(std::abs(p.upperArmInertia + p.elbowMass * g.upperArm * g.upperArm - 0.26) < 0.005);
        const rig::DeltaDynamics dyn(kinematics::DeltaKinematics(g), p);
        QVERIFY(dyn.valid());
        QVERIFY(dyn.staticHoldingTorque(dyn.kinematics().inverse(dyn.kinematics().homePose()).joints).has_value());
    }

    void jointDriveFrom_takesTheMechanismsSubsetOfADriveModelTrain()
    {
        struct Motor { double rotorInertia = 1.8e-4, ratedTorque = 2.39, peakTorque = 7.1; };
        struct Gear { double ratio = 50.0, efficiency = 0.92, inertia = 0.6e-4; };
        struct Train { Motor motor; Gear gear; };
        const rig::JointDriveParams d = rig::jointDriveFrom(Train{});
        const rig::JointDriveParams expected = rig::JointDriveParams::kincoSme80sGeared();
        QCOMPARE(d.gearRatio, expected.gearRatio);
        QCOMPARE(d.efficiency, expected.efficiency);
        QCOMPARE(d.motorInertia, expected.motorInertia);
        QCOMPARE(d.gearboxInertia, expected.gearboxInertia);
        QCOMPARE(d.ratedTorque, expected.ratedTorque);
        QCOMPARE(d.peakTorque, expected.peakTorque);
    }

    void invalidParams_fallBackToDefaultsAndReportInvalid()
    {
        rig::MechanismParams p;
        p.forearmSplit = 1.5;
        const kinematics::DeltaKinematics kin;
        const rig::DeltaDynamics dyn(kin, p);
        QVERIFY(!dyn.valid());
        QCOMPARE(dyn.params().forearmSplit, rig::MechanismParams{}.forearmSplit);
        const auto error = rig::validate(p);
        QVERIFY(error.has_value());
        QCOMPARE(QString::fromStdString(error->field), QStringLiteral("mechanism.forearmSplit"));
    }
};

QTEST_APPLESS_MAIN(TestDeltaDynamics)
#include "test_delta_dynamics.moc"
