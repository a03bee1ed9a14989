// A finding users should know: the paper's printed IK, eqs. (8)-(11), violates its own constraint
// |C1 P1'| = L2 (eq. 7). The corrected closed form satisfies it to 1e-12 m.
#include "core/kinematics/delta_kinematics.h"
#include "core/kinematics/paper_equations.h"

#include <QTest>

#include <random>

using namespace deltapick::kinematics;
namespace paper = deltapick::kinematics::paper;

class TestPaperEquations : public QObject
{
    Q_OBJECT

private slots:
    void printedForm_violatesConstraintAtReferencePose()
    {
        // The test pose of kinematics.md: (0.05, 0.03, -0.60 m, 0.3 rad), R1 0.2, R2 0.05, L1 0.3, L2 0.7, β = 0.
        const paper::ArmOneInput in{0.05, 0.03, -0.60, 0.3, 0.2, 0.05, 0.3, 0.7, 0.0};
        const auto printed = paper::printedTheta1(in);
        QVERIFY(printed.has_value());
        const double printedResidual = paper::constraintResidual(in, *printed);
        qInfo("printed eq. (10): theta1 = %.4f rad, |C1P1'| - L2 = %.1f mm", *printed, printedResidual * 1e3);
        QVERIFY(std::abs(printedResidual) > 0.06);
        // Whatever sign is taken in (8) and for acos, the printed form misses L2 by at least 2.4 cm.
        const paper::PrintedCandidates all = paper::printedCandidates(in);
        QCOMPARE(all.count, 4);
        double best = 1.0;
        for (int i = 0; i < all.count; ++i)
            best = std::min(best, std::abs(paper::constraintResidual(in, all.theta[std::size_t(i)])));
        qInfo("best printed candidate misses L2 by %.1f mm", best * 1e3);
        QVERIFY(best > 0.024 && best < 0.025);

        const auto corrected = paper::correctedTheta1(in);
        QVERIFY(corrected.has_value());
        const double lo = std::min((*corrected)[0], (*corrected)[1]);
        const double hi = std::max((*corrected)[0], (*corrected)[1]);
        QVERIFY(std::abs(lo - -1.4775) < 1e-4); // the values kinematics.md derives by hand
        QVERIFY(std::abs(hi - 1.8151) < 1e-4);
        for (double t : *corrected)
            QVERIFY(std::abs(paper::constraintResidual(in, t)) <= 1e-12);
    }

    void printedForm_violatesConstraintAlmostEverywhere()
    {
        std::mt19937_64 rng(2019);
        std::uniform_real_distribution<double> xy(-0.15, 0.15), z(-0.8, -0.45), phi(-0.8, 0.8);
        int evaluated = 0, violated = 0;
        double worstCorrected = 0;
        for (int n = 0; n < 5000; ++n) {
            const paper::ArmOneInput in{xy(rng), xy(rng), z(rng), phi(rng), 0.2, 0.05, 0.3, 0.7, M_PI / 12};
            const auto corrected = paper::correctedTheta1(in);
            if (!corrected)
                continue;
            for (double t : *corrected)
                worstCorrected = std::max(worstCorrected, std::abs(paper::constraintResidual(in, t)));
            const paper::PrintedCandidates printed = paper::printedCandidates(in);
            ++evaluated;
            double best = 1.0;
            for (int i = 0; i < printed.count; ++i)
                best = std::min(best, std::abs(paper::constraintResidual(in, printed.theta[std::size_t(i)])));
            if (best > 1e-3)
                ++violated;
        }
        qInfo("every printed candidate off by > 1 mm (or none real) at %d of %d reachable poses", violated, evaluated);
        QVERIFY(evaluated > 4000);
        QVERIFY(violated > evaluated * 95 / 100);
        QVERIFY(worstCorrected <= 1e-12);
    }

    void correctedPaperForm_equalsDeltaPickSolverForArmOne()
    {
        DeltaGeometry g = DeltaGeometry::defaultFor(PlatformKind::PaperRigid);
        const DeltaKinematics kin(g);
        std::mt19937_64 rng(3);
        std::uniform_real_distribution<double> xy(-0.15, 0.15), z(-0.8, -0.45), phi(-0.5, 0.5);
        int compared = 0;
        for (int n = 0; n < 2000; ++n) {
            const Pose p{xy(rng), xy(rng), z(rng), phi(rng)};
            const IkResult r = kin.inverse(p);
            if (!r.ok())
                continue;
            const paper::ArmOneInput in{p.x, p.y, p.z, p.phi, g.baseRadius, g.platformRadius, g.upperArm, g.forearm,
                                        g.paperAttachmentOffset};
            const auto c = paper::correctedTheta1(in);
            QVERIFY(c.has_value());
            const double ours = paperFromJoint(r.joints[0]);
            const double d0 = std::abs(std::remainder(ours - (*c)[0], 2 * M_PI));
            const double d1 = std::abs(std::remainder(ours - (*c)[1], 2 * M_PI));
            QVERIFY2(std::min(d0, d1) < 1e-9, "DeltaPick's arm 1 differs from the corrected paper form");
            ++compared;
        }
        QVERIFY(compared > 1000);
    }
};

QTEST_APPLESS_MAIN(TestPaperEquations)
#include "test_paper_equations.moc"
