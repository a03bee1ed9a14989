// A drive bus must finish every transaction it starts, whatever the port and Qt's client do: the
// controller waits for the whole batch, and a batch that never ends stops the control loop while the
// drives keep their last speed command (the one-hour ASan soak drifted 232 mm that way).
//
// 1. A damaged answer ends its own transaction and nothing else, also when the request's timeout
//    expires while the event loop is held up after reading it, and the next batch, submitted at once
//    from batchFinished as the controller does, completes with the right answers. (This was the
//    suspected path of the soak's stall; with Qt 6.4's dispatcher the queued CRC handling still runs
//    before the timeout, so this test passed before the sequence numbers too: it guards the path.)
// 2. An adapter that hangs (writes stall without an error) starts no Qt timer at all, and nothing
//    ended the request: the bus's guard must report the port as lost. Failed before (no end).
// 3. A thread held up past the guard is not a hung adapter. (Failed with the first guard, which took
//    it for one: "no result for a request within 160 ms".)
#include "core/control/drive_commands.h"
#include "core/drivebus/drive_bus.h"
#include "core/rig/assembly/virtual_rig.h"

#include <QElapsedTimer>
#include <QSerialPort>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTest>
#include <QThread>
#include <QTimer>

#include <memory>

using namespace deltapick;

namespace {

drivebus::TransactionResults resultsOf(const QSignalSpy &spy, quint64 token)
{
    for (const auto &args : spy) {
        if (args.at(0).value<quint64>() == token)
            return args.at(1).value<drivebus::TransactionResults>();
    }
    return {};
}

bool finishedWith(const QSignalSpy &spy, quint64 token)
{
    for (const auto &args : spy) {
        if (args.at(0).value<quint64>() == token)
            return true;
    }
    return false;
}

/// The rig without its cell, and a drive bus on its first bus, open.
struct BusOnRig
{
    BusOnRig()
    {
        rig::VirtualRigConfig rc;
        rc.withCell = false;
        rig = std::make_unique<rig::VirtualRig>(rc);
        std::string why;
        if (!rig->start(&why)) {
            error = QString::fromStdString(why);
            return;
        }
        config = rig->driveBusConfigs(30).first();
        bus = std::make_unique<drivebus::DriveBus>(config);
        if (!bus->open())
            error = bus->lastError();
    }
    ~BusOnRig()
    {
        bus.reset();
        rig->stop();
    }
    std::unique_ptr<rig::VirtualRig> rig;
    drivebus::DriveBusConfig config;
    std::unique_ptr<drivebus::DriveBus> bus;
    QString error;
};

} // namespace

