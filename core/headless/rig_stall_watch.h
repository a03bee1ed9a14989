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
#include <QObject>
#include <QString>
#include <QTimer>

#include <cstdint>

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
    /// Hold-offs reported so far.
    [[nodiscard]] std::uint64_t reported() const { return m_reported; }

    /// The operator message of one report, e.g. for a hold-off of 0.143 s.
    [[nodiscard]] static QString message(std::uint64_t newHoldOffs, double longest, bool realTime);

signals:
    /// `newHoldOffs` more hold-offs since the last report, the latest `longest` [s] long.
    void stalled(std::uint64_t newHoldOffs, double longest, const QString &message);

private:
    const rig::VirtualRig &m_rig;
    QTimer m_timer;
    std::uint64_t m_reported = 0;
};

} // namespace deltapick::headless
