#include "core/headless/rig_stall_watch.h"

#include "core/rig/assembly/virtual_rig.h"

#include <algorithm>
#include <cctype>

#include <QDeadlineTimer>
#include <QFile>
#include <QLoggingCategory>

#include <unistd.h>

namespace deltapick::headless {

namespace {
Q_LOGGING_CATEGORY(lcRig, "deltapick.rig")
}

RigStallWatch::RigStallWatch(const rig::VirtualRig &rig, QObject *parent)
    : QObject(parent)
    , m_rig(rig)
{
    m_reported = m_rig.holdOffs();
    m_reportedBus = m_rig.busHoldOffs();
    checkSteal(); // the baseline
    m_timer.setInterval(250);
    connect(&m_timer, &QTimer::timeout, this, &RigStallWatch::check);
    m_timer.start();
}

void RigStallWatch::check()
{
    checkSteal();
    const std::uint64_t bus = m_rig.busHoldOffs();
    if (bus < m_reportedBus) // the rig was restarted
        m_reportedBus = 0;
    if (bus != m_reportedBus) {
        const std::uint64_t fresh = bus - m_reportedBus;
        m_reportedBus = bus;
        const double longest = m_rig.lastBusHoldOff();
        const QString text = busMessage(fresh, longest);
        qCWarning(lcRig).noquote() << text;
        emit stalled(fresh, longest, text);
    }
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

std::vector<std::uint64_t> RigStallWatch::parseStealTicks(const QByteArray &procStat)
{
    std::vector<std::uint64_t> steal;
    for (const QByteArray &line : procStat.split('\n')) {
        if (!line.startsWith("cpu") || line.size() < 4 || !std::isdigit(static_cast<unsigned char>(line.at(3))))
            continue; // the "cpu " total line, or not a CPU
        const QList<QByteArray> fields = line.simplified().split(' ');
        bool ok = false;
        const std::uint64_t ticks = fields.size() > 8 ? fields.at(8).toULongLong(&ok) : 0;
        steal.push_back(ok ? ticks : 0);
    }
    return steal;
}

void RigStallWatch::checkSteal()
{
    QFile f(QStringLiteral("/proc/stat"));
    if (!f.open(QIODevice::ReadOnly))
        return; // not Linux, or no /proc: hold-offs only
    const std::vector<std::uint64_t> steal = parseStealTicks(f.readAll());
    const qint64 now = QDeadlineTimer::current().deadline();
    const double msPerTick = 1000.0 / double(std::max(1L, ::sysconf(_SC_CLK_TCK)));
    if (steal.size() == m_steal.size()) {
        int worst = -1;
        double worstMs = 0.0;
        for (std::size_t i = 0; i < steal.size(); ++i) {
            const double ms = steal[i] >= m_steal[i] ? double(steal[i] - m_steal[i]) * msPerTick : 0.0;
            if (ms > worstMs) {
                worstMs = ms;
                worst = int(i);
            }
        }
        if (worst >= 0 && worstMs > kStealReportMs) {
            ++m_stealReports;
            const QString text = stealMessage(worst, worstMs, double(now - m_stealReadAt));
            qCWarning(lcRig).noquote() << text;
            emit stalled(0, worstMs * 1e-3, text);
        }
    }
    m_steal = steal;
    m_stealReadAt = now;
}

QString RigStallWatch::stealMessage(int cpu, double ms, double windowMs)
{
    return QStringLiteral("machine stall: the host took %1 ms of CPU %2 from this virtual machine within %3 ms "
                          "(steal time). Threads on that CPU did not run meanwhile: a following error or drive "
                          "watchdog that follows is this PC's timing, not the cell's (docs/reliability.md)")
        .arg(ms, 0, 'f', 0).arg(cpu).arg(windowMs, 0, 'f', 0);
}

QString RigStallWatch::busMessage(std::uint64_t newHoldOffs, double longest)
{
    const QString times = newHoldOffs == 1 ? QString() : QStringLiteral(" (%1 times since the last report)").arg(newHoldOffs);
    return QStringLiteral("machine stall: this PC did not run a drive bus thread of the virtual rig for %1 ms although "
                          "it was ready to run%2. Its drives' replies went late meanwhile: a drive timeout or following "
                          "error that follows is this PC's timing, not the cell's (docs/reliability.md)")
        .arg(longest * 1e3, 0, 'f', 0)
        .arg(times);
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
