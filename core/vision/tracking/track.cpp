#include "core/vision/tracking/track.h"

namespace deltapick::vision {

const char *trackStateName(TrackState state)
{
    switch (state) {
    case TrackState::Tentative: return "tentative";
    case TrackState::Confirmed: return "confirmed";
    case TrackState::Claimed: return "claimed";
    case TrackState::Picked: return "picked";
    case TrackState::Lost: return "lost";
    }
    return "unknown";
}

const char *lostReasonName(LostReason reason)
{
    switch (reason) {
    case LostReason::None: return "none";
    case LostReason::MissedInView: return "missed in view";
    case LostReason::PassedPickWindow: return "passed the pick window";
    case LostReason::PickFailed: return "pick failed";
    }
    return "unknown";
}

} // namespace deltapick::vision
