#include "core/control/cycle_time_split.h"

#include <algorithm>

namespace deltapick::control {

CycleTimeAccount::CycleTimeAccount() = default;
CycleTimeAccount::~CycleTimeAccount() = default;

CycleTimeSplit CycleTimeAccount::sample(std::int64_t steadyNs)
{
    if (!m_clock)
        m_clock = std::make_unique<platform::ThreadCpuClock>();
    const std::optional<platform::ThreadCpuTimes> now = m_clock->read();
    CycleTimeSplit split;
    if (now && m_last)
        split = splitBetween(*m_last, *now, steadyNs - m_lastNs);
    m_last = now;
    m_lastNs = steadyNs;
    return split;
}

CycleTimeSplit splitBetween(const platform::ThreadCpuTimes &before, const platform::ThreadCpuTimes &after, std::int64_t wallNs)
{
    CycleTimeSplit s;
    s.known = true;
    s.wall = double(std::max<std::int64_t>(0, wallNs)) * 1e-9;
    s.run = double(std::max<std::int64_t>(0, after.runNs - before.runNs)) * 1e-9;
    s.wait = double(std::max<std::int64_t>(0, after.waitNs - before.waitNs)) * 1e-9;
    return s;
}

QString describeSplit(const CycleTimeSplit &split)
{
    if (!split.known)
        return {};
    return QStringLiteral("the motion thread ran %1 ms, waited %2 ms for a CPU and slept %3 ms")
        .arg(split.run * 1e3, 0, 'f', 0).arg(split.wait * 1e3, 0, 'f', 0).arg(split.asleep() * 1e3, 0, 'f', 0);
}

QString heldOffMessage(const CycleTimeSplit &split, std::uint64_t heldBack)
{
    const QString more = heldBack == 0 ? QString()
                                       : QStringLiteral(" (%1 more held-off cycles since the last report)").arg(heldBack);
    return QStringLiteral("machine stall: this PC did not run the motion thread for %1 ms of a %2 ms control cycle "
                          "although it was ready to run: threads of higher priority (on a virtual cell, the rig's) or "
                          "the kernel had the CPUs. The drives ran on their last commands meanwhile: a following error "
                          "or drive watchdog that follows is this PC's timing, not the cell's (docs/reliability.md)%3")
        .arg(split.wait * 1e3, 0, 'f', 0).arg(split.wall * 1e3, 0, 'f', 0).arg(more);
}

std::optional<std::uint64_t> ReportLimiter::admit(std::int64_t nowNs)
{
    if (m_lastNs && nowNs - *m_lastNs < m_intervalNs && nowNs >= *m_lastNs) {
        ++m_heldBack;
        return std::nullopt;
    }
    m_lastNs = nowNs; // the first report, one an interval later, or a clock that went back
    const std::uint64_t heldBack = m_heldBack;
    m_heldBack = 0;
    return heldBack;
}

} // namespace deltapick::control
