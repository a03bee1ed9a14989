#pragma once
/// The conveyor's position on the PC's clock, from the IO board's encoder reports: counts unwrapped
/// from the board's 32-bit counter, stamped when the board latched them, so that any thread can ask
/// where the belt is (was, will be) at a steady-clock time. The camera's frames are latched with it
/// and the robot's belt-synchronous motions are planned with it: the same clock on both sides, so a
/// constant delay in the reports shifts both alike.
///
/// The counts are exact but their time stamps jitter by milliseconds (serial line, scheduling), so a
/// finite difference of two reports makes a noisy speed (±5-10 % at 20 ms reports), and a pick that
/// extrapolates it over half a second misses by millimetres. The clock therefore fits a straight line
/// (least squares) through the reports of the last `window` seconds: its slope is the speed, its value
/// the position. A window of 0.3 s follows the belt's own speed changes (τ ≈ 0.15 s) with little lag.
/// Reports read less than 2 ms apart (closer than a line's wire time) waited in the port's buffer for a
/// stalled reader: only the last of such a burst enters the fit, the others' stamps are late.
/// Thread-safe.

#include <cstdint>
#include <deque>
#include <mutex>
#include <utility>

namespace deltapick::cell {

class ConveyorClock
{
public:
    /// `latchDelay` [s]: how long before its arrival a report was latched (the line's wire time).
    /// `window` [s]: reports older than this (relative to the newest) leave the fit.
    explicit ConveyorClock(double latchDelay = 0.005, double window = 0.3);

    /// A report: the board's 32-bit count, received at steady-clock time `receivedAt` [s].
    void addReport(double receivedAt, std::int32_t count);
    /// After the board reset (its counter restarted at 0): the next report continues from the last
    /// unwrapped count, so counts never jump; the fit starts again. Movement while the board was
    /// down is not seen (the board stops the conveyor when it resets): parts tracked across a reset
    /// must be re-acquired by the camera.
    void rebase();

    [[nodiscard]] bool hasSpeed() const;
    /// [counts] at steady-clock `time` [s]; NaN before the first report.
    [[nodiscard]] double countsAt(double time) const;
    /// [counts/s], the slope of the fit; 0 before two reports.
    [[nodiscard]] double speed() const;
    /// Steady-clock time of the newest report [s] (0 = none).
    [[nodiscard]] double lastReport() const;

private:
    /// Slope and value at `m_origin` of the least-squares line; false with fewer than two points.
    bool fit(double &slope, double &value) const;

    mutable std::mutex m_mutex;
    double m_latchDelay;
    double m_window;
    std::deque<std::pair<double, double>> m_points; ///< (latch time − m_origin [s], unwrapped counts)
    double m_origin = 0.0;                           ///< time origin of the points (numerical conditioning)
    std::int64_t m_unwrapped = 0;
    std::int32_t m_last = 0;
    double m_lastTime = 0.0;
    bool m_has = false;
    bool m_rebase = false;
};

} // namespace deltapick::cell
