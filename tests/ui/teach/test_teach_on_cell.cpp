// The teach panel on a real VirtualCell (the rig runs in real time): in manual operation a recorded
// point is reached again by Go to within 1 mm (rig ground truth); the program [Move A, Vacuum on,
// Wait 0.2, Vacuum off, Move B] runs to completion with the valve following it; a second run stopped
// mid-move leaves the robot standing still between the two points.
#include "ui/teach/program_panel.h"
#include "ui/teach/teach_editor.h"
#include "ui/teach/teach_panel.h"

#include "core/headless/virtual_cell.h"
#include "core/teach/program_runner.h"

#include <QElapsedTimer>
#include <QPushButton>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

using namespace deltapick;
using namespace deltapick::ui;
using teach::ProgramStep;

namespace {

kinematics::Pose truePose(headless::VirtualCell &vc) { return vc.rig()->groundTruth().mechanism.pose; }

double distance(const kinematics::Pose &a, const kinematics::Pose &b) { return (a.position() - b.position()).norm(); }

/// Waits (at most 3 s) until the robot has moved less than 0.05 mm in 100 ms: a move commanded while
/// it still settles after the last one may be refused (its start differs from the measured joints).
void settle(headless::VirtualCell &vc)
{
    QElapsedTimer t;
    t.start();
    kinematics::Pose last = truePose(vc);
    do {
        QTest::qWait(100);
        const kinematics::Pose now = truePose(vc);
        if (distance(now, last) < 5e-5 && std::abs(now.phi - last.phi) < 1e-4)
            return;
        last = now;
    } while (t.elapsed() < 3000);
}

void click(QWidget *w, const char *name)
{
    auto *b = w->findChild<QPushButton *>(QLatin1String(name));
    QVERIFY2(b, name);
    QVERIFY2(b->isEnabled(), name);
    QTest::mouseClick(b, Qt::LeftButton);
}

} // namespace

