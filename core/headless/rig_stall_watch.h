#pragma once
/// Tells when this PC did not run the virtual rig's plant thread on time ("machine stall").
///
/// The plant thread is the rig's highest-priority thread (SCHED_FIFO 40 where allowed) and shares only
/// priority-inheriting locks, so when it is held off for more than 25 ms the whole PC (or, in a virtual
/// machine, its host) has stopped running it. The simulated drives then run on their last commands for
/// that long, as real drives do while a PC freezes, and the motion controller may rightly stop on a
/// following error or a drive's communication watchdog. The watch says so, at the time, in words an
/// operator and a test log can tell from a fault of the cell: a warning on the "deltapick.rig" logging
/// category that starts with "machine stall:" (tests/run-retrying-machine-stalls.sh looks for it), and
/// the stalled() signal, which the virtual cell raises as an alarm.
///
/// The rig's drive bus threads (SCHED_FIFO too) count the times they were ready to answer and not run
/// for more than 25 ms (RtuBusServer::holdOffs()); those are reported the same way ("machine stall: this
/// PC did not run a drive bus thread ...").
///
/// In a virtual machine the host can also hold off one virtual CPU while the other runs the plant on
/// time: the product's threads on the first stop, the rig does not see it. The kernel counts that time
/// as steal time (/proc/stat). More than 30 ms of it on one CPU between two checks is reported the same
/// way ("machine stall: the host took ...").
#include <QObject>
#include <QString>
#include <QTimer>

#include <QByteArray>

#include <cstdint>
#include <vector>

namespace deltapick::rig {
class VirtualRig;
}

namespace deltapick::headless {

class RigStallWatch final : public QObject
{
    Q_OBJECT
public:
    /// Watches `rig` (which must outlive the watch or be stopped first) every 250 ms from the event loop.
    explicit RigStallWatch(const rig::VirtualRig &rig, QObject *parent = nullptr);

    /// Reports hold-offs not reported yet, now (call before stopping the rig: it forgets them).
    void check();
    /// Hold-offs of the plant reported so far.
    [[nodiscard]] std::uint64_t reported() const { return m_reported; }
    /// Reports of steal time beyond the threshold so far.
    [[nodiscard]] std::uint64_t stealReports() const { return m_stealReports; }
    /// [ms] of steal time on one CPU between two checks that is reported.
    static constexpr double kStealReportMs = 30.0;

    /// Steal time per CPU ("cpuN" lines, 8th value) of /proc/stat's text, in clock ticks; empty if none.
    [[nodiscard]] static std::vector<std::uint64_t> parseStealTicks(const QByteArray &procStat);

    /// The operator message of one report, e.g. for a hold-off of 0.143 s.
    [[nodiscard]] static QString message(std::uint64_t newHoldOffs, double longest, bool realTime);
    /// The operator message of bus-thread hold-offs, the latest `longest` [s] long.
    [[nodiscard]] static QString busMessage(std::uint64_t newHoldOffs, double longest);
    /// The report of `ms` of steal time on CPU `cpu` within `windowMs`.
    [[nodiscard]] static QString stealMessage(int cpu, double ms, double windowMs);

signals:
    /// `newHoldOffs` more hold-offs since the last report, the latest `longest` [s] long; or, with
    /// newHoldOffs 0, `longest` [s] of steal time on one CPU.
    void stalled(std::uint64_t newHoldOffs, double longest, const QString &message);

private:
    void checkSteal();

    const rig::VirtualRig &m_rig;
    QTimer m_timer;
    std::uint64_t m_reported = 0;
    std::uint64_t m_reportedBus = 0;
    std::uint64_t m_stealReports = 0;
    std::vector<std::uint64_t> m_steal; ///< at the last check
    qint64 m_stealReadAt = 0;           ///< [ms] steady, the last read
};

} // namespace deltapick::headless
