// The whole cell on the virtual rig, headless, through the real Modbus, serial and camera paths:
// a production run at 150 mm/s, and mid-run faults with recovery. Judged against the rig's ground
// truth (double picks) and the cell's own records.
#include "core/headless/headless_run.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace deltapick;

namespace {

headless::HeadlessReport run(headless::HeadlessOptions o, const QString &dir)
{
    o.cell.calibrationDirectory = dir + QStringLiteral("/calibration");
    o.cell.databasePath = dir + QStringLiteral("/production.sqlite");
    QString text;
    QTextStream out(&text);
    auto report = headless::runHeadless(o, out);
    out.flush();
    qInfo().noquote() << text;
    return report;
}

} // namespace

class TestCellOnRig : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void production_picksTheReachablePartsWithoutDoublePicks()
    {
        QTemporaryDir dir;
        headless::HeadlessOptions o;
        o.cell.parts = 10;
        o.cell.beltSpeed = 0.15;
        o.cell.partRate = 0.6;
        o.cell.seed = 3;
        const auto r = run(o, dir.path());
        QVERIFY2(r.error.isEmpty(), qPrintable(r.error));
        QVERIFY(r.completed);
        QCOMPARE(r.doublePicks, std::uint64_t(0));
        QVERIFY(r.picked + r.missed >= 8);
        qInfo("picked %llu of %llu reachable", static_cast<unsigned long long>(r.picked), static_cast<unsigned long long>(r.reachable));
        QVERIFY(r.reachableSuccessRate >= 0.9);
        // The statistics persist: the database holds every decided part.
        production::ProductionDb db;
        QVERIFY(db.open(dir.path() + QStringLiteral("/production.sqlite")));
        const auto st = db.statistics(0);
        QCOMPARE(std::uint64_t(st.picked), r.picked);
        QCOMPARE(std::uint64_t(st.parts), r.picked + r.missed);
    }

    void faults_stopSafelyWithTheirCause_andTheCellResumes()
    {
        QTemporaryDir dir;
        headless::HeadlessOptions o;
        o.cell.parts = 16;
        o.cell.beltSpeed = 0.15;
        o.cell.partRate = 0.5;
        o.cell.seed = 5;
        o.faults = {{QStringLiteral("vacuum-loss"), 1.0}, {QStringLiteral("camera-freeze"), 14.0}, {QStringLiteral("io-reset"), 22.0}};
        const auto r = run(o, dir.path());
        QVERIFY2(r.error.isEmpty(), qPrintable(r.error));
        const QJsonArray faults = r.json.value(QStringLiteral("faults")).toArray();
        QCOMPARE(faults.size(), 3);
        const QStringList expected{QStringLiteral("vacuum"), QStringLiteral("camera"), QStringLiteral("IO board")};
        for (int i = 0; i < 3; ++i) {
            const QJsonObject f = faults[i].toObject();
            const QString cause = f.value(QStringLiteral("cause")).toString();
            QVERIFY2(cause.contains(expected[i]), qPrintable(cause));
            QVERIFY2(f.value(QStringLiteral("recovered")).toBool(), qPrintable(f.value(QStringLiteral("name")).toString()));
            // A lost air supply shows only as failed picks (three in a row); the others at once.
            const double limit = i == 0 ? 20000.0 : 3000.0;
            QVERIFY2(f.value(QStringLiteral("time_to_safe_ms")).toDouble() < limit, qPrintable(cause));
        }
        QCOMPARE(r.doublePicks, std::uint64_t(0));
        QVERIFY(r.picked > 0); // production went on after the recoveries
        production::ProductionDb db;
        QVERIFY(db.open(dir.path() + QStringLiteral("/production.sqlite")));
        QCOMPARE(std::uint64_t(db.statistics(0).picked), r.picked);
        QVERIFY(db.alarms(0, 0, false).size() >= 3);
    }

    /// Bug: the pick started a fixed 60 ms after planning began. Where planning itself took longer (a
    /// loaded or slow PC; an ASan build on two cores took ~150 ms), every trajectory reached the motion
    /// thread after its start and was refused: the cell picked nothing. The final check sampled 1000 times
    /// finer makes planning that slow here; the lead now follows the measured planning time.
    /// That is 0.2 s a plan on one 2-core VM and 0.9 s on another (a 5× slower libm): parts come every
    /// 3.3 s, so that the slower one, one plan at a time, can keep up too (at one every 2 s it let 3 of 8
    /// pass the window).
    void slowPlanning_widensTheLead_andDoesNotDelayTheValve()
    {
        QTemporaryDir dir;
        headless::HeadlessOptions o;
        o.cell.parts = 8;
        o.cell.beltSpeed = 0.10;
        o.cell.partRate = 0.3;
        o.cell.seed = 9;
        o.cell.tuneCell = [](cell::CellConfig &c) { c.planner.checkStep /= 1000.0; };
        const auto r = run(o, dir.path());
        QVERIFY2(r.error.isEmpty(), qPrintable(r.error));
        const QJsonObject misses = r.json.value(QStringLiteral("misses")).toObject();
        const int aborted = misses.value(QStringLiteral("aborted")).toInt();
        const int failed = misses.value(QStringLiteral("pick_failed")).toInt();
        qInfo("picked %llu, pick_failed %d, aborted %d", static_cast<unsigned long long>(r.picked), failed, aborted);
        QCOMPARE(r.doublePicks, std::uint64_t(0));
        // The pick cycles ran (a refused one is "aborted"), and the vacuum built on them: planning runs on
        // its own thread, so a 200 ms plan no longer delays the valve's timers of the pick before it.
        // (With planning on the cell's thread: 0 picked and 3 pick_failed in a row, which faulted the cell.)
        // How many parts leave the window while a plan is made depends on this PC's speed and load (the
        // plans here are slow by design, CPU-bound: CI saw 1.5 s plans and 3 of 8 parts pass the window),
        // so a part that passed the window counts as the planner's, not the valve's.
        const QString summary = QString::fromUtf8(QJsonDocument(r.json).toJson(QJsonDocument::Compact));
        const int passed = misses.value(QStringLiteral("window_passed")).toInt();
        QVERIFY2(r.picked >= 4, qPrintable(summary));
        QVERIFY2(int(r.picked) + passed >= 7, qPrintable(summary));
        QVERIFY2(failed == 0, qPrintable(summary));
        QVERIFY2(aborted <= 1, qPrintable(summary));
        // Camera → command latency includes the slow planning; it was negative (a frame that arrived
        // while planning was taken for the plan's), and the database refused those parts' records.
        QVERIFY2(r.json.value(QStringLiteral("command_latency_p50_ms")).toDouble() > 0.0, qPrintable(summary));
        production::ProductionDb db;
        QVERIFY(db.open(dir.path() + QStringLiteral("/production.sqlite")));
        QCOMPARE(std::uint64_t(db.statistics(0).parts), r.picked + r.missed);
    }
};

QTEST_GUILESS_MAIN(TestCellOnRig)
#include "test_cell_on_rig.moc"
