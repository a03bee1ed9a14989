#pragma once
/// What a program runs on: the cell's manual mode (CellProgramHost) or, in tests, a fake.

#include "core/kinematics/types.h"

#include <QString>

namespace deltapick::teach {

/// Every move the host accepts ends with exactly one call of ProgramRunner::onMoveFinished (also a
/// stopped or refused one; a refusal may report at once, from inside moveTo).
class ProgramHost
{
public:
    virtual ~ProgramHost() = default;
    /// Starts a checked move to `target` [m, rad] at `speed` (fraction (0, 1] of the robot's limits).
    virtual void moveTo(const kinematics::Pose &target, double speed) = 0;
    /// Opens or closes the vacuum valve: "" or why it was refused.
    virtual QString setVacuum(bool on) = 0;
    /// Sets the conveyor [m/s]: "" or why it was refused.
    virtual QString setConveyor(double speed) = 0;
    /// Stops the move under way at once (along its path).
    virtual void stopMotion() = 0;

protected:
    ProgramHost() = default;
    ProgramHost(const ProgramHost &) = default;
    ProgramHost &operator=(const ProgramHost &) = default;
};

} // namespace deltapick::teach
