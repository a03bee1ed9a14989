#include "core/rig/cell/parts.h"

#include <algorithm>
#include <cmath>

namespace deltapick::rig {

double PartClass::boundingRadius() const
{
    if (shape == PartShape::Circle)
        return 0.5 * width;
    return 0.5 * std::hypot(width, length);
}

std::vector<PartClass> defaultPartClasses()
{
    return {
        {"red-box", {220, 40, 40}, PartShape::Rectangle, 0.040, 0.060, 0.020, 0.050, 1.0},
        {"green-box", {40, 180, 60}, PartShape::Rectangle, 0.040, 0.060, 0.020, 0.050, 1.0},
        {"blue-block", {40, 70, 220}, PartShape::Rectangle, 0.030, 0.030, 0.030, 0.040, 1.0},
        {"yellow-disc", {230, 210, 40}, PartShape::Circle, 0.050, 0.050, 0.015, 0.030, 1.0},
    };
}

const char *partStateName(PartState state)
{
    switch (state) {
    case PartState::OnBelt: return "on-belt";
    case PartState::Held: return "held";
    case PartState::Placed: return "placed";
    case PartState::Fallen: return "fallen";
    }
    return "unknown";
}

PartWorld::PartWorld(const BeltGeometry &belt, std::vector<PartClass> classes)
    : m_belt(belt)
    , m_classes(std::move(classes))
{
    if (m_classes.empty())
        m_classes = defaultPartClasses();
}

std::uint64_t PartWorld::spawn(int classIndex, double x, double y, double angle, double time, double beltPosition)
{
    Part p;
    p.id = m_nextId++;
    p.classIndex = std::clamp(classIndex, 0, int(m_classes.size()) - 1);
    p.state = PartState::OnBelt;
    p.spawnTime = time;
    p.beltPoseAtAnchor = PartPose{Vec3(x, y, 0.0), angle};
    p.beltPose = p.beltPoseAtAnchor;
    p.beltAnchor = beltPosition;
    updateRobotPose(p);
    m_parts.push_back(p);
    ++m_counts.spawned;
    return p.id;
}

void PartWorld::updateRobotPose(Part &p) const
{
    p.robotPose.position = m_belt.toRobot(p.beltPose.position);
    p.robotPose.angle = m_belt.angleToRobot(p.beltPose.angle);
}

void PartWorld::followBelt(double beltPosition)
{
    for (std::size_t i = 0; i < m_parts.size();) {
        Part &p = m_parts[i];
        if (p.state != PartState::OnBelt) {
            ++i;
            continue;
        }
        p.beltPose = p.beltPoseAtAnchor;
        p.beltPose.position.x() += beltPosition - p.beltAnchor;
        updateRobotPose(p);
        // It tips over the end roller once its centre of mass is past the belt's end.
        if (p.beltPose.position.x() > m_belt.length)
            retire(i, PartState::Fallen);
        else
            ++i;
    }
}

bool PartWorld::attach(std::uint64_t id, const Vec3 &toolPosition, double toolPhi)
{
    Part *p = findMutable(id);
    if (!p || p->state != PartState::OnBelt) // a Placed part is in its bin: out of the cup's reach
        return false;
    const Vec3 d = p->robotPose.position - toolPosition;
    const double c = std::cos(toolPhi), s = std::sin(toolPhi);
    p->heldOffset = Vec3(c * d.x() + s * d.y(), -s * d.x() + c * d.y(), d.z());
    p->heldAngle = p->robotPose.angle - toolPhi;
    p->state = PartState::Held;
    ++m_counts.picked;
    return true;
}

void PartWorld::followTool(const Vec3 &toolPosition, double toolPhi)
{
    const double c = std::cos(toolPhi), s = std::sin(toolPhi);
    for (Part &p : m_parts) {
        if (p.state != PartState::Held)
            continue;
        const Vec3 &o = p.heldOffset;
        p.robotPose.position = toolPosition + Vec3(c * o.x() - s * o.y(), s * o.x() + c * o.y(), o.z());
        p.robotPose.angle = toolPhi + p.heldAngle;
        p.beltPose.position = m_belt.toBelt(p.robotPose.position);
        p.beltPose.angle = m_belt.angleToBelt(p.robotPose.angle);
    }
}

PartState PartWorld::release(std::uint64_t id, double beltPosition)
{
    Part *p = findMutable(id);
    if (!p || p->state != PartState::Held)
        return p ? p->state : PartState::Fallen;
    const Vec3 inBelt = m_belt.toBelt(p->robotPose.position);
    if (m_belt.overBelt(inBelt)) {
        // It drops onto the belt surface under the release point and rides on from there.
        p->state = PartState::OnBelt;
        p->beltPoseAtAnchor = PartPose{Vec3(inBelt.x(), inBelt.y(), 0.0), m_belt.angleToBelt(p->robotPose.angle)};
        p->beltPose = p->beltPoseAtAnchor;
        p->beltAnchor = beltPosition;
        updateRobotPose(*p);
        ++m_counts.returnedToBelt;
        return PartState::OnBelt;
    }
    p->state = PartState::Placed;
    ++m_counts.placed;
    enforcePlacedCapacity(); // may erase parts: p is not used after this
    return PartState::Placed;
}

void PartWorld::enforcePlacedCapacity()
{
    std::size_t placed = 0;
    for (const Part &p : m_parts)
        placed += p.state == PartState::Placed ? 1 : 0;
    for (std::size_t i = 0; i < m_parts.size() && placed > m_placedCapacity;) {
        if (m_parts[i].state == PartState::Placed) {
            retire(i, PartState::Placed);
            --placed;
        } else {
            ++i;
        }
    }
}

void PartWorld::retire(std::size_t index, PartState state)
{
    Part p = m_parts[index];
    p.state = state;
    if (state == PartState::Fallen)
        ++m_counts.fallen;
    m_parts.erase(m_parts.begin() + std::ptrdiff_t(index));
    m_retired.push_back(p);
    if (m_retired.size() > kRetiredHistory)
        m_retired.pop_front();
}

const Part *PartWorld::find(std::uint64_t id) const
{
    const auto it = std::find_if(m_parts.begin(), m_parts.end(), [id](const Part &p) { return p.id == id; });
    return it == m_parts.end() ? nullptr : &*it;
}

Part *PartWorld::findMutable(std::uint64_t id)
{
    const auto it = std::find_if(m_parts.begin(), m_parts.end(), [id](const Part &p) { return p.id == id; });
    return it == m_parts.end() ? nullptr : &*it;
}

std::size_t PartWorld::onBeltCount() const
{
    return std::size_t(std::count_if(m_parts.begin(), m_parts.end(),
                                     [](const Part &p) { return p.state == PartState::OnBelt; }));
}

} // namespace deltapick::rig
