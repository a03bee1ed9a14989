// Fault matrix, part 1: the drives. One virtual cell produces at 150 mm/s; each row injects a fault
// through the rig, waits for the safe state (cell Fault/EStop, belt set-point 0, valve closed, joints
// stopped: rig ground truth), checks the operator's message, recovers (recover → Paused → resume →
// Running → a later pick) and checks the production database against the cell and the rig.
#include "cell_fault_harness.h"

#include "core/cell/pick_planner.h"
#include "core/drives/kinco_registers.h"
#include "core/kinematics/workspace.h"

#include <QSignalSpy>
#include <QStandardPaths>

#include <numbers>

using namespace deltapick;
using faultmatrix::CellHarness;
using faultmatrix::FaultRow;

namespace {

/// Every sample NaN: what a broken planner or a corrupted file could hand the controller.
class NanTrajectory final : public motion::Trajectory
{
public:
    [[nodiscard]] double duration() const override { return 0.5; }
    [[nodiscard]] motion::TrajectorySample sample(double) const override
    {
        const double nan = std::nan("");
        motion::TrajectorySample s;
        s.pose = {nan, nan, nan, nan};
        return s;
    }
};

/// Bound on injection → safe state for the faults the controller sees within a few cycles [ms]:
/// generous for a loaded 2-core machine, far below what an unchecked fault would take (never).
constexpr double kSafeBoundMs = 3000.0;

} // namespace

class TestFaultMatrixDrives : public QObject
{
    Q_OBJECT

private:
    CellHarness m_h;
    std::vector<FaultRow> m_rows;

    /// Increments at the motor encoder for `radians` at the joint.
    [[nodiscard]] std::int64_t increments(double radians) const
    {
        const double perRad = double(m_h.rig().encoderResolution()) * m_h.rig().gearRatio() / (2.0 * std::numbers::pi);
        return std::int64_t(std::llround(radians * perRad));
    }

