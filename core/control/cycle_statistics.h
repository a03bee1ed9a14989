#pragma once
/// Rolling statistics of the measured control-cycle period: mean, median, p99, max and p99 jitter
/// over the last `window` cycles, plus, since the start, the communication error counters, the longest
/// period, the late cycles and the cycles this PC held the thread off.

#include "core/control/motion_types.h"

#include <vector>

namespace deltapick::control {

class CycleStatisticsWindow
{
public:
    explicit CycleStatisticsWindow(std::size_t window = 512) : m_window(window) { m_periods.reserve(window); }

    void addPeriod(double period);
    void addErrors(std::uint64_t comm, std::uint64_t crc, std::uint64_t timeouts);
    /// A cycle in which the thread waited `wait` [s] for a CPU (only those beyond kHeldOffReport are given).
    void addHeldOff(double wait);
    void reset();
    /// Computes the figures (sorts a copy of the window: call it every few dozen cycles, not each one).
    [[nodiscard]] CycleStatistics compute() const;

private:
    std::size_t m_window;
    std::vector<double> m_periods; ///< ring of the last `window` periods
    std::size_t m_next = 0;
    CycleStatistics m_totals;
};

} // namespace deltapick::control
