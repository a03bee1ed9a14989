#pragma once
/// One part followed along the belt. Its position is kept at a reference encoder count and carried to
/// any other count by the belt motion: p(E) = p_c + s (E − E_c) b̂ (s [m/count], b̂ the direction of
/// travel in the belt frame, which is +x after calibration). Belt frame, metres, radians.

#include <Eigen/Core>

namespace deltapick::vision {

enum class TrackState {
    Tentative,  ///< seen, not yet often enough to be trusted
    Confirmed,  ///< seen confirmHits times: available to the robot
    Claimed,    ///< handed to the robot; never available again
    Picked,     ///< the robot reported the pick
    Lost,       ///< gone: missed too often in view, passed the pick window, or the pick failed
};

enum class LostReason { None, MissedInView, PassedPickWindow, PickFailed };

[[nodiscard]] const char *trackStateName(TrackState state);
[[nodiscard]] const char *lostReasonName(LostReason reason);

struct Track
{
    int id = 0;
    TrackState state = TrackState::Tentative;
    LostReason lostReason = LostReason::None;
    int classIndex = -1;
    Eigen::Vector2d reference{0, 0};  ///< [m] mean observed position carried to referenceCounts
    double referenceCounts = 0.0;     ///< [counts] E_c
    double angle = 0.0;               ///< [rad] mean long-axis angle, (−π/2, π/2]
    double height = 0.0;              ///< [m]
    int hits = 0;                     ///< observations associated
    int misses = 0;                   ///< consecutive frames it was expected in view but not seen
    double firstSeen = 0.0;           ///< [s]
    double lastSeen = 0.0;            ///< [s]
    double lastSeenCounts = 0.0;      ///< [counts]
    Eigen::Vector2d angleSum{0, 0};   ///< Σ (cos 2θ, sin 2θ): the mean of an axis direction

    /// [m] position at encoder count `counts`.
    [[nodiscard]] Eigen::Vector2d positionAt(double counts, double scale, const Eigen::Vector2d &direction) const
    {
        return reference + scale * (counts - referenceCounts) * direction;
    }
    [[nodiscard]] bool isTerminal() const { return state == TrackState::Picked || state == TrackState::Lost; }
};

} // namespace deltapick::vision
