#pragma once
/// The samples behind the telemetry plots: the newest seconds of the controller's telemetry, oldest
/// first, trimmed by sample time. No widgets; the plot panel fills it from TelemetryBuffer::readSince().

#include "core/control/motion_types.h"

#include <deque>
#include <iterator>
#include <vector>

namespace deltapick::ui {

class TelemetryWindow
{
public:
    /// Keeps the samples no older than `span` seconds before the newest one [s] (> 0).
    explicit TelemetryWindow(double span);

    /// Appends samples in cycle order. A sample older than the newest one held (the controller was
    /// restarted) starts the window afresh; then the samples older than the span are dropped.
    void append(const std::vector<control::TelemetrySample> &samples);
    void clear();

    /// The newest samples covering at most `seconds` before the newest one [s], oldest first.
    [[nodiscard]] std::vector<control::TelemetrySample> newest(double seconds) const;
    [[nodiscard]] const std::deque<control::TelemetrySample> &samples() const { return m_samples; }
    [[nodiscard]] bool empty() const { return m_samples.empty(); }
    /// Time of the newest sample [s since the controller started]; 0 when empty.
    [[nodiscard]] double newestTime() const;
    [[nodiscard]] double span() const { return m_span; }

private:
    double m_span;
    std::deque<control::TelemetrySample> m_samples;
};

} // namespace deltapick::ui
