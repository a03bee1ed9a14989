// The program runner on a fake host: the host sees the steps in order with their poses and speeds,
// step() runs exactly one step, stop() mid-move stops the motion at once and leaves the valve, a failed
// move or a refused valve ends the program with its reason, and a wait lasts about as long as asked.
#include "core/teach/program_runner.h"

#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTest>
#include <QTimer>

#include <utility>

using namespace deltapick;
using namespace deltapick::teach;

namespace {

/// Records every call; a move ends after `moveMs` (or at once with `failNext`), stopMotion reports
/// the stopped move like the cell does (a little later).
class FakeHost : public QObject, public ProgramHost
{
    Q_OBJECT

public:
    ProgramRunner *runner = nullptr;
    QStringList calls;
    int moveMs = 30;
    QString failMove;      ///< non-empty: the next move fails with this after moveMs
    QString refuseMoveNow; ///< non-empty: the next move is refused at once, from inside moveTo
    QString refuseVacuum;
    bool valve = false;
    int pendingMoves = 0;

    void moveTo(const kinematics::Pose &target, double speed) override
    {
        calls << QStringLiteral("move %1 %2").arg(target.x, 0, 'f', 3).arg(speed, 0, 'f', 2);
        if (!refuseMoveNow.isEmpty()) {
            const QString why = std::exchange(refuseMoveNow, QString());
            runner->onMoveFinished(false, why);
            return;
        }
        ++pendingMoves;
        const QString why = std::exchange(failMove, QString());
        QTimer::singleShot(moveMs, this, [this, why] { finishMove(why.isEmpty(), why); });
    }
    QString setVacuum(bool on) override
    {
        calls << QStringLiteral("vacuum %1").arg(on ? QStringLiteral("on") : QStringLiteral("off"));
        if (!refuseVacuum.isEmpty())
            return refuseVacuum;
        valve = on;
        return {};
    }
    QString setConveyor(double speed) override
    {
        calls << QStringLiteral("conveyor %1").arg(speed, 0, 'f', 2);
        return {};
    }
    void stopMotion() override
    {
        calls << QStringLiteral("stop");
        m_stopped = true;
    }

private:
    void finishMove(bool ok, const QString &why)
    {
        if (pendingMoves == 0)
            return;
        --pendingMoves;
        runner->onMoveFinished(ok && !m_stopped, m_stopped ? QStringLiteral("stopped") : why);
        m_stopped = false;
    }

    bool m_stopped = false;
};

TeachDocument document()
{
    TeachDocument d;
    d.points.push_back({QStringLiteral("A"), {0.010, 0.0, -0.7, 0.0}, {}});
    d.points.push_back({QStringLiteral("B"), {0.020, 0.0, -0.7, 0.0}, {}});
    TeachProgram p;
    p.name = QStringLiteral("pick");
    p.steps = {ProgramStep::move(QStringLiteral("A"), 0.5), ProgramStep::vacuum(true), ProgramStep::wait(0.05),
               ProgramStep::conveyor(0.1), ProgramStep::vacuum(false), ProgramStep::move(QStringLiteral("B"), 1.0)};
    d.programs.push_back(p);
    TeachProgram w;
    w.name = QStringLiteral("wait");
    w.steps = {ProgramStep::wait(0.3)};
    d.programs.push_back(w);
    d.programs.push_back({QStringLiteral("empty"), {}});
    return d;
}

} // namespace

class TestProgramRunner : public QObject
{
    Q_OBJECT

private:
    FakeHost m_host;
    std::unique_ptr<ProgramRunner> m_runner;

private slots:
    void init()
    {
        m_host.calls.clear();
        m_host.valve = false;
        m_host.refuseVacuum.clear();
        m_runner = std::make_unique<ProgramRunner>(&m_host);
        m_host.runner = m_runner.get();
    }

