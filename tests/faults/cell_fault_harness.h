#pragma once
/// The live cell of the fault matrix: one VirtualCell running production at 150 mm/s, reused for
/// several faults in sequence (inject → safe state → recover() → resume() → a later pick), observed
/// against the rig's ground truth (belt set-point, valve, joint speeds, which part the cup holds)
/// and against the production database the cell writes.

#include "core/headless/virtual_cell.h"
#include "fault_matrix_table.h"

#include <QElapsedTimer>
#include <QStringList>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <utility>
#include <vector>

namespace faultmatrix {

using deltapick::cell::CellController;
using deltapick::cell::CellState;

/// The rig's ground truth about the safe state at one moment.
struct SafeSnapshot
{
    bool conveyorZero = false;  ///< the belt's set-point voltage is 0
    bool valveClosed = false;   ///< the suction valve is closed
    double maxJointSpeed = 0.0; ///< largest |joint speed| [rad/s] (of the joints that can be commanded)
    double toolSpeed = 0.0;     ///< [m/s]
};

/// How long a fault took to be made safe.
struct SafeTiming
{
    bool reached = false;
    double cellMs = std::nan("");  ///< injection → the cell in Fault or EStop [ms]
    double safeMs = std::nan("");  ///< injection → all of: cell Fault/EStop, belt set-point 0, valve closed, joints stopped [ms]
    double peakJointSpeed = 0.0;   ///< largest joint speed after the injection [rad/s]
    QString reason;                ///< the cell's stateReason when it faulted
    CellState state = CellState::Stopped;
};

class CellHarness
{
public:
    /// Joints slower than this count as stopped [rad/s] (the joint limit is 6.28 rad/s).
    static constexpr double kStoppedJointSpeed = 0.05;

    CellHarness() = default;
    CellHarness(const CellHarness &) = delete;
    CellHarness &operator=(const CellHarness &) = delete;
    ~CellHarness() { close(); }

    /// Opens the cell (production at 150 mm/s, 0.8 parts/s, endless) with its own calibration store
    /// and database in a temporary directory.
    bool open(std::uint64_t seed, QString *error)
    {
        deltapick::headless::VirtualCellOptions o;
        o.beltSpeed = 0.15;
        o.partRate = 0.8;
        o.seed = seed;
        o.calibrationDirectory = m_dir.path() + QStringLiteral("/calibration");
        o.databasePath = m_dir.path() + QStringLiteral("/production.sqlite");
        m_cell = std::make_unique<deltapick::headless::VirtualCell>(o);
        if (!m_cell->open(error))
            return false;
        CellController *c = m_cell->cell();
        QObject::connect(c, &CellController::stateChanged, &m_context, [this](CellState s, const QString &r) {
            m_transitions << QStringLiteral("%1: %2").arg(QLatin1String(deltapick::cell::cellStateName(s)), r);
            if (s == CellState::Fault || s == CellState::EStop)
                ++m_faultEpoch;
        });
        QObject::connect(c, &CellController::partDecided, &m_context, [this](const deltapick::cell::PartEvent &e) {
            ++m_decided;
            if (e.picked)
                ++m_picked;
            else
                ++m_misses[e.reason];
        });
        QObject::connect(c, &CellController::alarm, &m_context, [this](const QString &source, const QString &, const QString &message) {
            m_alarms << QStringLiteral("%1: %2").arg(source, message);
        });
        m_watch.setInterval(5);
        QObject::connect(&m_watch, &QTimer::timeout, &m_context, [this] { watchCup(); });
        m_watch.start();
        return true;
    }

    void close()
    {
        m_watch.stop();
        if (m_cell)
            m_cell->close();
        m_cell.reset();
    }

    [[nodiscard]] deltapick::headless::VirtualCell &vc() const { return *m_cell; }
    [[nodiscard]] CellController &cell() const { return *m_cell->cell(); }
    [[nodiscard]] deltapick::rig::VirtualRig &rig() const { return *m_cell->rig(); }
    [[nodiscard]] std::uint64_t picked() const { return m_picked; }
    [[nodiscard]] const std::map<QString, std::uint64_t> &misses() const { return m_misses; }
    [[nodiscard]] const QStringList &alarms() const { return m_alarms; }
    [[nodiscard]] const QStringList &transitions() const { return m_transitions; }

    /// Parts the cup took hold of again with no fault since its previous hold (rig ground truth, seen
    /// every 5 ms): a double pick. A part the fault made the cell let go of (the valve closes in the
    /// safe state) rides on and may be picked again after the recovery: that is a re-pick, counted
    /// apart.
    [[nodiscard]] std::uint64_t doublePicks() const { return m_doubleHolds; }
    [[nodiscard]] std::uint64_t repicksAfterFault() const { return m_repicks; }

