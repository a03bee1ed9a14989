// Manual operation of the cell on the virtual rig: entering Manual brings the drives up without the
// conveyor; jog moves the real (simulated) robot and stops when it is released or no longer
// refreshed; a checked move reaches its pose and an unreachable one never moves; nothing manual is
// accepted while the cell produces; start() leaves Manual for production.
#include "cell_test_util.h"
#include "core/headless/virtual_cell.h"

#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace deltapick;
using cell::CellState;
using celltest::waitForState;

namespace {

kinematics::Pose truePose(headless::VirtualCell &vc) { return vc.rig()->groundTruth().mechanism.pose; }

} // namespace

class TestCellManual : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        qRegisterMetaType<control::JogMode>();
    }

    void init()
    {
        m_dir = std::make_unique<QTemporaryDir>();
        headless::VirtualCellOptions o = celltest::robotCellOptions(m_dir->path());
        o.parts = 0; // and none at the start: this is about the robot
        m_cell = std::make_unique<headless::VirtualCell>(o);
        QString error;
        QVERIFY2(m_cell->open(&error), qPrintable(error));
    }

    void cleanup()
    {
        if (m_cell)
            m_cell->close();
        m_cell.reset();
        m_dir.reset();
    }

    void enterManual_enablesTheDrives_conveyorStaysOff()
    {
        auto *c = m_cell->cell();
        c->enterManual();
        QVERIFY2(waitForState(c, CellState::Manual, 10000), qPrintable(c->stateReason()));
        QVERIFY(c->manualAllowed());
        QTest::qWait(300);
        QCOMPARE(m_cell->ioBoard()->status().conveyorSetpoint, 0.0);
    }

    void cartesianJog_movesWhileHeld_andStopsWhenNotRefreshed()
    {
        auto *c = m_cell->cell();
        c->enterManual();
        QVERIFY(waitForState(c, CellState::Manual, 10000));
        const kinematics::Pose before = truePose(*m_cell);
        // Hold +x at 50 mm/s for 0.6 s, refreshing every 100 ms like the jog panel does.
        for (int i = 0; i < 6; ++i) {
            c->jog(control::JogMode::Cartesian, Eigen::Vector4d(0.05, 0.0, 0.0, 0.0));
            QTest::qWait(100);
        }
        const kinematics::Pose moved = truePose(*m_cell);
        QVERIFY2(moved.x - before.x > 0.015, qPrintable(QString::number(moved.x - before.x)));
        QVERIFY(std::abs(moved.y - before.y) < 0.003);
        // No refresh: the controller's jog timeout (0.25 s) stops the robot.
        QTest::qWait(600);
        const double stoppedAt = truePose(*m_cell).x;
        QTest::qWait(400);
        // Held, it would have moved 20 mm; what is left is the position loop settling on the hold pose.
        QVERIFY2(std::abs(truePose(*m_cell).x - stoppedAt) < 0.0015, "the robot kept moving after the jog lapsed");
        // Release is explicit too: a zero velocity stops at once.
        c->jog(control::JogMode::Joint, Eigen::Vector4d(0.3, 0.0, 0.0, 0.0));
        QTest::qWait(150);
        c->jog(control::JogMode::Joint, Eigen::Vector4d::Zero());
        QTest::qWait(150);
        const double q0 = m_cell->rig()->groundTruth().mechanism.q[0];
        QTest::qWait(300);
        const double drift = m_cell->rig()->groundTruth().mechanism.q[0] - q0;
        QVERIFY2(std::abs(drift) < 0.004, qPrintable(QStringLiteral("joint 1 moved %1 rad after the release").arg(drift))); // jogging: 0.09
    }

    void moveToPose_reachesIt_unreachableNeverMoves()
    {
        auto *c = m_cell->cell();
        c->enterManual();
        QVERIFY(waitForState(c, CellState::Manual, 10000));
        QSignalSpy finished(c, &cell::CellController::manualMoveFinished);
        kinematics::Pose target = truePose(*m_cell);
        target.x += 0.04;
        target.y -= 0.03;
        target.z += 0.02;
        target.phi += 0.3;
        c->moveToPose(target, 0.5);
        QVERIFY(finished.wait(10000));
        QVERIFY2(finished.at(0).at(0).toBool(), qPrintable(finished.at(0).at(1).toString()));
        // The controller holds the end pose; the last tenths of a millimetre settle after the move.
        QTRY_VERIFY_WITH_TIMEOUT((truePose(*m_cell).position() - target.position()).norm() < 0.001, 3000);
        const kinematics::Pose reached = truePose(*m_cell);
        QVERIFY2(std::abs(reached.phi - target.phi) < 0.01, qPrintable(QStringLiteral("φ %1 for %2").arg(reached.phi).arg(target.phi)));
        // Back to back, without waiting for the robot to settle: the next move starts at the set-point
        // the controller holds (from the measured pose it was refused, "starts 0.032 rad away", on a
        // loaded PC).
        kinematics::Pose back = target;
        back.x -= 0.03;
        c->moveToPose(back, 1.0);
        kinematics::Pose again = back;
        again.y += 0.02;
        QVERIFY(finished.wait(10000));
        QVERIFY2(finished.last().at(0).toBool(), qPrintable(finished.last().at(1).toString()));
        c->moveToPose(again, 1.0);
        QVERIFY(finished.wait(10000));
        QVERIFY2(finished.last().at(0).toBool(), qPrintable(finished.last().at(1).toString()));
        QTRY_VERIFY_WITH_TIMEOUT((truePose(*m_cell).position() - again.position()).norm() < 0.001, 3000);

        // Out of the workspace and NaN: refused before anything moves.
        const kinematics::Pose here = truePose(*m_cell);
        QSignalSpy refused(c, &cell::CellController::manualRefused);
        kinematics::Pose far = here;
        far.x = 2.0;
        c->moveToPose(far, 1.0);
        kinematics::Pose nan = here;
        nan.z = std::nan("");
        c->moveToPose(nan, 1.0);
        c->moveToPose(here, 0.0);
        QCOMPARE(refused.count(), 3);
        QVERIFY(refused.at(0).at(0).toString().contains(QLatin1String("outside the workspace")));
        QVERIFY(refused.at(1).at(0).toString().contains(QLatin1String("not a number")));
        QTest::qWait(300);
        QVERIFY((truePose(*m_cell).position() - here.position()).norm() < 0.0005);
        QVERIFY(c->manualAllowed());
    }

    void manualValveAndConveyor_followTheOperator_onlyInManual()
    {
        auto *c = m_cell->cell();
        QSignalSpy refused(c, &cell::CellController::manualRefused);
        c->setManualValve(true); // stopped: refused
        c->jog(control::JogMode::Cartesian, Eigen::Vector4d(0.05, 0, 0, 0));
        QCOMPARE(refused.count(), 2);
        c->enterManual();
        QVERIFY(waitForState(c, CellState::Manual, 10000));
        c->setManualValve(true);
        c->setManualConveyor(0.10);
        QTRY_VERIFY_WITH_TIMEOUT(m_cell->ioBoard()->status().valveOn, 3000);
        QTRY_VERIFY_WITH_TIMEOUT(m_cell->rig()->groundTruth().beltSpeed > 0.08, 5000);
        c->setManualConveyor(std::nan(""));
        QVERIFY(refused.last().at(0).toString().contains(QLatin1String("conveyor speed")));
        // stop() leaves Manual: valve closed, conveyor stopped, drives disabled.
        c->stop();
        QCOMPARE(c->state(), CellState::Stopped);
        QTRY_VERIFY_WITH_TIMEOUT(!m_cell->ioBoard()->status().valveOn, 3000);
        QTRY_VERIFY_WITH_TIMEOUT(m_cell->rig()->groundTruth().beltSpeed < 0.01, 8000);
    }

    void startFromManual_runsProduction_andJogIsRefusedThen()
    {
        auto *c = m_cell->cell();
        c->enterManual();
        QVERIFY(waitForState(c, CellState::Manual, 10000));
        kinematics::Pose p = truePose(*m_cell);
        p.x += 0.03;
        QSignalSpy finished(c, &cell::CellController::manualMoveFinished);
        c->moveToPose(p, 1.0);
        QVERIFY(finished.wait(10000));
        c->start();
        QVERIFY2(waitForState(c, CellState::Running, 20000), qPrintable(c->stateReason()));
        QSignalSpy refused(c, &cell::CellController::manualRefused);
        c->jog(control::JogMode::Cartesian, Eigen::Vector4d(0.05, 0, 0, 0));
        c->setManualValve(true);
        QCOMPARE(refused.count(), 2);
        QVERIFY(refused.at(0).at(0).toString().contains(QLatin1String("running")));
        c->enterManual(); // not from running
        QCOMPARE(refused.count(), 3);
        QCOMPARE(c->state(), CellState::Running);
    }

private:
    std::unique_ptr<QTemporaryDir> m_dir;
    std::unique_ptr<headless::VirtualCell> m_cell;
};

QTEST_GUILESS_MAIN(TestCellManual)
#include "test_cell_manual.moc"