    void run_callsTheHostInOrder()
    {
        QSignalSpy started(m_runner.get(), &ProgramRunner::stepStarted);
        QSignalSpy finished(m_runner.get(), &ProgramRunner::finished);
        QString why;
        QVERIFY2(m_runner->run(document(), QStringLiteral("pick"), &why), qPrintable(why));
        QVERIFY(m_runner->isActive());
        QCOMPARE(m_host.calls, QStringList{QStringLiteral("move 0.010 0.50")}); // waits for the move
        QVERIFY(finished.wait(3000));
        QVERIFY2(finished.at(0).at(0).toBool(), qPrintable(finished.at(0).at(1).toString()));
        QCOMPARE(finished.at(0).at(1).toString(), QStringLiteral("program \"pick\" completed: 6 steps"));
        const QStringList expected{QStringLiteral("move 0.010 0.50"), QStringLiteral("vacuum on"), QStringLiteral("conveyor 0.10"),
                                   QStringLiteral("vacuum off"), QStringLiteral("move 0.020 1.00")};
        QCOMPARE(m_host.calls, expected);
        QCOMPARE(started.count(), 6);
        for (int i = 0; i < 6; ++i)
            QCOMPARE(started.at(i).at(0).toInt(), i);
        QCOMPARE(started.at(2).at(1).toString(), QStringLiteral("wait 0.05 s"));
        QVERIFY(!m_runner->isActive());
        QCOMPARE(m_runner->currentStep(), -1);
    }

    void badRequests_areRefusedWithAReason()
    {
        QString why;
        QVERIFY(!m_runner->run(document(), QStringLiteral("nope"), &why));
        QCOMPARE(why, QStringLiteral("no program \"nope\""));
        QVERIFY(!m_runner->run(document(), QStringLiteral("empty"), &why));
        QCOMPARE(why, QStringLiteral("program \"empty\" has no steps"));
        TeachDocument broken = document();
        broken.programs[0].steps[0].point = QStringLiteral("Z");
        QVERIFY(!m_runner->run(broken, QStringLiteral("pick"), &why));
        QVERIFY2(why.contains(QLatin1String("programs[0].steps[0].point = \"Z\": no such point")), qPrintable(why));
        QVERIFY(m_runner->run(document(), QStringLiteral("pick"), &why));
        QVERIFY(!m_runner->run(document(), QStringLiteral("pick"), &why));
        QVERIFY2(why.contains(QLatin1String("still active")), qPrintable(why));
        QVERIFY(m_host.calls.size() == 1);
        m_runner->stop();
        QTRY_VERIFY(!m_runner->isSettling());
        ProgramRunner orphan(nullptr);
        QVERIFY(!orphan.run(document(), QStringLiteral("pick"), &why));
    }

    void step_runsExactlyOneStep()
    {
        QSignalSpy paused(m_runner.get(), &ProgramRunner::paused);
        QSignalSpy finished(m_runner.get(), &ProgramRunner::finished);
        QString why;
        QVERIFY(m_runner->load(document(), QStringLiteral("pick"), &why));
        QVERIFY(m_runner->isPaused());
        QVERIFY(m_host.calls.isEmpty());
        m_runner->step(); // the move
        QCOMPARE(m_host.calls.size(), 1);
        m_runner->step(); // ignored while the move runs
        QTRY_COMPARE(paused.count(), 2);
        QCOMPARE(paused.last().at(0).toInt(), 1);
        QTest::qWait(100);
        QCOMPARE(m_host.calls.size(), 1);
        m_runner->step(); // vacuum on: done at once, pauses before the wait
        QCOMPARE(m_host.calls.size(), 2);
        QCOMPARE(m_host.calls.last(), QStringLiteral("vacuum on"));
        QCOMPARE(m_runner->currentStep(), 2);
        QVERIFY(m_runner->isPaused());
        m_runner->resume();
        QVERIFY(finished.wait(3000));
        QVERIFY(finished.at(0).at(0).toBool());
        QCOMPARE(m_host.calls.size(), 5);

        // step() while running pauses after the step under way.
        m_host.calls.clear();
        paused.clear();
        QVERIFY(m_runner->run(document(), QStringLiteral("pick"), &why));
        m_runner->step();
        QTRY_COMPARE(paused.count(), 1);
        QCOMPARE(paused.at(0).at(0).toInt(), 1);
        QCOMPARE(m_host.calls.size(), 1);
        m_runner->stop();
    }

