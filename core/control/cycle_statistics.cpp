#include "core/control/cycle_statistics.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace deltapick::control {

void CycleStatisticsWindow::addPeriod(double period)
{
    if (!(period > 0.0) || !std::isfinite(period))
        return;
    ++m_totals.cycles;
    m_totals.longestPeriod = std::max(m_totals.longestPeriod, period);
    if (period > kLateCyclePeriod)
        ++m_totals.lateCycles;
    if (m_periods.size() < m_window) {
        m_periods.push_back(period);
    } else {
        m_periods[m_next] = period;
        m_next = (m_next + 1) % m_window;
    }
}

void CycleStatisticsWindow::addErrors(std::uint64_t comm, std::uint64_t crc, std::uint64_t timeouts)
{
    m_totals.commErrors += comm;
    m_totals.crcErrors += crc;
    m_totals.timeouts += timeouts;
}

void CycleStatisticsWindow::addHeldOff(double wait)
{
    if (!(wait > 0.0) || !std::isfinite(wait))
        return;
    ++m_totals.heldOffCycles;
    m_totals.longestHeldOff = std::max(m_totals.longestHeldOff, wait);
}

void CycleStatisticsWindow::reset()
{
    m_periods.clear();
    m_next = 0;
    m_totals = {};
}

namespace {

double percentile(const std::vector<double> &sorted, double p)
{
    if (sorted.empty())
        return 0.0;
    const auto index = std::size_t(std::ceil(p * double(sorted.size()))) - 1;
    return sorted[std::min(index, sorted.size() - 1)];
}

} // namespace

CycleStatistics CycleStatisticsWindow::compute() const
{
    CycleStatistics s = m_totals;
    if (m_periods.empty())
        return s;
    std::vector<double> sorted = m_periods;
    std::sort(sorted.begin(), sorted.end());
    s.meanPeriod = std::accumulate(sorted.begin(), sorted.end(), 0.0) / double(sorted.size());
    s.medianPeriod = percentile(sorted, 0.5);
    s.p99Period = percentile(sorted, 0.99);
    s.maxPeriod = sorted.back();
    std::vector<double> deviation;
    deviation.reserve(sorted.size());
    for (double p : sorted)
        deviation.push_back(std::abs(p - s.medianPeriod));
    std::sort(deviation.begin(), deviation.end());
    s.p99Jitter = percentile(deviation, 0.99);
    return s;
}

} // namespace deltapick::control
