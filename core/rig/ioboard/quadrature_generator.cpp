#include "core/rig/ioboard/quadrature_generator.h"

namespace deltapick::rig {

namespace {
constexpr QuadratureGenerator::Levels kPhases[4] = {{false, false}, {true, false}, {true, true}, {false, true}};
} // namespace

bool QuadratureGenerator::step(Levels &levels)
{
    if (m_pulseMode) {
        if (m_pulseHigh) {
            m_pulseHigh = false;
            m_levels = {false, false};
            levels = m_levels;
            return true;
        }
        std::int64_t pending = m_pending.load();
        if (pending == 0)
            return false;
        // A single channel has no direction: every pending count, either sign, is one pulse.
        m_pending.fetch_sub(pending > 0 ? 1 : -1);
        m_pulseHigh = true;
        m_levels = {true, false};
        levels = m_levels;
        return true;
    }
    const std::int64_t pending = m_pending.load();
    if (pending == 0)
        return false;
    const int direction = pending > 0 ? 1 : -1;
    m_pending.fetch_sub(direction);
    m_phase = (m_phase + direction + 4) % 4;
    m_levels = kPhases[m_phase];
    levels = m_levels;
    return true;
}

} // namespace deltapick::rig
