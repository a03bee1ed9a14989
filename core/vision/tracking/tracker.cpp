#include "core/vision/tracking/tracker.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace deltapick::vision {

namespace {

constexpr double kPurgeMargin = 0.1; // [m] beyond the view (or exit): a finished track can no longer be seen

} // namespace

Tracker::Tracker(TrackerParams params) : m_params(std::move(params))
{
    m_params.direction.normalize();
}

double Tracker::gate() const
{
    const double beltSpeed = std::abs(m_conveyor.speed()) * m_params.scale; // [m/s]
    return std::max(m_params.minGate, beltSpeed * m_params.framePeriod + 2.0 * m_params.detectionSigma);
}

Track *Tracker::find(int id)
{
    const auto it = std::find_if(m_tracks.begin(), m_tracks.end(), [id](const Track &t) { return t.id == id; });
    return it == m_tracks.end() ? nullptr : &*it;
}

const Track *Tracker::find(int id) const
{
    const auto it = std::find_if(m_tracks.begin(), m_tracks.end(), [id](const Track &t) { return t.id == id; });
    return it == m_tracks.end() ? nullptr : &*it;
}

bool Tracker::expectedInView(const Eigen::Vector2d &p) const
{
    return p.x() > m_params.viewMinX + m_params.viewMargin && p.x() < m_params.viewMaxX - m_params.viewMargin;
}

void Tracker::observe(Track &t, const PartObservation &o, double counts, double time)
{
    const Eigen::Vector2d seen(o.position.x, o.position.y);
    const Eigen::Vector2d atReference = seen - m_params.scale * (counts - t.referenceCounts) * m_params.direction;
    t.reference = (t.reference * double(t.hits) + atReference) / double(t.hits + 1);
    t.angleSum += Eigen::Vector2d(std::cos(2.0 * o.angle), std::sin(2.0 * o.angle));
    t.angle = 0.5 * std::atan2(t.angleSum.y(), t.angleSum.x());
    t.height = o.height;
    ++t.hits;
    t.misses = 0;
    t.lastSeen = time;
    t.lastSeenCounts = counts;
}