    [[nodiscard]] bool waitForState(CellState state, int timeoutMs) const
    {
        return QTest::qWaitFor([&] { return cell().state() == state; }, timeoutMs);
    }

    /// start() and wait until Running. A start that faults (a host too loaded to keep the control
    /// cycle: following error on the first move) is recovered and resumed, at most twice; the faults
    /// are reported in `startFaults`.
    bool startProduction(QString *why)
    {
        cell().start();
        for (int attempt = 0; attempt < 3; ++attempt) {
            if (!QTest::qWaitFor([&] { return cell().state() == CellState::Running || faulted(); }, 40000))
                break;
            if (cell().state() == CellState::Running)
                return true;
            if (!faulted())
                break;
            m_startFaults << cell().stateReason();
            cell().recover();
            if (!waitForState(CellState::Paused, 20000))
                break;
            cell().resume();
        }
        *why = QStringLiteral("not running: %1; faults while starting: %2").arg(describeState(), m_startFaults.join(QStringLiteral("; ")));
        return false;
    }

    /// Faults met (and recovered) while starting production.
    [[nodiscard]] const QStringList &startFaults() const { return m_startFaults; }

    /// Waits for `n` more picks; false on timeout.
    bool waitForPicks(std::uint64_t n, int timeoutMs) const
    {
        const std::uint64_t target = m_picked + n;
        return QTest::qWaitFor([&] { return m_picked >= target; }, timeoutMs);
    }

    /// `uncommandable`: a joint whose drive does not listen (-1: none), left out of maxJointSpeed.
    [[nodiscard]] SafeSnapshot snapshot(int uncommandable = -1) const
    {
        SafeSnapshot s;
        const auto truth = rig().groundTruth();
        for (int j = 0; j < 4; ++j)
            if (j != uncommandable)
                s.maxJointSpeed = std::max(s.maxJointSpeed, std::abs(truth.mechanism.qd[j]));
        s.toolSpeed = truth.mechanism.toolVelocity.head<3>().norm();
        rig().withCell([&](deltapick::rig::CellWorld &w) {
            s.conveyorZero = w.conveyor().setPoint() == 0.0;
            s.valveClosed = !w.suction().valveOpen();
        });
        return s;
    }

    [[nodiscard]] bool faulted() const
    {
        return cell().state() == CellState::Fault || cell().state() == CellState::EStop;
    }

    /// Injects and measures the time to the safe state (polled every ~2 ms), at most `timeoutMs`.
    SafeTiming injectAndWaitSafe(const std::function<void()> &inject, int timeoutMs = 8000, int uncommandable = -1)
    {
        SafeTiming r;
        QElapsedTimer t;
        t.start();
        inject();
        while (t.elapsed() < timeoutMs) {
            const bool f = faulted();
            if (f && std::isnan(r.cellMs)) {
                r.cellMs = double(t.nsecsElapsed()) * 1e-6;
                r.reason = cell().stateReason();
                r.state = cell().state();
            }
            const SafeSnapshot s = snapshot(uncommandable);
            r.peakJointSpeed = std::max(r.peakJointSpeed, s.maxJointSpeed);
            if (f && s.conveyorZero && s.valveClosed && s.maxJointSpeed < kStoppedJointSpeed) {
                r.safeMs = double(t.nsecsElapsed()) * 1e-6;
                r.reached = true;
                break;
            }
            QTest::qWait(2);
        }
        return r;
    }

    /// recover() → Paused → resume() → Running → one more pick. "yes" or what did not happen. A fault
    /// other than the one being recovered from while resuming (on a host too loaded to keep the control
    /// cycle: a following error on the move back to the wait pose) is recovered again, at most 3 times,
    /// and kept in spuriousFaults() for the table.
    QString recoverAndResume()
    {
        for (int attempt = 0; attempt < 4; ++attempt) {
            cell().recover();
            if (!waitForState(CellState::Paused, 20000))
                return QStringLiteral("no: not paused after recover(): %1").arg(describeState());
            cell().resume();
            const std::uint64_t target = m_picked + 1;
            if (!QTest::qWaitFor([&] { return faulted() || (cell().state() == CellState::Running && m_picked >= target); }, 40000))
                return QStringLiteral("no: no pick within 40 s after resume(): %1").arg(describeState());
            if (!faulted())
                return QStringLiteral("yes");
            m_spurious << cell().stateReason();
        }
        return QStringLiteral("no: faulted again while resuming: %1").arg(describeState());
    }

