// The workspace envelope is conservative (every pose inside it is usable), contains the home pose,
// and the ISO 9283 test cube and its five poses lie inside it.
#include "core/kinematics/workspace.h"

#include <QTest>

#include <random>

using namespace deltapick::kinematics;

class TestWorkspace : public QObject
{
    Q_OBJECT

private slots:
    void envelope_isConservative()
    {
        const DeltaKinematics kin;
        const WorkspaceSpec spec;
        const WorkspaceEnvelope env = WorkspaceEnvelope::compute(kin, spec);
        QVERIFY(!env.empty());
        QVERIFY(env.contains(kin.homePose()));
        qInfo("envelope: z from %.3f to %.3f m, widest radius %.3f m", env.zTop(), env.zBottom(),
              *std::max_element(env.radii().begin(), env.radii().end()));
        QVERIFY(*std::max_element(env.radii().begin(), env.radii().end()) > 0.2);

        std::mt19937_64 rng(5);
        std::uniform_real_distribution<double> xy(-0.6, 0.6), z(env.zBottom(), env.zTop()), phi(-1.5, 1.5);
        int inside = 0;
        for (int n = 0; n < 20000; ++n) {
            const Pose p{xy(rng), xy(rng), z(rng), phi(rng)};
            if (!env.contains(p))
                continue;
            ++inside;
            // Conservative up to the sampling step: inside the envelope every pose solves.
            QVERIFY2(kin.inverseChecked(p).ok(), qPrintable(QString::fromStdString(kin.inverseChecked(p).message())));
        }
        QVERIFY(inside > 1000);
        QVERIFY(!env.contains(Pose{0, 0, env.zBottom() - 0.05, 0}));
        QVERIFY(!env.contains(Pose{0, 0, std::nan(""), 0}));
        QVERIFY(env.margin(Pose{0.9, 0, kin.homePose().z, 0}) < 0.0);
    }

    void isoCube_fitsInsideEnvelope()
    {
        const DeltaKinematics kin;
        const WorkspaceEnvelope env = WorkspaceEnvelope::compute(kin);
        const TestCube cube = largestTestCube(env);
        qInfo("ISO 9283 cube: side %.3f m centred at z = %.3f m", cube.side, cube.centreZ);
        QVERIFY(cube.side > 0.15);
        const double h = cube.side / 2;
        for (double sx : {-1.0, 1.0})
            for (double sy : {-1.0, 1.0})
                for (double sz : {-1.0, 1.0})
                    QVERIFY(env.contains(Pose{sx * h * 0.999, sy * h * 0.999, cube.centreZ + sz * h * 0.999, 0}));
        const auto poses = cube.isoPoses();
        QCOMPARE(poses.size(), std::size_t(5));
        for (const Pose &p : poses)
            QVERIFY(kin.inverseChecked(p).ok());
    }
};

QTEST_APPLESS_MAIN(TestWorkspace)
#include "test_workspace.moc"
