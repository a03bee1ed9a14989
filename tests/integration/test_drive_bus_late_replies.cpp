// A reply that arrives after its timeout must never be taken for the answer to the next request.
// Modbus RTU has no transaction id: two one-register reads from one drive look alike on the wire.
// Against the virtual rig with latency spikes longer than the timeout, the statusword and the error
// register of every drive are read again and again; the error register is 0 (no alarm) and the
// statusword never is, so a swapped answer shows. (Before the fix: 22 swapped answers in 240 pairs.)
// An answer later than the bus's wait after a timeout is caught by its shape: CI saw "drive of joint 4
// left operation enabled: ready to switch on" after machine stalls of 113 and 157 ms, and "qt.modbus:
// Cannot match response with open request": the position read's late answer (two registers) had been
// taken for the statusword read sent after it.
#include "core/control/drive_commands.h"
#include "core/drivebus/drive_bus.h"
#include "core/drivebus/kinco_requests.h"
#include "core/drives/ds402.h"
#include "core/rig/assembly/virtual_rig.h"

#include <QSignalSpy>
#include <QStandardPaths>
#include <QTest>

using namespace deltapick;

class TestDriveBusLateReplies : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void lateReplies_areNeverMatchedToTheNextRequest()
    {
        rig::VirtualRigConfig rc;
        rc.withCell = false;
        rig::VirtualRig rig(rc);
        std::string why;
        QVERIFY2(rig.start(&why), why.c_str());
        const drivebus::DriveBusConfig config = rig.driveBusConfigs(30).first();
        drivebus::DriveBus bus(config);
        QSignalSpy opened(&bus, &drivebus::DriveBus::descriptorOpened);
        QSignalSpy closing(&bus, &drivebus::DriveBus::descriptorClosing);
        QVERIFY2(bus.open(), qPrintable(bus.lastError()));
        rig.setLatencySpikes(0.2, std::chrono::milliseconds(45));
        QSignalSpy finished(&bus, &drivebus::DriveBus::batchFinished);
        int swapped = 0, timeouts = 0, good = 0;
        for (quint64 k = 1; k <= 60; ++k) {
            QVERIFY(bus.submit(control::statusBatch(config), k));
            QVERIFY(QTest::qWaitFor([&] { return finished.size() >= int(k); }, 5000));
            const auto results = finished.last().at(1).value<drivebus::TransactionResults>();
            for (int i = 0; i + 1 < int(results.size()); i += 2) {
                const auto &sw = results[i], &err = results[i + 1];
                timeouts += (sw.ok() ? 0 : 1) + (err.ok() ? 0 : 1);
                if (sw.ok() && sw.unit.value(0) == 0)
                    ++swapped;
                if (err.ok() && err.unit.value(0) != 0)
                    ++swapped;
                good += sw.ok() && err.ok() ? 1 : 0;
            }
        }
        qInfo("%d timeouts, %d good pairs, %d swapped answers, port reopened %lld times", timeouts, good, swapped,
              static_cast<long long>(opened.size() - 1));
        QVERIFY(timeouts > 10); // the spikes did happen
        QVERIFY(good > 100);    // and the bus kept working
        QCOMPARE(swapped, 0);
        bus.close();
        QCOMPARE(closing.size(), opened.size()); // every descriptor announced closed again
        rig.stop();
    }

    void answersLaterThanTheWaitAfterATimeout_areNotTakenForTheNextRequests()
    {
        rig::VirtualRigConfig rc;
        rc.withCell = false;
        rc.topology = rig::BusTopology::BusPerDrive; // as the cell's: every request on a bus goes to its one drive
        rig::VirtualRig rig(rc);
        std::string why;
        QVERIFY2(rig.start(&why), why.c_str());
        const drivebus::DriveBusConfig config = rig.driveBusConfigs(30).first();
        drivebus::DriveBus bus(config);
        QVERIFY2(bus.open(), qPrintable(bus.lastError()));
        const auto truth = rig.groundTruth(); // the drives are disabled and still: their statuswords stay
        // 100 ms: past the 30 ms timeout and the 30 ms wait after it, as the rig's bus thread answered
        // after the machine stalls.
        rig.setLatencySpikes(0.2, std::chrono::milliseconds(100));
        QSignalSpy finished(&bus, &drivebus::DriveBus::batchFinished);
        const int statusAddress = drivebus::readStatuswordRequest().startAddress();
        int wrongStatus = 0, wrongPosition = 0, lost = 0, good = 0;
        QStringList seen;
        for (quint64 k = 1; k <= 60; ++k) {
            // The controller's cyclic read: every drive's position, then one drive's statusword.
            QVERIFY(bus.submit(control::cyclicReadBatch(config, int(k % quint64(config.drives.size()))), k));
            QVERIFY(QTest::qWaitFor([&] { return finished.size() >= int(k); }, 5000));
            for (const auto &r : finished.last().at(1).value<drivebus::TransactionResults>()) {
                if (!r.ok()) {
                    ++lost;
                    continue;
                }
                ++good;
                const auto &drive = truth.drives[std::size_t(config.drives[r.drive].joint)];
                if (r.requestAddress == statusAddress) {
                    const auto state = drives::ds402::decodeStatusword(r.unit.value(0)).state;
                    if (r.unit.valueCount() != 1 || state != drive.state) {
                        ++wrongStatus;
                        seen << QStringLiteral("statusword %1 (%2 registers)").arg(r.unit.value(0), 4, 16, QLatin1Char('0')).arg(r.unit.valueCount());
                    }
                } else if (!drivebus::decodePositionIncrements(r.unit)) {
                    ++wrongPosition;
                    seen << QStringLiteral("position of %1 registers").arg(r.unit.valueCount());
                }
            }
        }
        qInfo("%d answers good, %d lost, %d wrong statuswords, %d wrong positions %s", good, lost, wrongStatus, wrongPosition,
              qPrintable(seen.join(QStringLiteral(", "))));
        QVERIFY(lost > 10);  // the spikes did happen
        QVERIFY(good > 40);  // and the bus kept working
        QCOMPARE(wrongStatus, 0);
        QCOMPARE(wrongPosition, 0);
        bus.close();
        rig.stop();
    }
};

QTEST_GUILESS_MAIN(TestDriveBusLateReplies)
#include "test_drive_bus_late_replies.moc"