class TestTeachOnCell : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void teachGoToRunAndStop_onTheVirtualCell()
    {
        QTemporaryDir dir;
        headless::VirtualCellOptions o;
        o.partRate = 0.0001; // this is about the robot
        o.calibrationDirectory = dir.filePath(QStringLiteral("calibration"));
        headless::VirtualCell vc(o);
        QString error;
        QVERIFY2(vc.open(&error), qPrintable(error));
        cell::CellController *c = vc.cell();
        const kinematics::DeltaKinematics kin(vc.motionConfig().geometry);
        const auto envelope = kinematics::WorkspaceEnvelope::compute(kin);

        TeachPanel panel;
        panel.resize(1100, 600);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        panel.attach(c, kin, envelope);
        ProgramPanel *programs = panel.programPanel();
        c->enterManual();
        QTRY_VERIFY_WITH_TIMEOUT(c->state() == cell::CellState::Manual, 15000);
        settle(vc);

        // Record A where the robot stands, move away (the panel's measured pose follows), record B.
        panel.setMeasured(c->currentPose());
        click(&panel, "teachRecord");
        const kinematics::Pose a = panel.document().points[0].pose;
        QVERIFY2(distance(a, truePose(vc)) < 0.001, "the recorded pose is not where the robot is");
        QSignalSpy moved(c, &cell::CellController::manualMoveFinished);
        kinematics::Pose away = a;
        away.x += 0.06;
        away.y -= 0.03;
        away.z += 0.03;
        away.phi += 0.4;
        c->moveToPose(away, 0.3);
        QVERIFY(moved.wait(10000));
        QVERIFY2(moved.at(0).at(0).toBool(), qPrintable(moved.at(0).at(1).toString()));
        settle(vc);
        panel.setMeasured(c->currentPose());
        click(&panel, "teachRecord");
        const kinematics::Pose b = panel.document().points[1].pose;
        QVERIFY(distance(b, a) > 0.05);
        settle(vc);

        // Go to A: the preview shows the distance, the robot reaches A within 1 mm.
        panel.selectPoint(0);
        QVERIFY2(panel.previewText().contains(QLatin1String("reachable")) && !panel.previewText().contains(QLatin1String("not reachable")),
                 qPrintable(panel.previewText()));
        QSignalSpy goTo(&panel, &TeachPanel::goToFinished);
        click(&panel, "teachGoTo");
        QVERIFY(goTo.wait(10000));
        QVERIFY2(goTo.at(0).at(0).toBool(), qPrintable(goTo.at(0).at(1).toString()));
        settle(vc);
        const double goToError = distance(truePose(vc), a);
        qInfo("go to A: %.3f mm from the taught point", goToError * 1e3);
        QVERIFY2(goToError < 0.001, qPrintable(QString::number(goToError * 1e3)));

        // The program runs to the end; the valve opens during it and is closed after.
        QVERIFY(panel.editor()->addProgram(QStringLiteral("pick")));
        const auto steps = {ProgramStep::move(QStringLiteral("P1"), 0.25), ProgramStep::vacuum(true), ProgramStep::wait(0.2),
                            ProgramStep::vacuum(false), ProgramStep::move(QStringLiteral("P2"), 0.25)};
        for (const ProgramStep &s : steps)
            QVERIFY(panel.editor()->addStep(0, s));
        programs->selectProgram(0);
        teach::ProgramRunner *runner = panel.runner();
        QSignalSpy finished(runner, &teach::ProgramRunner::finished);
        QSignalSpy started(runner, &teach::ProgramRunner::stepStarted);
        bool valveSeen = false;
        connect(runner, &teach::ProgramRunner::stepStarted, this, [&](int index) {
            if (index == 3)
                valveSeen = vc.ioBoard()->status().valveOn;
        });
        QElapsedTimer t;
        t.start();
        click(programs, "programRun");
        QVERIFY(finished.wait(20000));
        QVERIFY2(finished.at(0).at(0).toBool(), qPrintable(finished.at(0).at(1).toString()));
        qInfo("program of 5 steps ran in %lld ms", static_cast<long long>(t.elapsed()));
        QCOMPARE(started.count(), 5);
        QVERIFY2(valveSeen, "the valve was not open during the wait");
        QTRY_VERIFY_WITH_TIMEOUT(!vc.ioBoard()->status().valveOn, 2000);
        settle(vc);
        const double endError = distance(truePose(vc), b);
        qInfo("program end: %.3f mm from B", endError * 1e3);
        QVERIFY2(endError < 0.001, qPrintable(QString::number(endError * 1e3)));

        // Again, stopped while moving from B to A: the robot stands still short of A.
        finished.clear();
        click(programs, "programRun");
        QTRY_VERIFY_WITH_TIMEOUT(distance(truePose(vc), b) > 0.005, 5000);
        click(programs, "programStop");
        QCOMPARE(finished.count(), 1);
        QVERIFY(!finished.at(0).at(0).toBool());
        QVERIFY2(finished.at(0).at(1).toString().startsWith(QLatin1String("stopped by the operator at step 1")),
                 qPrintable(finished.at(0).at(1).toString()));
        QTRY_VERIFY_WITH_TIMEOUT(!runner->isSettling(), 3000);
        QTest::qWait(300);
        const kinematics::Pose held = truePose(vc);
        QTest::qWait(400);
        const double drift = distance(truePose(vc), held);
        qInfo("stopped %.1f mm short of A, drift afterwards %.3f mm", distance(held, a) * 1e3, drift * 1e3);
        QVERIFY2(drift < 0.0005, qPrintable(QString::number(drift * 1e3)));
        QVERIFY(distance(held, a) > 0.002);
        QVERIFY(c->manualAllowed());

        panel.detach();
        vc.close();
    }
};

QTEST_MAIN(TestTeachOnCell)
#include "test_teach_on_cell.moc"
