#pragma once
/// Parts in the cell: their classes, their states and where they are.
///
/// A part's pose is the centre of its footprint on the surface it stands on (z = its base), plus its
/// rotation about z; its top is `height` above. On the belt a part's pose is kept in the belt frame as
/// spawn pose + belt displacement along x; it falls off when its centre passes the downstream end.
/// States: OnBelt → Held (suction) → Placed (released off the belt) or OnBelt again (released over
/// the belt); OnBelt → Fallen (off the end). Every part has a unique id, never reused.
///
/// Ground truth: parts() and the poses in it are for tests and benchmarks; the product sees parts only
/// through its camera.

#include "core/rig/cell/belt_geometry.h"

#include <cstdint>
#include <deque>
#include <string>
#include <vector>

namespace deltapick::rig {

enum class PartShape { Rectangle, Circle };

struct Rgb
{
    std::uint8_t r = 0;
    std::uint8_t g = 0;
    std::uint8_t b = 0;
};

struct PartClass
{
    std::string name;
    Rgb colour;                             ///< as an RGB triple; bgr() for OpenCV order
    PartShape shape = PartShape::Rectangle;
    double width = 0.040;  ///< across the belt at angle 0 (y), or the diameter of a circle [m]
    double length = 0.060; ///< along the belt at angle 0 (x); unused for a circle [m]
    double height = 0.020; ///< [m]
    double mass = 0.05;    ///< [kg]
    double weight = 1.0;   ///< relative spawn probability (≥ 0)

    [[nodiscard]] Rgb bgr() const { return {colour.b, colour.g, colour.r}; }
    /// Radius of the smallest circle around the footprint [m].
    [[nodiscard]] double boundingRadius() const;
};

/// Four DeltaPick demonstration classes (assumption: what a lab demo typically sorts).
[[nodiscard]] std::vector<PartClass> defaultPartClasses();

enum class PartState { OnBelt, Held, Placed, Fallen };

[[nodiscard]] const char *partStateName(PartState state);

struct PartPose
{
    Vec3 position = Vec3::Zero(); ///< footprint centre, at the part's base [m]
    double angle = 0.0;           ///< rotation about z [rad]
};

struct Part
{
    std::uint64_t id = 0;
    int classIndex = 0;
    PartState state = PartState::OnBelt;
    double spawnTime = 0.0;  ///< [s]
    PartPose beltPose;       ///< belt frame; current while OnBelt, last belt pose otherwise
    PartPose robotPose;      ///< robot base frame; always current
    double beltAnchor = 0.0;   ///< belt position when the part last landed on the belt [m]
    PartPose beltPoseAtAnchor; ///< belt-frame pose when it landed: beltPose = this + (s − beltAnchor) x̂
    // While Held: pose relative to the tool (position in the tool frame rotated by −φ, angle − φ).
    Vec3 heldOffset = Vec3::Zero();
    double heldAngle = 0.0;
};

struct PartCounts
{
    std::uint64_t spawned = 0;
    std::uint64_t picked = 0;         ///< attach events
    std::uint64_t placed = 0;         ///< released away from the belt
    std::uint64_t returnedToBelt = 0; ///< released over the belt
    std::uint64_t fallen = 0;         ///< rode off the downstream end
};

class PartWorld
{
public:
    PartWorld(const BeltGeometry &belt, std::vector<PartClass> classes);

    [[nodiscard]] const std::vector<PartClass> &classes() const { return m_classes; }
    [[nodiscard]] const BeltGeometry &belt() const { return m_belt; }

    /// Puts a new part on the belt at a belt-frame footprint centre (z ignored: it stands on the belt)
    /// and angle. Returns its id.
    std::uint64_t spawn(int classIndex, double x, double y, double angle, double time, double beltPosition);

    /// Moves every OnBelt part to the belt position [m] and retires those past the downstream end.
    void followBelt(double beltPosition);

    /// Attaches an OnBelt part to the tool (state Held), remembering its pose relative to the tool pose
    /// (robot frame position [m], rotation φ [rad]). False for any other state: Placed is final.
    bool attach(std::uint64_t id, const Vec3 &toolPosition, double toolPhi);
    /// Moves held parts with the tool.
    void followTool(const Vec3 &toolPosition, double toolPhi);
    /// Releases a held part where it is: over the belt it drops onto the belt (OnBelt again),
    /// elsewhere it stays where it was released (Placed). Returns the new state.
    PartState release(std::uint64_t id, double beltPosition);

    /// Live parts (OnBelt, Held, Placed) in spawn order.
    [[nodiscard]] const std::vector<Part> &parts() const { return m_parts; }
    /// The most recent retired parts (Fallen, and Placed ones dropped by the placed-parts cap), newest last.
    [[nodiscard]] const std::deque<Part> &retired() const { return m_retired; }
    [[nodiscard]] const Part *find(std::uint64_t id) const;
    [[nodiscard]] const PartClass &classOf(const Part &p) const { return m_classes[std::size_t(p.classIndex)]; }
    [[nodiscard]] const PartCounts &counts() const { return m_counts; }
    [[nodiscard]] std::size_t onBeltCount() const;

    /// How many Placed parts are kept before the oldest are retired (counts are unaffected).
    void setPlacedCapacity(std::size_t capacity) { m_placedCapacity = capacity; }

private:
    Part *findMutable(std::uint64_t id);
    void updateRobotPose(Part &p) const;
    void retire(std::size_t index, PartState state);
    void enforcePlacedCapacity();

    BeltGeometry m_belt;
    std::vector<PartClass> m_classes;
    std::vector<Part> m_parts;
    std::deque<Part> m_retired;
    PartCounts m_counts;
    std::uint64_t m_nextId = 1;
    std::size_t m_placedCapacity = 4096;
    static constexpr std::size_t kRetiredHistory = 256;
};

} // namespace deltapick::rig
