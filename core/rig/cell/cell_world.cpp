#include "core/rig/cell/cell_world.h"

#include <cmath>

namespace deltapick::rig {

CellWorld::CellWorld(const CellParams &params)
    : m_conveyor(params.conveyor)
    , m_parts(params.conveyor.geometry, params.classes)
    , m_spawner(params.spawner)
    , m_suction(params.suction)
{
}

void CellWorld::step(double dt, const Vec3 &toolPosition, double toolPhi)
{
    if (!std::isfinite(dt) || dt <= 0.0)
        return;
    m_conveyor.step(dt);
    m_time += dt;
    m_parts.followBelt(m_conveyor.position());
    m_spawner.update(m_time, m_conveyor.position(), m_parts);
    if (toolPosition.allFinite() && std::isfinite(toolPhi))
        m_suction.step(dt, toolPosition, toolPhi, m_conveyor.position(), m_parts);
}

} // namespace deltapick::rig
