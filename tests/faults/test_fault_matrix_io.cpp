// Fault matrix, part 2: the IO board, the camera and the conveyor. One virtual cell produces at
// 150 mm/s; each row injects a fault, waits for the safe state (cell Fault/EStop, belt set-point 0,
// valve closed, joints stopped: rig ground truth), checks the operator's message, recovers (recover →
// Paused → resume → Running → a later pick) and checks the production database.
#include "cell_fault_harness.h"

#include <QStandardPaths>

using namespace deltapick;
using faultmatrix::CellHarness;
using faultmatrix::FaultRow;

namespace {

/// Injection → safe state [ms]: generous for a loaded 2-core machine. The camera's bound adds its
/// grace time (0.5 s lost/frozen before the cell faults) and the frozen detection (10 identical frames
/// at 30 fps).
constexpr double kSafeBoundMs = 3000.0;
constexpr double kCameraSafeBoundMs = 4000.0;

} // namespace

class TestFaultMatrixIo : public QObject
{
    Q_OBJECT

private:
    CellHarness m_h;
    std::vector<FaultRow> m_rows;

    void faultRow(const QString &name, const std::function<void()> &inject, const QString &expected,
                  const std::function<void()> &clear, double boundMs, const QString &notes = {})
    {
        const QString running = m_h.ensureRunning();
        QVERIFY2(running == QLatin1String("yes"), qPrintable(running));
        const auto spuriousBefore = m_h.spuriousFaults().size();
        const auto t = m_h.injectAndWaitSafe(inject);
        FaultRow row{name, t.safeMs, t.reason, {}, {}, {}};
        QTest::qWait(300);
        if (clear)
            clear();
        QTest::qWait(300);
        row.recovers = m_h.recoverAndResume();
        row.dataIntact = m_h.dataCheck();
        row.notes = QStringLiteral("%1cell faulted after %2 ms, peak joint speed %3 rad/s; %4 other fault(s) while resuming")
                        .arg(notes.isEmpty() ? QString() : notes + QStringLiteral("; "))
                        .arg(t.cellMs, 0, 'f', 0).arg(t.peakJointSpeed, 0, 'f', 2)
                        .arg(m_h.spuriousFaults().size() - spuriousBefore);
        m_rows.push_back(row);
        QVERIFY2(t.reached, qPrintable(faultmatrix::describe(t)));
        QVERIFY2(t.safeMs < boundMs, qPrintable(faultmatrix::describe(t)));
        QVERIFY2(t.reason.contains(expected, Qt::CaseInsensitive), qPrintable(t.reason));
        QVERIFY2(row.recovers == QLatin1String("yes"), qPrintable(row.recovers));
        QVERIFY2(row.dataIntact.startsWith(QLatin1String("yes")), qPrintable(row.dataIntact));
    }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QString error;
        QVERIFY2(m_h.open(22, &error), qPrintable(error));
        QVERIFY2(m_h.startProduction(&error), qPrintable(error));
        QVERIFY2(m_h.waitForPicks(1, 30000), qPrintable(m_h.describeState()));
    }

    void cleanupTestCase()
    {
        faultmatrix::printTable(QStringLiteral("IO board, camera, conveyor"), m_rows);
        qInfo().noquote() << QStringLiteral("faults while starting: %1; faults not injected (recovered): %2")
                                 .arg(m_h.startFaults().size()).arg(m_h.spuriousFaults().size());
        for (const QString &f : m_h.spuriousFaults())
            qInfo().noquote() << QStringLiteral("  not injected: %1").arg(f);
        qInfo().noquote() << QStringLiteral("state log:\n  ") + m_h.transitions().join(QStringLiteral("\n  "));
        const QString why = faultmatrix::writeJson(QStringLiteral("io"), m_rows);
        m_h.close();
        QVERIFY2(why.isEmpty(), qPrintable(why));
    }

    void ioBoardReset()
    {
        const auto resetsBefore = m_h.vc().ioBoard()->counters().boardResets;
        faultRow(QStringLiteral("IO board reset (MCU)"), [&] { QVERIFY(m_h.rig().resetIoBoard()); }, QStringLiteral("IO board"), {}, kSafeBoundMs);
        QVERIFY(m_h.vc().ioBoard()->counters().boardResets > resetsBefore);
    }

    void pcGoesSilent_boardStopsTheBeltOnItsOwn()
    {
        // The driver stops transmitting (heartbeat included), as a hung PC would: nothing the PC sends
        // can stop the belt now, so the belt's set-point going to 0 is the board's link watchdog.
        const QString running = m_h.ensureRunning();
        QVERIFY2(running == QLatin1String("yes"), qPrintable(running));
        io::SerialIoBoard *board = m_h.vc().ioBoard();
        QElapsedTimer t;
        t.start();
        board->setLinkSilent(true);
        const bool beltStopped = QTest::qWaitFor([&] { return m_h.snapshot().conveyorZero; }, 5000);
        const double beltMs = double(t.nsecsElapsed()) * 1e-6;
        const bool cellSafe = QTest::qWaitFor([&] { return m_h.faulted(); }, 5000);
        const double cellMs = double(t.nsecsElapsed()) * 1e-6;
        const QString reason = m_h.cell().stateReason();
        const auto s = QTest::qWaitFor([&] { const auto x = m_h.snapshot(); return x.valveClosed && x.maxJointSpeed < CellHarness::kStoppedJointSpeed; }, 5000);
        const double safeMs = double(t.nsecsElapsed()) * 1e-6;
        QTest::qWait(300);
        board->setLinkSilent(false);
        QTest::qWait(300);
        FaultRow row{QStringLiteral("PC silent (board watchdog)"), safeMs, reason, m_h.recoverAndResume(), m_h.dataCheck(),
                     QStringLiteral("belt set-point 0 by the board after %1 ms (link watchdog %2 ms), cell faulted after %3 ms")
                         .arg(beltMs, 0, 'f', 0).arg(board->settings().linkTimeout.count()).arg(cellMs, 0, 'f', 0)};
        m_rows.push_back(row);
        QVERIFY2(beltStopped, "the board did not stop the belt on its own");
        QVERIFY2(beltMs < 2500.0, qPrintable(row.notes));
        QVERIFY2(cellSafe && s, qPrintable(m_h.describeState()));
        QVERIFY2(reason.contains(QLatin1String("IO board"), Qt::CaseInsensitive), qPrintable(reason));
        QVERIFY2(row.recovers == QLatin1String("yes"), qPrintable(row.recovers));
        QVERIFY2(row.dataIntact.startsWith(QLatin1String("yes")), qPrintable(row.dataIntact));
    }

    void cameraLost()
    {
        faultRow(QStringLiteral("camera unplugged"), [&] { m_h.vc().camera()->setFault(vision::RenderedCamera::Fault::Unplugged); },
                 QStringLiteral("camera"), [&] { m_h.vc().camera()->setFault(vision::RenderedCamera::Fault::None); }, kCameraSafeBoundMs);
    }

    void cameraFrozen()
    {
        faultRow(QStringLiteral("camera frozen"), [&] { m_h.vc().camera()->setFault(vision::RenderedCamera::Fault::Frozen); },
                 QStringLiteral("camera"), [&] { m_h.vc().camera()->setFault(vision::RenderedCamera::Fault::None); }, kCameraSafeBoundMs);
    }

    void conveyorStall()
    {
        faultRow(QStringLiteral("conveyor stalled"), [&] { m_h.rig().setConveyorStall(true); }, QStringLiteral("conveyor"),
                 [&] { m_h.rig().setConveyorStall(false); }, kSafeBoundMs);
    }
};

QTEST_GUILESS_MAIN(TestFaultMatrixIo)
#include "test_fault_matrix_io.moc"