    void stopMidMove_stopsMotion_leavesTheValve()
    {
        m_host.moveMs = 400;
        QSignalSpy finished(m_runner.get(), &ProgramRunner::finished);
        TeachDocument d = document();
        d.programs[0].steps.insert(d.programs[0].steps.begin(), ProgramStep::vacuum(true));
        QString why;
        QVERIFY(m_runner->run(d, QStringLiteral("pick"), &why));
        QTest::qWait(50);
        m_runner->stop();
        QCOMPARE(finished.count(), 1); // reported at once
        QVERIFY(!finished.at(0).at(0).toBool());
        QCOMPARE(finished.at(0).at(1).toString(), QStringLiteral("stopped by the operator at step 2 (move to A at 50 %)"));
        QCOMPARE(m_host.calls, (QStringList{QStringLiteral("vacuum on"), QStringLiteral("move 0.010 0.50"), QStringLiteral("stop")}));
        QVERIFY(m_host.valve);
        // Until the stopped move is reported, a new run is refused; then it is accepted again.
        QVERIFY(m_runner->isSettling());
        QVERIFY(!m_runner->run(d, QStringLiteral("pick"), &why));
        QCOMPARE(why, QStringLiteral("the robot is still stopping the last move"));
        QTRY_VERIFY_WITH_TIMEOUT(!m_runner->isSettling(), 2000);
        QCOMPARE(finished.count(), 1);
        m_host.moveMs = 30;
        QVERIFY(m_runner->run(d, QStringLiteral("pick"), &why));
        QVERIFY(finished.wait(3000));
        QVERIFY(finished.last().at(0).toBool());
    }

    void failedMove_endsTheProgramWithItsReason()
    {
        QSignalSpy finished(m_runner.get(), &ProgramRunner::finished);
        m_host.failMove = QStringLiteral("following error on drive 2");
        QString why;
        QVERIFY(m_runner->run(document(), QStringLiteral("pick"), &why));
        QVERIFY(finished.wait(3000));
        QVERIFY(!finished.at(0).at(0).toBool());
        QCOMPARE(finished.at(0).at(1).toString(), QStringLiteral("step 1 (move to A at 50 %): following error on drive 2"));
        QCOMPARE(m_host.calls.size(), 1);

        // Refused from inside moveTo (as the cell refuses an unreachable pose).
        m_host.calls.clear();
        m_host.refuseMoveNow = QStringLiteral("move refused: outside the workspace");
        QVERIFY(m_runner->run(document(), QStringLiteral("pick"), &why));
        QCOMPARE(finished.count(), 2);
        QCOMPARE(finished.at(1).at(1).toString(), QStringLiteral("step 1 (move to A at 50 %): move refused: outside the workspace"));
        QVERIFY(!m_runner->isActive());

        // A refused valve.
        m_host.calls.clear();
        m_host.refuseVacuum = QStringLiteral("vacuum refused: not manual");
        QVERIFY(m_runner->run(document(), QStringLiteral("pick"), &why));
        QVERIFY(finished.wait(3000));
        QCOMPARE(finished.at(2).at(1).toString(), QStringLiteral("step 2 (vacuum on): vacuum refused: not manual"));
        QCOMPARE(m_host.calls.size(), 2);
    }

    void wait_lastsAboutItsTime_andAbortCancelsIt()
    {
        QSignalSpy finished(m_runner.get(), &ProgramRunner::finished);
        QString why;
        QElapsedTimer t;
        t.start();
        QVERIFY(m_runner->run(document(), QStringLiteral("wait"), &why));
        QVERIFY(finished.wait(3000));
        const qint64 ms = t.elapsed();
        qInfo("wait 0.3 s took %lld ms", static_cast<long long>(ms));
        QVERIFY(finished.at(0).at(0).toBool());
        QVERIFY2(ms >= 290 && ms < 1500, qPrintable(QString::number(ms)));

        QVERIFY(m_runner->run(document(), QStringLiteral("wait"), &why));
        QTest::qWait(50);
        m_runner->abort(QStringLiteral("the cell left manual operation"));
        QCOMPARE(finished.count(), 2);
        QCOMPARE(finished.at(1).at(1).toString(), QStringLiteral("the cell left manual operation"));
        QVERIFY(!m_host.calls.contains(QStringLiteral("stop"))); // nothing was moving
        QTest::qWait(400);
        QCOMPARE(finished.count(), 2);
    }
};

QTEST_GUILESS_MAIN(TestProgramRunner)
#include "test_program_runner.moc"
