// The per-arm closed form: both branches satisfy the constraint, match the atan2/acos form of
// kinematics.md, follow the previous solution, and report unreachable points with a margin, never NaN.
#include "core/kinematics/arm_solver.h"

#include <QTest>

#include <cmath>
#include <random>

using namespace deltapick::kinematics;

class TestArmSolver : public QObject
{
    Q_OBJECT

private:
    ArmFrame frame(double azimuth) const
    {
        ArmFrame f;
        f.radial = Vec3(std::cos(azimuth), std::sin(azimuth), 0);
        f.tangential = Vec3::UnitZ().cross(f.radial);
        f.axisPoint = 0.2 * f.radial;
        return f;
    }
    static constexpr double L1 = 0.3, L2 = 0.7;

private slots:
    void bothBranches_satisfyConstraintAndMatchReferenceForm()
    {
        std::mt19937_64 rng(7);
        std::uniform_real_distribution<double> xy(-0.4, 0.4), z(-0.95, -0.2), az(-3.14, 3.14);
        int solved = 0;
        for (int n = 0; n < 20000; ++n) {
            const ArmFrame f = frame(az(rng));
            const Vec3 B(xy(rng), xy(rng), z(rng));
            for (bool out : {true, false}) {
                const ArmSolution s = solveArm(f, L1, L2, B, std::nan(""), out);
                const Vec3 d = B - f.axisPoint;
                const double u = d.dot(f.radial), w = d.z();
                const double K = (d.squaredNorm() + L1 * L1 - L2 * L2) / (2 * L1);
                const bool reachable = K * K <= u * u + w * w;
                QCOMPARE(s.reachable, reachable);
                if (!reachable) {
                    QVERIFY(s.margin < 0.0);
                    continue;
                }
                ++solved;
                const double ref = -std::atan2(w, u) + (out ? -1 : 1) * std::acos(K / std::hypot(u, w));
                QVERIFY2(std::abs(std::remainder(s.theta - ref, 2 * M_PI)) < 1e-9, "branch differs from atan2/acos form");
                QVERIFY(s.theta > -M_PI && s.theta <= M_PI);
                const double residual = (B - elbowPosition(f, L1, s.theta)).norm() - L2;
                QVERIFY2(std::abs(residual) <= 1e-12, qPrintable(QString::number(residual)));
            }
        }
        QVERIFY(solved > 10000);
    }

    void elbowOut_putsElbowFurtherFromAxis()
    {
        const ArmFrame f = frame(0.0);
        const Vec3 B(0.05, 0.0, -0.6);
        const ArmSolution out = solveArm(f, L1, L2, B, std::nan(""), true);
        const ArmSolution in = solveArm(f, L1, L2, B, std::nan(""), false);
        QVERIFY(out.reachable && in.reachable);
        QVERIFY(elbowPosition(f, L1, out.theta).x() > elbowPosition(f, L1, in.theta).x());
    }

    void previousSolution_selectsNearestBranch()
    {
        const ArmFrame f = frame(0.0);
        const Vec3 B(0.05, 0.0, -0.6);
        const ArmSolution out = solveArm(f, L1, L2, B, std::nan(""), true);
        const ArmSolution in = solveArm(f, L1, L2, B, std::nan(""), false);
        QCOMPARE(solveArm(f, L1, L2, B, in.theta + 0.01, true).theta, in.theta);
        QCOMPARE(solveArm(f, L1, L2, B, out.theta - 0.01, false).theta, out.theta);
        // Continuity across the ±π seam: the result stays near the previous angle, not wrapped.
        const ArmSolution nearWrapped = solveArm(f, L1, L2, B, out.theta + 2 * M_PI, true);
        QVERIFY(std::abs(nearWrapped.theta - (out.theta + 2 * M_PI)) < 1e-12);
    }

    void unreachablePoint_reportsMarginInMetres()
    {
        const ArmFrame f = frame(0.0);
        // Straight below the motor axis, 20 mm beyond full stretch: the margin is about -20 mm.
        const double stretch = std::sqrt((L1 + L2) * (L1 + L2));
        const Vec3 B = f.axisPoint + Vec3(0, 0, -(stretch + 0.02));
        const ArmSolution s = solveArm(f, L1, L2, B, std::nan(""), true);
        QVERIFY(!s.reachable);
        QVERIFY(std::abs(s.margin + 0.02) < 1e-9);
        QVERIFY(std::isfinite(s.theta));
    }

    void nanPoint_isUnreachableNotNan()
    {
        const ArmSolution s = solveArm(frame(0.0), L1, L2, Vec3(std::nan(""), 0, -0.5), std::nan(""), true);
        QVERIFY(!s.reachable);
        QVERIFY(std::isfinite(s.theta));
    }
};

QTEST_APPLESS_MAIN(TestArmSolver)
#include "test_arm_solver.moc"
