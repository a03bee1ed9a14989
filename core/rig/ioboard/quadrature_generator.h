#pragma once
/// Turns encoder counts into quadrature edges on two lines A and B, one edge per step(), in the
/// convention of the firmware's x4 decoder: A leading B (AB: 00 → 10 → 11 → 01 → 00, written as
/// A,B levels) counts up. In pulse mode (single-channel encoder) each count is a full pulse on A
/// (two edges) and B stays low. Pending counts may be added from any thread.

#include <atomic>
#include <cstdint>

namespace deltapick::rig {

class QuadratureGenerator
{
public:
    struct Levels
    {
        bool a = false;
        bool b = false;
    };

    /// Queues `counts` (sign = direction) [counts].
    void add(std::int64_t counts) { m_pending.fetch_add(counts); }
    /// Counts queued but not yet turned into edges.
    [[nodiscard]] std::int64_t pending() const { return m_pending.load(); }
    /// Single-channel mode: pulses on A only, one count per rising edge.
    void setPulseMode(bool on) { m_pulseMode = on; }

    /// Emits the next edge if counts are pending; returns false (levels unchanged) otherwise.
    bool step(Levels &levels);
    /// Current line levels.
    [[nodiscard]] Levels levels() const { return m_levels; }

private:
    std::atomic<std::int64_t> m_pending{0};
    Levels m_levels;
    int m_phase = 0;         ///< 0..3 along 00, 10, 11, 01
    bool m_pulseMode = false;
    bool m_pulseHigh = false; ///< pulse mode: A is high, the falling edge completes the count
};

} // namespace deltapick::rig
