#pragma once
/// The cell around the robot: conveyor, parts and suction, stepped together.
///
/// Order within a step of dt: conveyor (speed, position) → parts ride the belt and fall off its end →
/// spawner adds arrivals → suction (vacuum, attach, release, held part follows the tool). The tool pose
/// comes from the mechanism each step (its ground truth: this is the plant side, not the product).
/// Everything is deterministic for a given seed, parameters and input sequence.
///
/// Inputs and outputs that a real cell has (the IO board's side): conveyor set-point voltage, valve,
/// vacuum switch, belt encoder. Everything else here is ground truth for tests and benchmarks only.

#include "core/rig/cell/conveyor.h"
#include "core/rig/cell/part_spawner.h"
#include "core/rig/cell/parts.h"
#include "core/rig/cell/suction.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace deltapick::rig {

struct CellParams
{
    ConveyorParams conveyor;
    SpawnerParams spawner;   ///< spawner.seed makes the run reproducible
    SuctionParams suction;
    std::vector<PartClass> classes = defaultPartClasses();
};

class CellWorld
{
public:
    explicit CellWorld(const CellParams &params = {});

    // --- IO-board side ------------------------------------------------------------------------------
    void setConveyorSetPoint(double volts) { m_conveyor.setSetPoint(volts); }
    void setValveOpen(bool open) { m_suction.setValveOpen(open); }
    [[nodiscard]] std::optional<bool> vacuumSwitch() const { return m_suction.vacuumSwitch(); }
    [[nodiscard]] std::optional<std::int64_t> encoderCount() const { return m_conveyor.encoderCount(); }
    [[nodiscard]] std::optional<EncoderChannels> encoderChannels() const { return m_conveyor.encoderChannels(); }

    // --- Faults -------------------------------------------------------------------------------------
    void setConveyorStall(bool stalled) { m_conveyor.setStallFault(stalled); }

    /// Advances by dt [s] with the tool (suction cup lip) at `toolPosition` [m] turned by `toolPhi` [rad],
    /// robot base frame.
    void step(double dt, const Vec3 &toolPosition, double toolPhi);

    // --- Ground truth (tests and benchmarks only) ----------------------------------------------------
    [[nodiscard]] double time() const { return m_time; }
    [[nodiscard]] const Conveyor &conveyor() const { return m_conveyor; }
    /// Mutable access for the IO board's wiring (IoBoardCellLink), which drives the set-point and valve.
    [[nodiscard]] Conveyor &conveyor() { return m_conveyor; }
    [[nodiscard]] Suction &suction() { return m_suction; }
    [[nodiscard]] const PartWorld &parts() const { return m_parts; }
    [[nodiscard]] const Suction &suction() const { return m_suction; }
    [[nodiscard]] const PartSpawner &spawner() const { return m_spawner; }
    [[nodiscard]] const PartCounts &counts() const { return m_parts.counts(); }
    /// Mass of the held part [kg], for MechanismSim::setPayloadMass().
    [[nodiscard]] double payloadMass() const { return m_suction.payloadMass(m_parts); }

private:
    Conveyor m_conveyor;
    PartWorld m_parts;
    PartSpawner m_spawner;
    Suction m_suction;
    double m_time = 0.0;
};

} // namespace deltapick::rig
