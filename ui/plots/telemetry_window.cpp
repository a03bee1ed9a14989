#include "ui/plots/telemetry_window.h"

namespace deltapick::ui {

TelemetryWindow::TelemetryWindow(double span)
    : m_span(span > 0.0 ? span : 1.0)
{
}

void TelemetryWindow::append(const std::vector<control::TelemetrySample> &samples)
{
    for (const control::TelemetrySample &s : samples) {
        if (!m_samples.empty() && s.time < m_samples.back().time)
            m_samples.clear();
        m_samples.push_back(s);
    }
    const double oldest = newestTime() - m_span;
    while (!m_samples.empty() && m_samples.front().time < oldest)
        m_samples.pop_front();
}

void TelemetryWindow::clear() { m_samples.clear(); }

std::vector<control::TelemetrySample> TelemetryWindow::newest(double seconds) const
{
    const double oldest = newestTime() - seconds;
    auto first = m_samples.end();
    while (first != m_samples.begin() && std::prev(first)->time >= oldest)
        --first;
    return {first, m_samples.end()};
}

double TelemetryWindow::newestTime() const { return m_samples.empty() ? 0.0 : m_samples.back().time; }

} // namespace deltapick::ui