    /// Brings a cell that faulted between rows back to Running (the fault is kept as spurious).
    QString ensureRunning()
    {
        if (cell().state() == CellState::Running)
            return QStringLiteral("yes");
        if (faulted()) {
            m_spurious << cell().stateReason();
            return recoverAndResume();
        }
        return waitForState(CellState::Running, 20000) ? QStringLiteral("yes") : describeState();
    }

    /// Faults that were not injected, met while resuming or between rows, oldest first.
    [[nodiscard]] const QStringList &spuriousFaults() const { return m_spurious; }

    [[nodiscard]] QString describeState() const
    {
        return QStringLiteral("%1 (%2)").arg(QLatin1String(deltapick::cell::cellStateName(cell().state())), cell().stateReason());
    }

    /// The database against the cell's own events and the rig: "yes: ..." or what differs.
    [[nodiscard]] QString dataCheck() const
    {
        auto *db = m_cell->database();
        if (!db)
            return QStringLiteral("no database");
        const auto st = db->statistics(m_cell->runId());
        const auto alarms = db->alarms(m_cell->runId(), 0, false);
        QStringList problems;
        if (std::uint64_t(st.picked) != m_picked)
            problems << QStringLiteral("DB picked %1 != cell %2").arg(st.picked).arg(m_picked);
        if (std::uint64_t(st.parts) != m_decided)
            problems << QStringLiteral("DB parts %1 != decided %2").arg(st.parts).arg(m_decided);
        if (alarms.size() != m_alarms.size())
            problems << QStringLiteral("DB alarms %1 != raised %2").arg(alarms.size()).arg(m_alarms.size());
        if (st.picked + st.missed != st.parts)
            problems << QStringLiteral("statistics: picked %1 + missed %2 != parts %3").arg(st.picked).arg(st.missed).arg(st.parts);
        if (doublePicks() != 0)
            problems << QStringLiteral("%1 double picks (ground truth)").arg(doublePicks());
        if (!problems.isEmpty())
            return QStringLiteral("NO: %1").arg(problems.join(QStringLiteral("; ")));
        return QStringLiteral("yes: DB %1 parts (%2 picked), %3 alarms, 0 double picks, %4 re-picked after a fault")
            .arg(st.parts).arg(st.picked).arg(alarms.size()).arg(m_repicks);
    }

    [[nodiscard]] deltapick::control::CycleStatistics motionStatistics() const
    {
        deltapick::control::CycleStatistics st;
        auto *c = m_cell->motion()->controller();
        QMetaObject::invokeMethod(c, [&st, c] { st = c->statistics(); }, Qt::BlockingQueuedConnection);
        return st;
    }

private:
    void watchCup()
    {
        std::uint64_t held = 0;
        rig().withCell([&](deltapick::rig::CellWorld &w) { held = w.suction().heldPart(); });
        if (held != 0 && held != m_lastHeld) {
            const auto it = m_holdEpoch.find(held);
            if (it != m_holdEpoch.end()) {
                if (it->second == m_faultEpoch)
                    ++m_doubleHolds;
                else
                    ++m_repicks;
            }
            m_holdEpoch[held] = m_faultEpoch;
        }
        m_lastHeld = held;
    }

    QObject m_context; ///< owns the connections; outlives nothing it observes (close() runs first)
    QTemporaryDir m_dir;
    std::unique_ptr<deltapick::headless::VirtualCell> m_cell;
    QTimer m_watch;
    std::uint64_t m_decided = 0;
    std::uint64_t m_picked = 0;
    std::map<QString, std::uint64_t> m_misses;
    QStringList m_alarms;
    QStringList m_transitions;
    QStringList m_startFaults;
    QStringList m_spurious;
    std::map<std::uint64_t, std::uint64_t> m_holdEpoch; ///< part id → fault epoch of its last hold
    std::uint64_t m_faultEpoch = 0;                     ///< faults and e-stops so far
    std::uint64_t m_doubleHolds = 0;
    std::uint64_t m_repicks = 0;
    std::uint64_t m_lastHeld = 0;
};

/// A row's verdict on the safe state, for the table and the assertion messages.
inline QString describe(const SafeTiming &t)
{
    return QStringLiteral("cell %1 after %2 ms, safe after %3 ms, peak joint speed %4 rad/s: %5")
        .arg(QLatin1String(deltapick::cell::cellStateName(t.state)))
        .arg(t.cellMs, 0, 'f', 0)
        .arg(t.safeMs, 0, 'f', 0)
        .arg(t.peakJointSpeed, 0, 'f', 2)
        .arg(t.reason);
}

} // namespace faultmatrix