    /// The common part of a faulting row: inject, safe state, message, (clear), recover, data.
    void faultRow(const QString &name, const std::function<void()> &inject, const QString &expected,
                  const std::function<void()> &clear, const QString &notes = {}, int uncommandable = -1)
    {
        const QString running = m_h.ensureRunning();
        QVERIFY2(running == QLatin1String("yes"), qPrintable(running));
        const auto spuriousBefore = m_h.spuriousFaults().size();
        const auto t = m_h.injectAndWaitSafe(inject, 8000, uncommandable);
        const double silentSpeed = uncommandable >= 0 ? std::abs(m_h.rig().groundTruth().mechanism.qd[uncommandable]) : 0.0;
        FaultRow row{name, t.safeMs, t.reason, {}, {}, notes};
        QTest::qWait(300);
        if (clear)
            clear();
        QTest::qWait(300);
        row.recovers = m_h.recoverAndResume();
        row.dataIntact = m_h.dataCheck();
        QString rowNotes = notes;
        if (uncommandable >= 0)
            rowNotes += QStringLiteral("joint %1's drive does not listen and keeps its last command (%2 rad/s when the others stood "
                                       "still): only the hardware e-stop chain stops it (docs/hardware-guide.md)")
                            .arg(uncommandable + 1).arg(silentSpeed, 0, 'f', 2);
        row.notes = QStringLiteral("%1cell faulted after %2 ms, peak joint speed %3 rad/s; %4 other fault(s) while resuming")
                        .arg(rowNotes.isEmpty() ? QString() : rowNotes + QStringLiteral("; "))
                        .arg(t.cellMs, 0, 'f', 0).arg(t.peakJointSpeed, 0, 'f', 2)
                        .arg(m_h.spuriousFaults().size() - spuriousBefore);
        m_rows.push_back(row);
        QVERIFY2(t.reached, qPrintable(faultmatrix::describe(t)));
        QVERIFY2(t.safeMs < kSafeBoundMs, qPrintable(faultmatrix::describe(t)));
        QVERIFY2(t.reason.contains(expected, Qt::CaseInsensitive), qPrintable(t.reason));
        QVERIFY2(row.recovers == QLatin1String("yes"), qPrintable(row.recovers));
        QVERIFY2(row.dataIntact.startsWith(QLatin1String("yes")), qPrintable(row.dataIntact));
    }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QString error;
        QVERIFY2(m_h.open(21, &error), qPrintable(error));
        QVERIFY2(m_h.startProduction(&error), qPrintable(error));
        QVERIFY2(m_h.waitForPicks(1, 30000), qPrintable(m_h.describeState()));
    }

    void cleanupTestCase()
    {
        faultmatrix::printTable(QStringLiteral("drives"), m_rows);
        qInfo().noquote() << QStringLiteral("faults while starting: %1; faults not injected (recovered): %2")
                                 .arg(m_h.startFaults().size()).arg(m_h.spuriousFaults().size());
        for (const QString &f : m_h.spuriousFaults())
            qInfo().noquote() << QStringLiteral("  not injected: %1").arg(f);
        qInfo().noquote() << QStringLiteral("state log:\n  ") + m_h.transitions().join(QStringLiteral("\n  "));
        const QString why = faultmatrix::writeJson(QStringLiteral("drives"), m_rows);
        m_h.close();
        QVERIFY2(why.isEmpty(), qPrintable(why));
    }

    void crcErrors_onePercent_doNotStopProduction()
    {
        const QString running = m_h.ensureRunning();
        QVERIFY2(running == QLatin1String("yes"), qPrintable(running));
        const auto before = m_h.motionStatistics();
        const std::uint64_t picked = m_h.picked();
        const int transitions = int(m_h.transitions().size());
        m_h.rig().setCrcCorruption(0.01);
        bool picks = m_h.waitForPicks(4, 30000);
        // The goal is no fault at all. Measured: a corrupted answer still costs one cycle of that joint's
        // feedback, and at 150 mm/s that occasionally ends in a following error of 0.11-0.12 rad (limit
        // 0.10), about one run in two of this row (docs/reliability.md). Until that is fixed at most one
        // such stop is accepted, and it must recover without a restart and production must go on.
        QString stop;
        if (!picks && m_h.faulted()) {
            stop = m_h.cell().stateReason();
            const QString recovered = m_h.recoverAndResume();
            QVERIFY2(recovered == QLatin1String("yes"), qPrintable(recovered));
            QVERIFY2(stop.contains(QLatin1String("following error")), qPrintable(stop));
            picks = m_h.waitForPicks(4, 30000);
        }
        m_h.rig().setCrcCorruption(0.0);
        const auto after = m_h.motionStatistics();
        std::uint64_t corrupted = 0;
        for (const auto &s : m_h.rig().busStatistics())
            corrupted += s.corruptedReplies;
        const QString notes = QStringLiteral("%1 picks meanwhile; rig corrupted %2 replies, controller counted %3 CRC errors, %4 comm errors")
                                  .arg(m_h.picked() - picked).arg(corrupted).arg(after.crcErrors - before.crcErrors)
                                  .arg(after.commErrors - before.commErrors);
        m_rows.push_back({QStringLiteral("1 % CRC errors (all buses)"), std::nan(""),
                          stop.isEmpty() ? QStringLiteral("none (must not fault)") : stop,
                          stop.isEmpty() ? QStringLiteral("n/a: no fault") : QStringLiteral("yes"), m_h.dataCheck(), notes});
        QVERIFY2(picks, qPrintable(m_h.describeState()));
        if (stop.isEmpty())
            QCOMPARE(int(m_h.transitions().size()), transitions); // stayed Running throughout
        QVERIFY2(after.crcErrors > before.crcErrors, qPrintable(notes));
        QVERIFY2(corrupted > 0, qPrintable(notes));
        QVERIFY2(m_rows.back().dataIntact.startsWith(QLatin1String("yes")), qPrintable(m_rows.back().dataIntact));
    }

    void emergencyStop_midMove_stopsTheDrives()
    {
        const QString running = m_h.ensureRunning();
        QVERIFY2(running == QLatin1String("yes"), qPrintable(running));
        // Mid-move: a pick is under way and the tool moves faster than 0.2 m/s.
        QVERIFY2(QTest::qWaitFor([&] { return m_h.cell().busy() && m_h.snapshot().toolSpeed > 0.2; }, 20000), qPrintable(m_h.describeState()));
        const double speedAtStop = m_h.snapshot().maxJointSpeed;
        faultRow(QStringLiteral("e-stop mid-move"), [&] { m_h.cell().emergencyStop(QStringLiteral("operator e-stop (fault matrix)")); },
                 QStringLiteral("operator e-stop"), {}, QStringLiteral("joint speed %1 rad/s when pressed").arg(speedAtStop, 0, 'f', 2));
        QVERIFY(speedAtStop > CellHarness::kStoppedJointSpeed); // it really was moving
    }

    void driveStopsAnswering()
    {
        faultRow(QStringLiteral("drive 1 stops answering"), [&] { m_h.rig().setDriveSilent(0, true); }, QStringLiteral("stopped answering"),
                 [&] { m_h.rig().setDriveSilent(0, false); }, {}, 0);
    }

    void driveAlarm()
    {
        faultRow(QStringLiteral("drive 3 alarm (over-current)"), [&] { m_h.rig().injectDriveAlarm(2, drives::kinco::error_bit::OverCurrent); },
                 QStringLiteral("reports a fault"), {});
    }

    void nanTrajectory_isRefused()
    {
        const QString running = m_h.ensureRunning();
        QVERIFY2(running == QLatin1String("yes"), qPrintable(running));
        m_h.cell().pause();
        QVERIFY2(m_h.waitForState(cell::CellState::Paused, 10000), qPrintable(m_h.describeState()));
        auto *controller = m_h.vc().motion()->controller();
        QSignalSpy finished(controller, &control::MotionController::trajectoryFinished);
        auto nan = std::make_shared<NanTrajectory>();
        QElapsedTimer t;
        t.start();
        m_h.vc().motion()->invoke([nan](control::MotionController &c) { c.runTrajectory(nan); });
        // The refusal is emitted in the motion thread, possibly before wait() starts: wait() only
        // counts a new emission (the fresh-clone CI saw this race once).
        QVERIFY(!finished.isEmpty() || finished.wait(5000));
        const double ms = double(t.nsecsElapsed()) * 1e-6;
        const bool completed = finished.at(0).at(0).toBool();
        const QString message = finished.at(0).at(1).toString();
        QTest::qWait(200);
        const double speed = m_h.snapshot().maxJointSpeed;
        const bool paused = m_h.cell().state() == cell::CellState::Paused;
        m_h.cell().resume();
        const bool resumed = m_h.waitForState(cell::CellState::Running, 20000) && m_h.waitForPicks(1, 30000);
        m_rows.push_back({QStringLiteral("NaN trajectory"), std::nan(""), message,
                          resumed ? QStringLiteral("n/a: no fault") : QStringLiteral("no: %1").arg(m_h.describeState()), m_h.dataCheck(),
                          QStringLiteral("refused after %1 ms, joints %2 rad/s, cell stayed paused: %3").arg(ms, 0, 'f', 1).arg(speed, 0, 'f', 3)
                              .arg(paused ? QStringLiteral("yes") : QStringLiteral("no"))});
        QVERIFY(!completed);
        QVERIFY2(message.contains(QLatin1String("finite"), Qt::CaseInsensitive) || message.contains(QLatin1String("nan"), Qt::CaseInsensitive),
                 qPrintable(message));
        QVERIFY(paused);
        QVERIFY(speed < CellHarness::kStoppedJointSpeed);
        QVERIFY2(resumed, qPrintable(m_h.describeState()));
    }

    void unreachablePart_isCountedNotChased()
    {
        // VirtualCell's spawner puts every part within ±90 mm of the belt's centre line, all in reach,
        // so the unreachable part is planned with the cell's own planner, limits and window: a part
        // 0.6 m to the side of the robot's axis.
        const auto &mc = m_h.vc().motionConfig();
        const kinematics::DeltaKinematics kin(mc.geometry);
        const auto &cc = m_h.cell().config();
        const cell::PickPlanner planner(kin, kinematics::WorkspaceEnvelope::compute(kin), motion::JointLimits::from(mc.driveTrain),
                                        cc.planner, cc.window);
        cell::PickRequest far;
        far.start = cc.waitPose;
        far.partAtStart = Eigen::Vector3d(0.0, 0.6, cc.waitPose.z - 0.05);
        far.beltVelocity = Eigen::Vector3d(cc.window.direction.x(), cc.window.direction.y(), 0.0) * cc.beltSpeed;
        far.place = cc.bins.front().place;
        QElapsedTimer t;
        t.start();
        const cell::PickPlan plan = planner.plan(far);
        const double ms = double(t.nsecsElapsed()) * 1e-6;
        const auto &misses = m_h.misses();
        const auto outOfReach = misses.count(QStringLiteral("out_of_reach")) ? misses.at(QStringLiteral("out_of_reach")) : 0;
        const bool running = m_h.cell().state() == cell::CellState::Running;
        m_rows.push_back({QStringLiteral("unreachable part (planner)"), std::nan(""),
                          QStringLiteral("%1: %2").arg(QLatin1String(cell::planVerdictName(plan.verdict)), QString::fromStdString(plan.message)),
                          QStringLiteral("n/a: no fault"), m_h.dataCheck(),
                          QStringLiteral("planned in %1 ms; the live run so far: %2 parts missed as out_of_reach, cell %3")
                              .arg(ms, 0, 'f', 1).arg(outOfReach).arg(m_h.describeState())});
        QCOMPARE(plan.verdict, cell::PlanVerdict::OutOfReach);
        QVERIFY(!plan.trajectory);
        QVERIFY2(running, qPrintable(m_h.describeState()));
    }

    void followingError()
    {
        // The rig has no torque limit or stall to inject on a joint; an encoder step of 0.125 rad is
        // below the plausibility limit (6.28 rad/s × the 14 ms cycle × 1.5 + 0.02 rad ≈ 0.15 rad) but
        // above the following-error limit (0.10 rad): the position loop sees a joint that is not where
        // it was commanded. The rig keeps the step, so it is undone before recovery (standing in for
        // re-referencing, which the cell cannot do away from the home fixture).
        const std::int64_t step = increments(0.125);
        faultRow(QStringLiteral("following error (joint 2)"), [&] { m_h.rig().injectEncoderJump(1, step); }, QStringLiteral("following error"),
                 [&] { m_h.rig().injectEncoderJump(1, -step); }, QStringLiteral("0.125 rad step = %1 increments").arg(step));
    }

    void encoderJump()
    {
        const std::int64_t step = increments(0.5);
        faultRow(QStringLiteral("encoder jump (joint 4)"), [&] { m_h.rig().injectEncoderJump(3, step); }, QStringLiteral("encoder jump"),
                 [&] { m_h.rig().injectEncoderJump(3, -step); }, QStringLiteral("0.5 rad = %1 increments").arg(step));
    }
};

QTEST_GUILESS_MAIN(TestFaultMatrixDrives)
#include "test_fault_matrix_drives.moc"
