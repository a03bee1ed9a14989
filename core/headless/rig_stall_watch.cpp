#include "core/headless/rig_stall_watch.h"

#include "core/rig/assembly/virtual_rig.h"

#include <QLoggingCategory>

namespace deltapick::headless {

namespace {
Q_LOGGING_CATEGORY(lcRig, "deltapick.rig")
}

RigStallWatch::RigStallWatch(const rig::VirtualRig &rig, QObject *parent)
    : QObject(parent)
    , m_rig(rig)
{
    m_reported = m_rig.holdOffs();
    m_timer.setInterval(250);
    connect(&m_timer, &QTimer::timeout, this, &RigStallWatch::check);
    m_timer.start();
}

void RigStallWatch::check()
{
    const std::uint64_t total = m_rig.holdOffs();
    if (total < m_reported) // the rig was restarted: its count began again
        m_reported = 0;
    if (total == m_reported)
        return;
    const std::uint64_t fresh = total - m_reported;
    m_reported = total;
    const double longest = m_rig.lastHoldOff();
    const QString text = message(fresh, longest, m_rig.realTime());
    qCWarning(lcRig).noquote() << text;
    emit stalled(fresh, longest, text);
}

QString RigStallWatch::message(std::uint64_t newHoldOffs, double longest, bool realTime)
{
    const QString times = newHoldOffs == 1 ? QString() : QStringLiteral(" (%1 times since the last report)").arg(newHoldOffs);
    return QStringLiteral("machine stall: this PC did not run the virtual rig's plant thread (%1) for %2 ms%3. "
                          "The simulated drives ran on their last commands meanwhile: a following error or "
                          "drive watchdog that follows is this PC's timing, not the cell's (docs/reliability.md)")
        .arg(realTime ? QStringLiteral("SCHED_FIFO") : QStringLiteral("normal scheduling"))
        .arg(longest * 1e3, 0, 'f', 0)
        .arg(times);
}

} // namespace deltapick::headless
