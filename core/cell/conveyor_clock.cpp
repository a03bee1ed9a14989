#include "core/cell/conveyor_clock.h"

#include <limits>

namespace deltapick::cell {

namespace {

// Two status lines cannot arrive closer than one line's wire time (~5 ms at 115200 Bd): reports read
// closer together than this had waited in the port's buffer for a stalled reader.
constexpr double kBufferedSpacing = 0.002;

} // namespace

ConveyorClock::ConveyorClock(double latchDelay, double window) : m_latchDelay(latchDelay), m_window(window > 0.0 ? window : 0.3) {}

void ConveyorClock::addReport(double receivedAt, std::int32_t count)
{
    std::lock_guard lock(m_mutex);
    const double t = receivedAt - m_latchDelay;
    bool buffered = false;
    if (m_has && m_rebase) {
        m_rebase = false;
        m_points.clear();
    } else if (m_has) {
        if (t < m_lastTime)
            return; // out of order
        buffered = t - m_lastTime < kBufferedSpacing;
        // Two's-complement difference: correct across the ±2^31 wrap.
        const auto delta = static_cast<std::int32_t>(static_cast<std::uint32_t>(count) - static_cast<std::uint32_t>(m_last));
        m_unwrapped += delta;
    } else {
        m_unwrapped = count;
    }
    m_last = count;
    m_lastTime = t;
    m_has = true;
    if (m_points.empty())
        m_origin = t;
    // Of a burst only the last report is fresh: it replaces the ones read just before it, whose time
    // stamps are late by however long they waited (a stalled reader made them skew the speed by 25 %).
    if (buffered && !m_points.empty())
        m_points.back() = {t - m_origin, double(m_unwrapped)};
    else
        m_points.emplace_back(t - m_origin, double(m_unwrapped));
    while (m_points.size() > 2 && m_points.back().first - m_points.front().first > m_window)
        m_points.pop_front();
}

void ConveyorClock::rebase()
{
    std::lock_guard lock(m_mutex);
    m_rebase = true;
}

bool ConveyorClock::fit(double &slope, double &value) const
{
    const std::size_t n = m_points.size();
    if (n < 2)
        return false;
    double mt = 0.0, mc = 0.0;
    for (const auto &[t, c] : m_points) {
        mt += t;
        mc += c;
    }
    mt /= double(n);
    mc /= double(n);
    double stt = 0.0, stc = 0.0;
    for (const auto &[t, c] : m_points) {
        stt += (t - mt) * (t - mt);
        stc += (t - mt) * (c - mc);
    }
    if (stt <= 0.0)
        return false;
    slope = stc / stt;
    value = mc - slope * mt; // at t = 0, i.e. at m_origin
    return true;
}

bool ConveyorClock::hasSpeed() const
{
    std::lock_guard lock(m_mutex);
    return m_points.size() >= 2;
}

double ConveyorClock::countsAt(double time) const
{
    std::lock_guard lock(m_mutex);
    if (!m_has)
        return std::numeric_limits<double>::quiet_NaN();
    double slope = 0.0, value = 0.0;
    if (!fit(slope, value))
        return double(m_unwrapped);
    return value + slope * (time - m_origin);
}

double ConveyorClock::speed() const
{
    std::lock_guard lock(m_mutex);
    double slope = 0.0, value = 0.0;
    return fit(slope, value) ? slope : 0.0;
}

double ConveyorClock::lastReport() const
{
    std::lock_guard lock(m_mutex);
    return m_has ? m_lastTime + m_latchDelay : 0.0;
}

} // namespace deltapick::cell
