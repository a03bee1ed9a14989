#pragma once
/// The cell's states, configuration and the events it reports.
///
/// Frames: the tracker works in the calibrated belt frame (core/vision); everything the robot does is in
/// its base frame, reached through the registration's robotFromBelt. Times are steady-clock seconds
/// (vision::steadyNow) unless said otherwise.

#include "core/cell/pick_planner.h"
#include "core/kinematics/types.h"
#include "core/vision/tracking/tracker.h"

#include <Eigen/Geometry>

#include <QMetaType>
#include <QString>
#include <QStringList>

#include <vector>

namespace deltapick::cell {

/// Manual: drives enabled for jog, taught moves and programs; conveyor and valve under the operator's
/// hand; no picking. Entered from Stopped or Paused (enterManual), left by start() or stop().
enum class CellState { Stopped, Starting, Running, Pausing, Paused, Stopping, Fault, EStop, Manual };

[[nodiscard]] const char *cellStateName(CellState state);

/// Where parts of one class go.
struct Bin
{
    QString name;
    kinematics::Pose place; ///< release pose [m, rad]
};

struct CellConfig
{
    PickWindow window{{1.0, 0.0}, -0.28, 0.28}; ///< along the belt, robot frame; direction set from the registration
    PickPlannerSettings planner;
    std::vector<Bin> bins;             ///< one per class index (a class beyond the list uses the last bin)
    kinematics::Pose homePose;         ///< the robot's parking pose on its fixture: where it is referenced [m, rad]
    /// true: the first enable after connecting references the drives with the robot at homePose (the
    /// virtual rig starts parked there). false: the drives' configured zero offsets are the reference
    /// (real hardware: taken once on the home fixture and saved, docs/control.md).
    bool referenceAtHome = true;
    kinematics::Pose waitPose;         ///< where it waits at the start [m, rad]
    double safeLift = 0.05;            ///< recovery: rise this much above the current pose [m]
    double beltSpeed = 0.15;           ///< conveyor set-point [m/s]
    double fullScaleBeltSpeed = 0.30;  ///< belt speed at the IO board's full-scale set-point [m/s]
    double speedTolerance = 0.08;      ///< relative: "up to speed" [fraction]
    double speedTimeout = 6.0;         ///< conveyor must reach speed within this [s]
    double deviceTimeout = 8.0;        ///< drives / IO board / camera must be ready within this [s]
    double planLead = 0.06;            ///< a pick starts this long after it is planned [s]
    /// A pick is commanded only on a frame at most this old (mid-exposure → command); with an older
    /// one the next result, at most one frame period away, is waited for [s].
    double maxFrameAge = 0.045;
    double valveLead = 0.04;           ///< valve opens this long before touchdown [s]
    double releaseLead = 0.0;          ///< valve closes this long before arrival at the bin [s]
    double confirmDelay = 0.015;       ///< vacuum switch looked at from touchdown + this [s]
    bool vacuumSwitchFitted = true;    ///< else picks are confirmed by timing only (and reported so)
    int maxConsecutivePickFailures = 3;///< this many failed picks in a row: fault (air supply, cup)
    double cameraStaleTime = 1.0;      ///< no vision result for this long while running: fault [s]
    double cameraGrace = 0.5;          ///< camera lost / frozen for this long: fault [s]
    double conveyorScale = 2.5e-5;     ///< [m/count], from the belt-motion calibration
    Eigen::Isometry3d robotFromBelt = Eigen::Isometry3d::Identity(); ///< registration
    vision::TrackerParams tracker;
    std::vector<QString> classNames;   ///< per class index, for the records

    /// Every problem with the configuration, naming the field and its value.
    [[nodiscard]] QStringList validate() const;
};

/// What became of one part the camera confirmed.
struct PartEvent
{
    int trackId = 0;
    int classIndex = -1;
    QString className;
    double firstSeen = 0.0;  ///< [s]
    double decidedAt = 0.0;  ///< [s]
    bool picked = false;
    QString reason;          ///< empty when picked: out_of_reach, window_passed, pick_failed, dropped, aborted, lost_in_view
    double cycleTime = 0.0;  ///< claim → placed [s], NaN unless picked
    double latency = 0.0;    ///< age of the newest camera frame when the pick was commanded [s], NaN if not commanded
    QString bin;
    bool confirmedBySwitch = false; ///< false: by timing (no switch fitted) or not picked
};

/// A pick that was commanded, for whoever checks it against ground truth.
struct PickCommand
{
    int trackId = 0;
    Eigen::Vector3d touchPoint{0, 0, 0}; ///< robot frame [m]
    double touchdownAt = 0.0;            ///< [s]
    double commandedAt = 0.0;            ///< [s]
};

} // namespace deltapick::cell

Q_DECLARE_METATYPE(deltapick::cell::CellState)
Q_DECLARE_METATYPE(deltapick::cell::PartEvent)
Q_DECLARE_METATYPE(deltapick::cell::PickCommand)