class TestDriveBusStalls : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void damagedAnswerReadInAPausedLoop_endsOnlyItsOwnTransaction()
    {
        BusOnRig f;
        QVERIFY2(f.error.isEmpty(), qPrintable(f.error));
        rig::VirtualRig &rig = *f.rig;
        const drivebus::DriveBusConfig &config = f.config;
        drivebus::DriveBus &bus = *f.bus;
        QSignalSpy finished(&bus, &drivebus::DriveBus::batchFinished);
        const drivebus::TransactionBatch status = control::statusBatch(config);
        QVERIFY(status.size() >= 2);
        QVERIFY(bus.submit(status, 1));
        QVERIFY(QTest::qWaitFor([&] { return finishedWith(finished, 1); }, 3000));

        // A two-request batch whose second answer is damaged, and the event loop paused just after it
        // has read that answer (the bus has queued its CRC handling) until the request's timeout has
        // expired. Qt's timer comes first in the next pass: the timeout ends the transaction and the
        // batch, the next batch goes on the wire, and only then does the queued CRC handling run.
        auto *port = bus.findChild<QSerialPort *>();
        QVERIFY(port);
        int written = 0;
        bool pauseAfterRead = false;
        connect(port, &QSerialPort::bytesWritten, this, [&] {
            if (++written != 1)
                return;
            rig.setCrcCorruption(1.0); // the first answer is in; the second will be damaged
            pauseAfterRead = true;
        });
        connect(port, &QSerialPort::readyRead, this, [&] { // after Qt's own handler
            if (std::exchange(pauseAfterRead, false))
                QThread::msleep(static_cast<unsigned long>(config.timeoutMs) + 20);
        });
        connect(&bus, &drivebus::DriveBus::batchFinished, this, [&](quint64 token) {
            if (token != 2)
                return;
            rig.setCrcCorruption(0.0);
            QVERIFY(bus.submit(status, 3)); // at once, as the controller starts its next phase
        });
        QVERIFY(bus.submit({status[0], status[1]}, 2));
        QVERIFY(QTest::qWaitFor([&] { return finishedWith(finished, 2); }, 3000));
        const auto first = resultsOf(finished, 2);
        QCOMPARE(first.size(), 2);
        QVERIFY(first[0].ok());
        QVERIFY(!first[1].ok());
        QVERIFY(first[1].crcErrors >= 1);

        QVERIFY2(QTest::qWaitFor([&] { return finishedWith(finished, 3); }, 3000), "the batch after the damaged answer never finished");
        const auto next = resultsOf(finished, 3);
        QCOMPARE(next.size(), status.size());
        for (int i = 0; i < int(next.size()); ++i) {
            QVERIFY2(next[i].ok(), qPrintable(QStringLiteral("transaction %1: %2").arg(i).arg(next[i].message)));
            QCOMPARE(next[i].unit.startAddress(), status[i].unit.startAddress());
        }
        // and the bus goes on working
        QVERIFY(bus.submit(status, 4));
        QVERIFY(QTest::qWaitFor([&] { return finishedWith(finished, 4); }, 3000));
        QCOMPARE(int(std::count_if(finished.begin(), finished.end(), [](const auto &a) { return a.at(0).template value<quint64>() == 3; })), 1);
    }

    void hungAdapter_isReportedAsALostPortWithinTheGuardTime()
    {
        BusOnRig f;
        QVERIFY2(f.error.isEmpty(), qPrintable(f.error));
        rig::VirtualRig &rig = *f.rig;
        const drivebus::DriveBusConfig &config = f.config;
        drivebus::DriveBus &bus = *f.bus;
        QSignalSpy finished(&bus, &drivebus::DriveBus::batchFinished);
        QSignalSpy lost(&bus, &drivebus::DriveBus::connectionLost);
        const drivebus::TransactionBatch status = control::statusBatch(config);

        rig.setBusAdapterHung(0, true);
        QElapsedTimer clock;
        clock.start();
        QVERIFY(bus.submit(status, 1));
        QVERIFY2(QTest::qWaitFor([&] { return !lost.isEmpty(); }, bus.transactionGuardMs() + 500), "a hung adapter was not reported");
        const qint64 took = clock.elapsed();
        const QString message = lost.first().at(0).toString();
        qInfo("hung adapter reported after %lld ms (guard %d ms): %s", static_cast<long long>(took), bus.transactionGuardMs(), qPrintable(message));
        QVERIFY2(message.contains(QLatin1String("hung")), qPrintable(message));
        QVERIFY(took >= qint64(bus.transactionGuardMs()));
        QVERIFY(!bus.isOpen());
        QVERIFY(!bus.busy());
        QVERIFY(finished.isEmpty()); // the batch is dropped, as on an unplugged port

        // The adapter recovers: the port opens again and works.
        rig.setBusAdapterHung(0, false);
        QVERIFY2(bus.open(), qPrintable(bus.lastError()));
        QVERIFY(bus.submit(status, 2));
        QVERIFY(QTest::qWaitFor([&] { return finishedWith(finished, 2); }, 3000));
        const auto after = resultsOf(finished, 2);
        int ok = 0;
        for (const auto &r : after)
            ok += r.ok() ? 1 : 0;
        QVERIFY2(ok == int(after.size()), qPrintable(QStringLiteral("%1 of %2 answered").arg(ok).arg(after.size())));
        QCOMPARE(lost.size(), 1);
    }

    void heldUpThread_isNotTakenForAHungAdapter()
    {
        // The bus's thread is held up longer than the guard right after a request was queued (a loaded
        // PC): when it runs again the guard has expired with the request still in the port's buffer.
        // The port takes it at once, so it is not hung: the batch must finish normally.
        BusOnRig f;
        QVERIFY2(f.error.isEmpty(), qPrintable(f.error));
        drivebus::DriveBus &bus = *f.bus;
        QSignalSpy finished(&bus, &drivebus::DriveBus::batchFinished);
        QSignalSpy lost(&bus, &drivebus::DriveBus::connectionLost);
        const drivebus::TransactionBatch status = control::statusBatch(f.config);
        QVERIFY(bus.submit(status, 1));
        QThread::msleep(static_cast<unsigned long>(bus.transactionGuardMs()) + 90);
        QVERIFY(QTest::qWaitFor([&] { return finishedWith(finished, 1) || !lost.isEmpty(); }, 3000));
        QVERIFY2(lost.isEmpty(), qPrintable(lost.isEmpty() ? QString() : lost.first().at(0).toString()));
        const auto results = resultsOf(finished, 1);
        for (const auto &r : results)
            QVERIFY2(r.ok(), qPrintable(r.message));
    }
};

QTEST_GUILESS_MAIN(TestDriveBusStalls)
#include "test_drive_bus_stalls.moc"