TrackerEvents Tracker::update(double counts, double time, const std::vector<PartObservation> &observations)
{
    m_conveyor.update(time, counts);
    TrackerEvents events;
    events.associations.assign(observations.size(), 0);
    const double g = gate();

    std::vector<Eigen::Vector2d> predicted;
    predicted.reserve(m_tracks.size());
    for (const Track &t : m_tracks)
        predicted.push_back(t.positionAt(counts, m_params.scale, m_params.direction));

    // Candidate pairs inside the gate, nearest first; deterministic tie-break on indices.
    std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;
    for (std::size_t ti = 0; ti < m_tracks.size(); ++ti)
        for (std::size_t oi = 0; oi < observations.size(); ++oi) {
            if (observations[oi].classIndex != m_tracks[ti].classIndex)
                continue;
            const Eigen::Vector2d seen(observations[oi].position.x, observations[oi].position.y);
            const double d = (seen - predicted[ti]).norm();
            if (d <= g)
                pairs.emplace_back(d, ti, oi);
        }
    std::sort(pairs.begin(), pairs.end());
    std::vector<bool> trackUsed(m_tracks.size(), false), obsUsed(observations.size(), false);
    for (const auto &[d, ti, oi] : pairs) {
        if (trackUsed[ti] || obsUsed[oi])
            continue;
        trackUsed[ti] = obsUsed[oi] = true;
        Track &t = m_tracks[ti];
        events.associations[oi] = t.id;
        if (t.state == TrackState::Picked || (t.state == TrackState::Lost && t.lostReason != LostReason::MissedInView))
            continue; // a finished part: absorb the sighting, change nothing
        if (t.state == TrackState::Lost) {
            t.state = t.hits >= m_params.confirmHits ? TrackState::Confirmed : TrackState::Tentative;
            t.lostReason = LostReason::None;
            events.reacquired.push_back(t.id);
        }
        observe(t, observations[oi], counts, time);
        if (t.state == TrackState::Tentative && t.hits >= m_params.confirmHits) {
            t.state = TrackState::Confirmed;
            events.confirmed.push_back(t.id);
        }
    }

    // Leftover detections: a duplicate of a known part, or a new part.
    for (std::size_t oi = 0; oi < observations.size(); ++oi) {
        if (obsUsed[oi])
            continue;
        const PartObservation &o = observations[oi];
        const Eigen::Vector2d seen(o.position.x, o.position.y);
        bool duplicate = false;
        for (std::size_t ti = 0; ti < m_tracks.size() && !duplicate; ++ti)
            duplicate = m_tracks[ti].classIndex == o.classIndex && (seen - predicted[ti]).norm() <= g;
        if (duplicate)
            continue;
        Track t;
        t.id = m_nextId++;
        t.classIndex = o.classIndex;
        t.reference = seen;
        t.referenceCounts = counts;
        t.firstSeen = time;
        observe(t, o, counts, time);
        if (t.hits >= m_params.confirmHits) {
            t.state = TrackState::Confirmed;
            events.confirmed.push_back(t.id);
        }
        events.created.push_back(t.id);
        events.associations[oi] = t.id;
        m_tracks.push_back(t);
        predicted.push_back(seen);
        trackUsed.push_back(true);
    }

    // Misses, exits, purging.
    for (std::size_t ti = 0; ti < m_tracks.size(); ++ti) {
        Track &t = m_tracks[ti];
        const Eigen::Vector2d &p = predicted[ti];
        if (!trackUsed[ti] && !t.isTerminal() && t.state != TrackState::Claimed && expectedInView(p)) {
            ++t.misses;
            const int limit = t.state == TrackState::Tentative ? m_params.maxMissesTentative : m_params.maxMissesConfirmed;
            if (t.misses > limit) {
                t.state = TrackState::Lost;
                t.lostReason = LostReason::MissedInView;
                events.lost.push_back(t);
            }
        }
        // A claimed track is the robot's: its part is lifted off the belt and carried to a bin while the
        // prediction runs on along the belt, so passing the exit says nothing about it. The cell ends
        // every claim (markPicked / markPickFailed, or a new tracker after a fault or manual operation).
        if ((t.state == TrackState::Confirmed || t.state == TrackState::Tentative) && p.x() > m_params.exitX) {
            t.state = TrackState::Lost;
            t.lostReason = LostReason::PassedPickWindow;
            events.lost.push_back(t);
        }
    }
    std::vector<Track> kept;
    kept.reserve(m_tracks.size());
    for (std::size_t ti = 0; ti < m_tracks.size(); ++ti) {
        const Track &t = m_tracks[ti];
        const double x = predicted[ti].x();
        const bool beyondView = x > m_params.viewMaxX + kPurgeMargin;
        if (t.isTerminal() && (beyondView || x > m_params.exitX + kPurgeMargin))
            continue;
        kept.push_back(t);
    }
    m_tracks = std::move(kept);
    return events;
}

std::vector<int> Tracker::available() const
{
    std::vector<std::pair<double, int>> ranked;
    const double counts = m_conveyor.counts();
    for (const Track &t : m_tracks)
        if (t.state == TrackState::Confirmed)
            ranked.emplace_back(-t.positionAt(counts, m_params.scale, m_params.direction).x(), t.id);
    std::sort(ranked.begin(), ranked.end());
    std::vector<int> ids;
    for (const auto &r : ranked)
        ids.push_back(r.second);
    return ids;
}

std::optional<Track> Tracker::claim(int id)
{
    Track *t = find(id);
    if (!t || t->state != TrackState::Confirmed)
        return std::nullopt;
    t->state = TrackState::Claimed;
    return *t;
}

bool Tracker::markPicked(int id)
{
    Track *t = find(id);
    if (!t || t->state != TrackState::Claimed)
        return false;
    t->state = TrackState::Picked;
    return true;
}

bool Tracker::markPickFailed(int id)
{
    Track *t = find(id);
    if (!t || t->state != TrackState::Claimed)
        return false;
    t->state = TrackState::Lost;
    t->lostReason = LostReason::PickFailed;
    return true;
}

std::optional<Track> Tracker::track(int id) const
{
    const Track *t = find(id);
    return t ? std::optional<Track>(*t) : std::nullopt;
}

std::optional<PredictedPose> Tracker::predictAtCounts(int id, double counts) const
{
    const Track *t = find(id);
    if (!t)
        return std::nullopt;
    return PredictedPose{t->positionAt(counts, m_params.scale, m_params.direction), t->angle, t->height, counts};
}

std::optional<PredictedPose> Tracker::predictAtTime(int id, double time) const
{
    if (!m_conveyor.hasPosition())
        return std::nullopt;
    return predictAtCounts(id, m_conveyor.countsAt(time));
}

} // namespace deltapick::vision
