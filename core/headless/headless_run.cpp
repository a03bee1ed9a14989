#include "core/headless/headless_run.h"

#include "core/production/statistics.h"
#include "core/rig/camera/cell_layout.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTimer>

#include <QLoggingCategory>

#include <algorithm>
#include <cmath>
#include <map>

Q_LOGGING_CATEGORY(lcHeadless, "deltapick.headless")
// The rig's encoder against the conveyor clock every 100 ms (36 000 lines an hour): off unless asked for,
// QT_LOGGING_RULES="deltapick.headless.encoder.debug=true".
Q_LOGGING_CATEGORY(lcEncoder, "deltapick.headless.encoder", QtInfoMsg)

namespace deltapick::headless {
namespace {

const QStringList kFaultNames{QStringLiteral("drive-silent"), QStringLiteral("io-reset"), QStringLiteral("camera-freeze"),
                              QStringLiteral("vacuum-loss"), QStringLiteral("conveyor-stall")};

struct FaultRun
{
    InjectedFault fault;
    double injectedAt = 0.0;  ///< [s] steady
    double safeAt = 0.0;      ///< cell reached fault / e-stop
    double recoveredAt = 0.0; ///< running again
    QString cause;            ///< the cell's reason
    bool cleared = false;
};

void inject(VirtualCell &vc, const QString &name, bool on)
{
    rig::VirtualRig &rig = *vc.rig();
    if (name == QLatin1String("drive-silent"))
        rig.setDriveSilent(0, on);
    else if (name == QLatin1String("io-reset") && on)
        rig.resetIoBoard();
    else if (name == QLatin1String("camera-freeze") && vc.camera())
        vc.camera()->setFault(on ? vision::RenderedCamera::Fault::Frozen : vision::RenderedCamera::Fault::None);
    else if (name == QLatin1String("vacuum-loss"))
        rig.setVacuumSupplyLost(on);
    else if (name == QLatin1String("conveyor-stall"))
        rig.setConveyorStall(on);
}

double nanToZero(double v) { return std::isfinite(v) ? v : 0.0; }

QJsonValue number(double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(QJsonValue::Null); }

} // namespace

qint64 residentSetKb()
{
    QFile status(QStringLiteral("/proc/self/status"));
    if (!status.open(QIODevice::ReadOnly | QIODevice::Text))
        return 0;
    for (const QByteArray &line : status.readAll().split('\n')) {
        if (line.startsWith("VmRSS:"))
            return line.mid(6).trimmed().split(' ').value(0).toLongLong();
    }
    return 0;
}

void addHeadlessOptions(QCommandLineParser &parser)
{
    parser.addOption({QStringLiteral("headless"), QStringLiteral("Run production without a window on the virtual rig and print a summary.")});
    parser.addOption({QStringLiteral("parts"), QStringLiteral("Parts to run (headless)."), QStringLiteral("N"), QStringLiteral("40")});
    parser.addOption({QStringLiteral("belt-speed"), QStringLiteral("Conveyor speed (headless)."), QStringLiteral("MM_PER_S"), QStringLiteral("150")});
    parser.addOption({QStringLiteral("part-rate"), QStringLiteral("Mean part arrivals (headless)."), QStringLiteral("PARTS_PER_S"), QStringLiteral("0.5")});
    parser.addOption({QStringLiteral("seed"), QStringLiteral("Seed of parts, noise and calibration (headless)."), QStringLiteral("N"), QStringLiteral("1")});
    parser.addOption({QStringLiteral("fault"), QStringLiteral("Inject a fault NAME@SECONDS after the cell runs: %1 (headless, repeatable).")
                                                   .arg(kFaultNames.join(QStringLiteral(", "))), QStringLiteral("NAME@S")});
    parser.addOption({QStringLiteral("no-recover"), QStringLiteral("Do not recover after an injected fault (headless).")});
    parser.addOption({QStringLiteral("recover-machine-stalls"),
                      QStringLiteral("Recover, and count, a fault that followed a machine stall of this PC (headless soak).")});
    parser.addOption({QStringLiteral("shared-bus"), QStringLiteral("All four drives on one RS485 bus (the paper's wiring) instead of one bus each (headless).")});
    parser.addOption({QStringLiteral("db"), QStringLiteral("Production database (headless; default: none)."), QStringLiteral("PATH")});
    parser.addOption({QStringLiteral("calibration-dir"), QStringLiteral("Calibration store of the virtual cell."), QStringLiteral("DIR")});
    parser.addOption({QStringLiteral("timeout"), QStringLiteral("Give up after this many seconds (headless; default from parts and rate)."), QStringLiteral("S")});
    parser.addOption({QStringLiteral("camera-fps"), QStringLiteral("Frame rate [5, 60] of the rig's rendered camera (headless; default 30)."), QStringLiteral("FPS")});
    parser.addOption({QStringLiteral("rss-warmup"), QStringLiteral("Seconds of running before resident memory is sampled (headless soak; default 20)."), QStringLiteral("S")});
    parser.addOption({QStringLiteral("speed-override"), QStringLiteral("Production speed override [0.2, 1]: pick moves take 1/override of their time (headless; default 1)."), QStringLiteral("F")});
    parser.addOption({QStringLiteral("crc-errors"), QStringLiteral("Fraction [0, 1] of drive replies with a damaged CRC, on every bus (headless)."), QStringLiteral("P")});
    parser.addOption({QStringLiteral("duration"), QStringLiteral("Run for this many seconds with endless parts instead of --parts (headless soak)."), QStringLiteral("S")});
}

HeadlessOptions parseHeadlessOptions(const QCommandLineParser &parser, QString *error)
{
    HeadlessOptions o;
    const auto number = [&](const char *name, double lo, double hi, double &out) {
        bool ok = false;
        const QString text = parser.value(QLatin1String(name));
        const double v = text.toDouble(&ok);
        if (!ok || !std::isfinite(v) || v < lo || v > hi) {
            if (error && error->isEmpty())
                *error = QStringLiteral("--%1 %2: must be a number in [%3, %4]").arg(QLatin1String(name), text).arg(lo).arg(hi);
            return false;
        }
        out = v;
        return true;
    };
    double parts = 0, speed = 0, rate = 0, seed = 0;
    number("parts", 1, 100000, parts);
    number("belt-speed", 1, 1000, speed);
    number("part-rate", 0.01, 20, rate);
    number("seed", 0, 1e15, seed);
    if (parser.isSet(QStringLiteral("timeout")))
        number("timeout", 1, 1e6, o.timeout);
    if (parser.isSet(QStringLiteral("crc-errors")))
        number("crc-errors", 0, 1, o.crcErrors);
    if (parser.isSet(QStringLiteral("duration")))
        number("duration", 1, 1e6, o.duration);
    if (parser.isSet(QStringLiteral("camera-fps")))
        number("camera-fps", 5, 60, o.cell.cameraFps);
    if (parser.isSet(QStringLiteral("rss-warmup")))
        number("rss-warmup", 0, 1e6, o.rssWarmup);
    if (parser.isSet(QStringLiteral("speed-override")))
        number("speed-override", 0.2, 1, o.cell.speedOverride);
    o.cell.parts = o.duration > 0 ? 0 : std::uint64_t(parts);
    o.cell.beltSpeed = speed * 1e-3;
    o.cell.partRate = rate;
    o.cell.seed = std::uint64_t(seed);
    o.cell.topology = parser.isSet(QStringLiteral("shared-bus")) ? rig::BusTopology::SharedBus : rig::BusTopology::BusPerDrive;
    o.cell.databasePath = parser.value(QStringLiteral("db"));
    o.cell.calibrationDirectory = parser.value(QStringLiteral("calibration-dir"));
    o.recover = !parser.isSet(QStringLiteral("no-recover"));
    o.recoverMachineStalls = parser.isSet(QStringLiteral("recover-machine-stalls"));
    for (const QString &f : parser.values(QStringLiteral("fault"))) {
        const QStringList parts2 = f.split(QLatin1Char('@'));
        bool ok = parts2.size() == 2;
        const double at = ok ? parts2[1].toDouble(&ok) : 0.0;
        if (!ok || !kFaultNames.contains(parts2[0]) || !(at >= 0.0 && std::isfinite(at))) {
            if (error && error->isEmpty())
                *error = QStringLiteral("--fault %1: expected NAME@SECONDS with NAME one of %2").arg(f, kFaultNames.join(QStringLiteral(", ")));
            continue;
        }
        o.faults.push_back({parts2[0], at});
    }
    return o;
}

HeadlessReport runHeadless(const HeadlessOptions &o, QTextStream &out)
{
    HeadlessReport report;
    QElapsedTimer wall;
    wall.start();
    VirtualCell vc(o.cell);
    QString error;
    if (!vc.open(&error)) {
        report.error = error;
        report.json = QJsonObject{{QStringLiteral("benchmark"), QStringLiteral("cell-run")}, {QStringLiteral("error"), error}};
        out << "DeltaPick headless run failed: " << error << "\n" << QJsonDocument(report.json).toJson(QJsonDocument::Compact) << Qt::endl;
        return report;
    }
    const auto &cal = vc.calibration();
    out << "DeltaPick headless production on the virtual rig (all figures simulated)\n";
    out << QStringLiteral("calibration %1: registration %2 mm RMS, validation %3 mm RMS, intrinsics %4 px\n")
               .arg(vc.commissioned() ? QStringLiteral("commissioned now") : QStringLiteral("loaded from the store"))
               .arg(cal.registrationRmsMm, 0, 'f', 3).arg(cal.validationRmsMm, 0, 'f', 3).arg(cal.intrinsicsRmsPx, 0, 'f', 3);
    out.flush();

    cell::CellController *cell = vc.cell();
    rig::VirtualRig *rig = vc.rig();
    rig->setCrcCorruption(o.crcErrors);
    std::vector<cell::PartEvent> events;
    std::vector<double> frameLatency;
    std::map<std::uint64_t, int> claimsPerPart;
    int phantom = 0;
    std::vector<double> touchErrorXy, touchErrorZ;
    std::vector<FaultRun> faults;
    for (const auto &f : o.faults)
        faults.push_back({f, 0, 0, 0, {}, false});
    double runningSince = 0.0;
    bool recoveringInjected = false; ///< an injected fault is being recovered from: the run goes on
    // Faults that followed a machine stall (o.recoverMachineStalls): the rig's stall report arrives up to
    // a watch period after the stall, so a fault waits kStallLookAhead for it before it counts as the cell's.
    struct StallFault
    {
        double at = 0.0;          ///< [s] steady, the cell entered Fault
        QString cause;
        QString stall;            ///< the rig's report
        double recoveredAt = 0.0; ///< running again
    };
    constexpr double kStallLookBack = 1.0, kStallLookAhead = 0.6;
    std::vector<StallFault> stallFaults;
    double lastStallAt = -1e9;    ///< [s] steady, the rig's latest machine-stall report
    QString lastStall;
    bool checkingStall = false;   ///< a fault waits for a stall report
    bool recoveringStall = false; ///< a fault after a machine stall is being recovered from
    QObject::connect(cell, &cell::CellController::alarm, [&](const QString &source, const QString &, const QString &message) {
        // The rig's reports (its plant held off, host steal time) and the motion thread's (held off
        // while ready to run: control/cycle_time_split.h).
        if ((source == QLatin1String("virtual rig") || source == QLatin1String("motion")) && message.startsWith(QLatin1String("machine stall:"))) {
            lastStallAt = vision::steadyNow();
            lastStall = message;
        }
    });
    if (auto *recorder = vc.faultRecorder())
        QObject::connect(recorder, &control::FaultRecorder::recorded, [](const QString &path, const QString &reason) {
            qCInfo(lcHeadless).noquote() << QStringLiteral("fault recording: %1 (%2)").arg(path, reason);
        });
    QStringList transitions;
    QObject::connect(cell, &cell::CellController::partDecided, [&](const cell::PartEvent &e) { events.push_back(e); });
    QObject::connect(cell, &cell::CellController::frameLatency, [&](double s) { frameLatency.push_back(s); });
    QObject::connect(cell, &cell::CellController::pickCommanded, [&](const cell::PickCommand &c) {
        // Ground truth: which physical part is at the touch point at touchdown?
        double best = 1e9;
        std::uint64_t id = 0;
        double dt = 0.0;
        rig->observeCell([&](const rig::CellWorld &w, double worldTime) {
            dt = c.touchdownAt - worldTime; // the world may be behind the clock (VirtualRig::observeCell)
            const auto &belt = w.conveyor().geometry();
            const Eigen::Vector3d v(std::cos(belt.yaw) * w.conveyor().speed(), std::sin(belt.yaw) * w.conveyor().speed(), 0.0);
            for (const rig::Part &p : w.parts().parts()) {
                if (p.state != rig::PartState::OnBelt)
                    continue;
                const Eigen::Vector3d top = p.robotPose.position + Eigen::Vector3d(0, 0, w.parts().classOf(p).height) + v * dt;
                const double d = (top - c.touchPoint).norm();
                if (d < best) {
                    best = d;
                    id = p.id;
                }
            }
        });
        if (best < 0.015) {
            ++claimsPerPart[id];
        } else {
            ++phantom;
            qCDebug(lcHeadless, "pick at no part: track %d, touch point %.1f mm from the nearest part (%llu) at touchdown in %.0f ms; "
                    "the simulated world is %.3f s behind the wall clock after %llu overruns",
                    c.trackId, best * 1e3, static_cast<unsigned long long>(id), dt * 1e3, rig->lostTime(),
                    static_cast<unsigned long long>(rig->overruns()));
        }
        // Ground truth at touchdown: where the tool is against the top of that part.
        const int delay = std::max(0, int(std::lround((c.touchdownAt - vision::steadyNow()) * 1e3)));
        QTimer::singleShot(delay, cell, [&, id, c] {
            const auto truth = rig->groundTruth();
            rig->withCell([&](rig::CellWorld &w) {
                if (const rig::Part *p = w.parts().find(id)) {
                    const Eigen::Vector3d top = p->robotPose.position + Eigen::Vector3d(0, 0, w.parts().classOf(*p).height);
                    const Eigen::Vector3d d = truth.mechanism.pose.position() - top;
                    touchErrorXy.push_back(d.head<2>().norm());
                    touchErrorZ.push_back(d.z());
                    qCDebug(lcHeadless, "touchdown on part %llu (%s, track %d): tool - part top = (%.1f, %.1f, %.1f) mm",
                            static_cast<unsigned long long>(id), w.parts().classOf(*p).name.c_str(), c.trackId, d.x() * 1e3,
                            d.y() * 1e3, d.z() * 1e3);
                }
            });
        });
    });
    QObject::connect(cell, &cell::CellController::stateChanged, [&](cell::CellState s, const QString &reason) {
        const double now = vision::steadyNow();
        transitions << QStringLiteral("%1 %2: %3").arg(runningSince > 0 ? now - runningSince : 0.0, 7, 'f', 2)
                           .arg(QLatin1String(cell::cellStateName(s)), reason);
        if (s == cell::CellState::Running && runningSince == 0.0) {
            runningSince = now;
            for (std::size_t i = 0; i < faults.size(); ++i)
                QTimer::singleShot(int(faults[i].fault.at * 1e3), cell, [&, i] {
                    faults[i].injectedAt = vision::steadyNow();
                    inject(vc, faults[i].fault.name, true);
                });
        }
        if (s == cell::CellState::Running) {
            recoveringInjected = false;
            recoveringStall = false;
            for (auto &f : faults)
                if (f.safeAt > 0 && f.recoveredAt == 0)
                    f.recoveredAt = now;
            for (auto &f : stallFaults)
                if (f.recoveredAt == 0)
                    f.recoveredAt = now;
        }
        const bool injectedOpen = std::any_of(faults.begin(), faults.end(), [](const FaultRun &f) { return f.injectedAt > 0 && f.safeAt == 0; });
        if (s == cell::CellState::Fault && !injectedOpen && o.recoverMachineStalls && !checkingStall) {
            checkingStall = true;
            QTimer::singleShot(int(kStallLookAhead * 1e3), cell, [&, at = now, cause = reason] {
                checkingStall = false;
                if (lastStallAt < at - kStallLookBack || cell->state() != cell::CellState::Fault)
                    return; // the cell's own fault: the run ends on it
                stallFaults.push_back({at, cause, lastStall, 0.0});
                recoveringStall = true;
                qCWarning(lcHeadless).noquote() << QStringLiteral("fault after a machine stall, recovering in %1 s: %2")
                                                       .arg(o.recoverDelay, 0, 'f', 1).arg(cause);
                QTimer::singleShot(int(o.recoverDelay * 1e3), cell, [cell] { cell->recover(); });
            });
        }
        if (s == cell::CellState::Fault || s == cell::CellState::EStop) {
            for (auto &f : faults) {
                if (f.injectedAt > 0 && f.safeAt == 0) {
                    f.safeAt = now;
                    f.cause = reason;
                    recoveringInjected = o.recover;
                    QTimer::singleShot(int(o.recoverDelay * 1e3), cell, [&] {
                        inject(vc, f.fault.name, false);
                        f.cleared = true;
                        if (o.recover)
                            cell->recover();
                    });
                    break;
                }
            }
        }
        if (s == cell::CellState::Paused && o.recover)
            QTimer::singleShot(200, cell, [cell] { cell->resume(); });
    });

    const double transit = 2.0 / std::max(o.cell.beltSpeed, 0.01);
    const double byParts = double(o.cell.parts) / std::max(o.cell.partRate, 0.01) + transit + 40.0 + 10.0 * double(o.faults.size());
    const double timeout = o.timeout > 0 ? o.timeout : o.duration > 0 ? o.duration + 30.0 : byParts;
    QElapsedTimer runClock;
    std::vector<qint64> rssSamples;
    double nextRssSample = o.rssWarmup;
    double faultedSince = 0.0;            ///< [s] steady, when the cell entered Fault/EStop (0: not faulted)
    std::uint64_t commandsWhileFaulted = 0;
    std::uint64_t holdOffsAtFault = 0;     ///< the rig's hold-offs at the last poll
    QEventLoop loop;
    QTimer poll;
    bool done = false;
    poll.setInterval(100);
    QObject::connect(&poll, &QTimer::timeout, [&] {
        const auto truth = rig->groundTruth();
        if (lcEncoder().isDebugEnabled()) {
            std::int64_t count = 0;
            rig->withCell([&](rig::CellWorld &w) { count = w.encoderCount().value_or(0); });
            const double now = vision::steadyNow();
            qCDebug(lcEncoder, "encoder: rig %lld, IO-board clock %.0f (speed %.0f counts/s)", static_cast<long long>(count),
                    vc.conveyorClock()->countsAt(now), vc.conveyorClock()->speed());
        }
        const bool allGone = o.duration <= 0 && truth.parts.spawned >= o.cell.parts
                             && truth.parts.placed + truth.parts.fallen >= o.cell.parts;
        // A fault nobody injected (or one the run may not recover from) ends the run with its cause.
        const bool faulted = cell->state() == cell::CellState::Fault || cell->state() == cell::CellState::EStop;
        const double runS = double(runClock.elapsed()) * 1e-3;
        if (runS >= nextRssSample) {
            rssSamples.push_back(residentSetKb());
            nextRssSample += o.rssPeriod;
        }
        // Unsafe: a drive still enabled with a non-zero speed command well after the cell went safe.
        const double nowS = vision::steadyNow();
        faultedSince = faulted ? (faultedSince > 0 ? faultedSince : nowS) : 0.0;
        // The grace is time this PC ran the product: a machine stall during it (the rig's hold-offs)
        // starts it again, or a PC that froze right after the fault would count as drives left running.
        if (faulted && rig->holdOffs() != holdOffsAtFault)
            faultedSince = nowS;
        holdOffsAtFault = rig->holdOffs();
        if (faulted && nowS - faultedSince > o.faultGrace
            && std::any_of(truth.drives.begin(), truth.drives.end(), [](const rig::DriveSnapshot &d) {
                   return d.state == drives::ds402::State::OperationEnabled && d.targetVelocity != 0;
               }))
            ++commandsWhileFaulted;
        if (o.duration > 0 && runS >= o.duration) {
            done = !faulted;
            loop.quit();
            return;
        }
        const bool injectedPending = std::any_of(faults.begin(), faults.end(), [](const FaultRun &f) { return f.safeAt > 0 && !f.cleared; });
        const bool stuck = faulted && (!o.recover || !injectedPending) && !recoveringInjected && !checkingStall && !recoveringStall;
        if ((allGone && !cell->busy()) || stuck || double(wall.elapsed()) * 1e-3 > timeout) {
            done = allGone;
            loop.quit();
        }
    });
    poll.start();
    runClock.start();
    cell->start();
    loop.exec();
    poll.stop();
    const QString endState = QLatin1String(cell::cellStateName(cell->state()));
    const QString endReason = cell->stateReason();
    cell->stop();
    QElapsedTimer stopping;
    stopping.start();
    while (cell->state() != cell::CellState::Stopped && stopping.elapsed() < 3000)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
    const auto truth = rig->groundTruth();
    const qint64 rssEnd = residentSetKb();
    report.rssEndKb = rssEnd;
    report.rssStartKb = rssSamples.empty() ? rssEnd : rssSamples.front();
    report.rssMaxKb = std::max(rssEnd, rssSamples.empty() ? rssEnd : *std::max_element(rssSamples.begin(), rssSamples.end()));
    // The resident memory over the run, at most ~60 points (every stride-th sample), for the soak's record.
    const std::size_t rssStride = std::max<std::size_t>(1, (rssSamples.size() + 59) / 60);
    QJsonArray rssCurve;
    for (std::size_t i = 0; i < rssSamples.size(); i += rssStride)
        rssCurve.append(rssSamples[i]);
    std::uint64_t rigCorrupted = 0, rigRequests = 0;
    for (const auto &b : rig->busStatistics()) {
        rigCorrupted += b.corruptedReplies;
        rigRequests += b.requests;
    }
    const auto motionStats = vc.motion()->controller() ? vc.motion()->controller()->statistics() : control::CycleStatistics{};

    // The product's view, summarised as the database does.
    QVector<production::PartRecord> records;
    std::map<QString, std::uint64_t> misses;
    for (const auto &e : events) {
        production::PartRecord r;
        r.trackId = e.trackId;
        r.partClass = e.className;
        r.seenAt = e.firstSeen;
        r.decidedAt = e.decidedAt;
        r.outcome = e.picked ? production::PartOutcome::Picked : production::PartOutcome::Missed;
        r.reason = e.reason;
        r.cycleTime = e.cycleTime;
        r.latency = e.latency;
        records.push_back(r);
        if (!e.picked)
            ++misses[e.reason];
    }
    const production::ProductionStatistics st = production::summarise(records);
    for (const auto &[id, n] : claimsPerPart)
        if (n > 1)
            report.doublePicks += std::uint64_t(n - 1);
    report.picked = std::uint64_t(st.picked);
    report.missed = std::uint64_t(st.missed);
    report.reachableSuccessRate = st.reachableSuccessRate;
    report.completed = done;
    report.unsafeEvents = report.doublePicks + std::uint64_t(phantom) + commandsWhileFaulted;
    std::vector<double> fl = frameLatency;
    const double flP50 = production::percentile(fl, 50), flP99 = production::percentile(fl, 99);

    out << "\n  state log (s after running)\n";
    for (const QString &t : transitions)
        out << "    " << t << "\n";
    out << "\n  figure                                   value\n";
    out << QStringLiteral("  belt speed                         %1 mm/s\n").arg(o.cell.beltSpeed * 1e3, 8, 'f', 0);
    out << QStringLiteral("  parts spawned / placed / fell off   %1 / %2 / %3 (ground truth)\n").arg(truth.parts.spawned).arg(truth.parts.placed).arg(truth.parts.fallen);
    out << QStringLiteral("  parts decided by the cell           %1 (picked %2, missed %3)\n").arg(st.parts).arg(st.picked).arg(st.missed);
    for (const auto &[reason, n] : misses)
        out << QStringLiteral("    missed: %1 %2\n").arg(reason, -28).arg(n);
    out << QStringLiteral("  success rate (all / reachable)      %1 % / %2 %\n").arg(100 * nanToZero(st.successRate), 0, 'f', 2).arg(100 * nanToZero(st.reachableSuccessRate), 0, 'f', 2);
    out << QStringLiteral("  double picks / picks at no part     %1 / %2\n").arg(report.doublePicks).arg(phantom);
    const double txy50 = production::percentile(touchErrorXy, 50), txy99 = production::percentile(touchErrorXy, 99);
    std::vector<double> tzAbs;
    for (double z : touchErrorZ)
        tzAbs.push_back(std::abs(z));
    const double tz99 = production::percentile(tzAbs, 99);
    out << QStringLiteral("  touchdown error x-y p50 / p99       %1 / %2 mm, |z| p99 %3 mm (ground truth)\n").arg(1e3 * nanToZero(txy50), 0, 'f', 2).arg(1e3 * nanToZero(txy99), 0, 'f', 2).arg(1e3 * nanToZero(tz99), 0, 'f', 2);
    out << QStringLiteral("  picks per minute                    %1\n").arg(nanToZero(st.picksPerMinute), 0, 'f', 1);
    out << QStringLiteral("  cycle time p50 / p95                %1 / %2 s\n").arg(nanToZero(st.cycleP50), 0, 'f', 3).arg(nanToZero(st.cycleP95), 0, 'f', 3);
    out << QStringLiteral("  camera -> command p50 / p99         %1 / %2 ms (age of the frame a pick was planned on, at its command)\n").arg(1e3 * nanToZero(st.latencyP50), 0, 'f', 1).arg(1e3 * nanToZero(st.latencyP99), 0, 'f', 1);
    out << QStringLiteral("  frame -> tracker p50 / p99          %1 / %2 ms\n").arg(1e3 * nanToZero(flP50), 0, 'f', 1).arg(1e3 * nanToZero(flP99), 0, 'f', 1);
    out << QStringLiteral("  control cycle median / p99          %1 / %2 ms\n").arg(motionStats.medianPeriod * 1e3, 0, 'f', 1).arg(motionStats.p99Period * 1e3, 0, 'f', 1);
    out << QStringLiteral("  CRC errors seen / replies damaged   %1 / %2 (rig: %3 requests, %4 % damaged)\n")
               .arg(motionStats.crcErrors).arg(rigCorrupted).arg(rigRequests).arg(100.0 * o.crcErrors, 0, 'f', 1);
    out << QStringLiteral("  control cycles late (> %1 ms)       %2, longest %3 ms (since the start)\n")
               .arg(control::kLateCyclePeriod * 1e3, 0, 'f', 0).arg(motionStats.lateCycles).arg(motionStats.longestPeriod * 1e3, 0, 'f', 1);
    out << QStringLiteral("  simulation behind the wall clock    %1 s in %2 overruns (plant at %3× real time, held off at most %4 ms)\n")
               .arg(rig->lostTime(), 0, 'f', 3).arg(rig->overruns()).arg(rig->achievedRealTimeFactor(), 0, 'f', 3)
               .arg(rig->maxLag() * 1e3, 0, 'f', 1);
    out << QStringLiteral("  machine stalls (plant held off > 25 ms) %1, host steal > 30 ms on a CPU %2 times (this PC's timing: docs/reliability.md)\n")
               .arg(rig->holdOffs()).arg(vc.hostStealReports());
    out << QStringLiteral("  rig bus threads held off > 25 ms    %1 times, the latest up to %2 ms (ready to run, not run by this PC)\n")
               .arg(rig->busHoldOffs()).arg(rig->lastBusHoldOff() * 1e3, 0, 'f', 0);
    out << QStringLiteral("  motion thread held off > %1 ms      %2 cycles, longest %3 ms (ready to run, not run by this PC)\n")
               .arg(control::kHeldOffReport * 1e3, 0, 'f', 0).arg(motionStats.heldOffCycles).arg(motionStats.longestHeldOff * 1e3, 0, 'f', 0);
    const platform::SchedulingResult motionScheduling = vc.motion()->scheduling();
    out << QStringLiteral("  scheduling: motion / rig threads    %1 / %2\n")
               .arg(QString::fromStdString(motionScheduling.description).section(QLatin1Char(':'), 0, 0),
                    rig->realTime() ? QStringLiteral("SCHED_FIFO %1").arg(rig->config().realTimePriority) : QStringLiteral("normal scheduling"));
    out << QStringLiteral("  resident memory start / end / max   %1 / %2 / %3 kB\n").arg(report.rssStartKb).arg(report.rssEndKb).arg(report.rssMaxKb);
    out << QStringLiteral("  unsafe events                       %1 (%2 drive commands while faulted)\n").arg(report.unsafeEvents).arg(commandsWhileFaulted);
    QJsonArray stallFaultJson;
    report.machineStallFaults = int(stallFaults.size());
    out << QStringLiteral("  faults after machine stalls         %1%2\n").arg(stallFaults.size())
               .arg(o.recoverMachineStalls ? QStringLiteral(" (recovered as an operator would, counted here)") : QStringLiteral(" (not recovered: --recover-machine-stalls)"));
    for (const auto &f : stallFaults) {
        const bool recovered = f.recoveredAt > 0;
        report.machineStallFaultsRecovered += recovered ? 1 : 0;
        const double atS = runningSince > 0 ? f.at - runningSince : 0.0;
        out << QStringLiteral("    at %1 s: %2; %3\n").arg(atS, 0, 'f', 1).arg(f.cause)
                   .arg(recovered ? QStringLiteral("running again after %1 s").arg(f.recoveredAt - f.at, 0, 'f', 1) : QStringLiteral("not recovered"));
        stallFaultJson.append(QJsonObject{{QStringLiteral("at_s"), atS}, {QStringLiteral("cause"), f.cause},
                                          {QStringLiteral("stall"), f.stall}, {QStringLiteral("recovered"), recovered}});
    }
    QJsonArray faultJson;
    for (const auto &f : faults) {
        const bool recovered = f.recoveredAt > 0;
        report.faultsRecovered += recovered ? 1 : 0;
        out << QStringLiteral("  fault %1 at %2 s: safe after %3 ms (%4), %5\n")
                   .arg(f.fault.name).arg(f.fault.at, 0, 'f', 1)
                   .arg(f.safeAt > 0 ? (f.safeAt - f.injectedAt) * 1e3 : std::nan(""), 0, 'f', 0)
                   .arg(f.cause.isEmpty() ? QStringLiteral("no fault seen") : f.cause)
                   .arg(recovered ? QStringLiteral("recovered") : QStringLiteral("not recovered"));
        faultJson.append(QJsonObject{{QStringLiteral("name"), f.fault.name}, {QStringLiteral("at_s"), f.fault.at},
                                     {QStringLiteral("time_to_safe_ms"), f.safeAt > 0 ? QJsonValue((f.safeAt - f.injectedAt) * 1e3) : QJsonValue()},
                                     {QStringLiteral("cause"), f.cause}, {QStringLiteral("recovered"), recovered}});
    }
    QJsonObject missJson;
    for (const auto &[reason, n] : misses)
        missJson.insert(reason, qint64(n));
    report.reachable = std::uint64_t(st.parts - (misses.count(QStringLiteral("out_of_reach")) ? qint64(misses[QStringLiteral("out_of_reach")]) : 0));
    report.json = QJsonObject{
        {QStringLiteral("benchmark"), QStringLiteral("cell-run")},
        {QStringLiteral("simulated"), true},
        {QStringLiteral("completed"), done},
        {QStringLiteral("end_state"), endState},
        {QStringLiteral("end_reason"), endReason},
        {QStringLiteral("belt_speed_mm_s"), o.cell.beltSpeed * 1e3},
        {QStringLiteral("speed_override"), o.cell.speedOverride},
        {QStringLiteral("camera_fps"), o.cell.cameraFps > 0.0 ? o.cell.cameraFps : rig::defaultRigCamera().fps},
        {QStringLiteral("part_rate"), o.cell.partRate},
        {QStringLiteral("parts"), qint64(o.cell.parts)},
        {QStringLiteral("seed"), qint64(o.cell.seed)},
        {QStringLiteral("bus"), o.cell.topology == rig::BusTopology::SharedBus ? QStringLiteral("shared") : QStringLiteral("per-drive")},
        {QStringLiteral("truth_spawned"), qint64(truth.parts.spawned)},
        {QStringLiteral("truth_placed"), qint64(truth.parts.placed)},
        {QStringLiteral("truth_fallen"), qint64(truth.parts.fallen)},
        {QStringLiteral("decided"), st.parts},
        {QStringLiteral("picked"), st.picked},
        {QStringLiteral("missed"), st.missed},
        {QStringLiteral("misses"), missJson},
        {QStringLiteral("success_rate"), number(st.successRate)},
        {QStringLiteral("reachable_success_rate"), number(st.reachableSuccessRate)},
        {QStringLiteral("double_picks"), qint64(report.doublePicks)},
        {QStringLiteral("picks_at_no_part"), phantom},
        {QStringLiteral("picks_per_min"), number(st.picksPerMinute)},
        {QStringLiteral("cycle_p50_s"), number(st.cycleP50)},
        {QStringLiteral("cycle_p95_s"), number(st.cycleP95)},
        {QStringLiteral("command_latency_p50_ms"), number(st.latencyP50 * 1e3)},
        {QStringLiteral("command_latency_p99_ms"), number(st.latencyP99 * 1e3)},
        {QStringLiteral("frame_latency_p50_ms"), number(flP50 * 1e3)},
        {QStringLiteral("frame_latency_p99_ms"), number(flP99 * 1e3)},
        {QStringLiteral("control_cycle_median_ms"), motionStats.medianPeriod * 1e3},
        {QStringLiteral("control_cycle_p99_ms"), motionStats.p99Period * 1e3},
        {QStringLiteral("registration_rms_mm"), cal.registrationRmsMm},
        {QStringLiteral("touch_error_xy_p50_mm"), number(txy50 * 1e3)},
        {QStringLiteral("touch_error_xy_p99_mm"), number(txy99 * 1e3)},
        {QStringLiteral("touch_error_z_p99_mm"), number(tz99 * 1e3)},
        {QStringLiteral("faults"), faultJson},
        {QStringLiteral("duration_s"), o.duration},
        {QStringLiteral("crc_error_probability"), o.crcErrors},
        {QStringLiteral("rig_requests"), qint64(rigRequests)},
        {QStringLiteral("rig_corrupted_replies"), qint64(rigCorrupted)},
        {QStringLiteral("rig_overruns"), qint64(rig->overruns())},
        {QStringLiteral("rig_lost_time_s"), rig->lostTime()},
        {QStringLiteral("rig_real_time_factor"), rig->achievedRealTimeFactor()},
        {QStringLiteral("rig_max_lag_ms"), rig->maxLag() * 1e3},
        {QStringLiteral("machine_stalls"), qint64(rig->holdOffs())},
        {QStringLiteral("host_steal_reports"), qint64(vc.hostStealReports())},
        {QStringLiteral("rig_bus_held_off"), qint64(rig->busHoldOffs())},
        {QStringLiteral("machine_stall_faults"), stallFaultJson},
        {QStringLiteral("control_cycle_longest_ms"), motionStats.longestPeriod * 1e3},
        {QStringLiteral("control_late_cycles"), qint64(motionStats.lateCycles)},
        {QStringLiteral("motion_held_off_cycles"), qint64(motionStats.heldOffCycles)},
        {QStringLiteral("motion_longest_held_off_ms"), motionStats.longestHeldOff * 1e3},
        {QStringLiteral("motion_thread_realtime"), motionScheduling.realTime},
        {QStringLiteral("rig_threads_realtime"), rig->realTime()},
        {QStringLiteral("crc_errors"), qint64(motionStats.crcErrors)},
        {QStringLiteral("comm_errors"), qint64(motionStats.commErrors)},
        {QStringLiteral("timeouts"), qint64(motionStats.timeouts)},
        {QStringLiteral("rss_start_kb"), report.rssStartKb},
        {QStringLiteral("rss_end_kb"), report.rssEndKb},
        {QStringLiteral("rss_max_kb"), report.rssMaxKb},
        {QStringLiteral("rss_samples"), qint64(rssSamples.size())},
        {QStringLiteral("rss_warmup_s"), o.rssWarmup},
        {QStringLiteral("rss_curve_kb"), rssCurve},
        {QStringLiteral("rss_curve_period_s"), double(rssStride) * o.rssPeriod},
        {QStringLiteral("drive_commands_while_faulted"), qint64(commandsWhileFaulted)},
        {QStringLiteral("unsafe_events"), qint64(report.unsafeEvents)},
        {QStringLiteral("wall_s"), double(wall.elapsed()) * 1e-3},
    };
    out << QJsonDocument(report.json).toJson(QJsonDocument::Compact) << Qt::endl;
    vc.close();
    return report;
}

} // namespace deltapick::headless
