#pragma once
/// Conveyor tracking: gives each part a stable ID across frames and runs its lifecycle
/// tentative → confirmed → claimed → picked / lost, so that a part is never queued twice.
///
/// Association: each track's position is predicted at the frame's encoder count; a detection of the same
/// class within the gate  g = v_belt · T_frame + 2 σ_det  is a candidate, and candidates are assigned
/// greedily nearest-first (one detection per track, one track per detection). A detection left over
/// within the gate of any track (a part split in two blobs, a part just picked) starts nothing. A track
/// missed too often in view is lost but kept until it leaves the view, so that a detection near it brings
/// it back with its ID instead of starting a second track for the same part.
///
/// Frames are expected in view between viewMinX and viewMaxX (belt x [m]); a track is only counted as
/// missed while it is predicted there. Confirmed tracks that pass exitX unclaimed are lost (reported with
/// the reason); a claimed one stays claimed until the cell marks it picked or failed, wherever its
/// prediction is (the part is on the robot by then). Belt frame, metres, radians, seconds.

#include "core/vision/localiser.h"
#include "core/vision/tracking/conveyor_estimator.h"
#include "core/vision/tracking/track.h"

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace deltapick::vision {

struct TrackerParams
{
    double scale = 2e-5;                    ///< [m/count] conveyor scale (belt-motion calibration)
    Eigen::Vector2d direction{1.0, 0.0};    ///< direction of travel in the belt frame (unit)
    double detectionSigma = 0.0007;         ///< [m] 1 σ position error of one detection
    double framePeriod = 1.0 / 30.0;        ///< [s]
    double minGate = 0.002;                 ///< [m] gate floor (belt stopped)
    int confirmHits = 3;                    ///< observations before a part is offered to the robot
    int maxMissesTentative = 2;             ///< consecutive misses in view that drop a tentative track
    int maxMissesConfirmed = 5;             ///< … that lose a confirmed one
    double viewMinX = -0.45;                ///< [m] belt x range the camera covers
    double viewMaxX = 0.45;
    double viewMargin = 0.03;               ///< [m] parts this close to the view edge may be cut off: not counted as missed
    double exitX = 1.5;                     ///< [m] downstream end of the pick window
};

struct TrackerEvents
{
    std::vector<int> created;     ///< new tentative tracks
    std::vector<int> confirmed;   ///< tentative → confirmed this frame (each part exactly once)
    std::vector<int> reacquired;  ///< lost-by-misses tracks seen again
    std::vector<Track> lost;      ///< tracks lost this frame, as they were then (see Track::lostReason)
    std::vector<int> associations;///< per observation: the track ID it went to, 0 = suppressed duplicate
};

struct PredictedPose
{
    Eigen::Vector2d position{0, 0};  ///< [m] belt frame
    double angle = 0.0;              ///< [rad]
    double height = 0.0;             ///< [m]
    double counts = 0.0;             ///< [counts] the encoder position it is predicted for
};

class Tracker
{
public:
    explicit Tracker(TrackerParams params = {});

    [[nodiscard]] const TrackerParams &params() const { return m_params; }

    /// One processed frame: its latched encoder count, its mid-exposure time [s], and the parts seen.
    TrackerEvents update(double counts, double time, const std::vector<PartObservation> &observations);

    /// The current gate radius [m].
    [[nodiscard]] double gate() const;

    /// Confirmed, unclaimed tracks, most downstream first.
    [[nodiscard]] std::vector<int> available() const;
    /// Confirmed → claimed; nullopt (and nothing changes) when the track is not confirmed.
    std::optional<Track> claim(int id);
    /// Claimed → picked / lost(pick failed). False when the track is not claimed.
    bool markPicked(int id);
    bool markPickFailed(int id);

    [[nodiscard]] std::optional<Track> track(int id) const;
    [[nodiscard]] const std::vector<Track> &tracks() const { return m_tracks; }

    /// Predicted pose at an encoder count, or at a steady-clock time (through the encoder estimate).
    [[nodiscard]] std::optional<PredictedPose> predictAtCounts(int id, double counts) const;
    [[nodiscard]] std::optional<PredictedPose> predictAtTime(int id, double time) const;

    [[nodiscard]] const ConveyorEstimator &conveyor() const { return m_conveyor; }

private:
    [[nodiscard]] Track *find(int id);
    [[nodiscard]] const Track *find(int id) const;
    void observe(Track &t, const PartObservation &o, double counts, double time);
    [[nodiscard]] bool expectedInView(const Eigen::Vector2d &p) const;

    TrackerParams m_params;
    ConveyorEstimator m_conveyor;
    std::vector<Track> m_tracks;
    int m_nextId = 1;
};

} // namespace deltapick::vision
