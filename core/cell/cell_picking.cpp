// The running cell: vision results into the tracker, the pick scheduler, one pick cycle's valve and
// vacuum sequencing, and the outcome of every part.
#include "core/cell/cell_controller.h"

#include "core/control/motion_thread.h"
#include "core/io/io_board.h"

#include <QLoggingCategory>

#include <cmath>

Q_DECLARE_LOGGING_CATEGORY(lcCell)

namespace deltapick::cell {

namespace {
/// [s] a plan must be ready this long before its start: the trajectory still has to reach the motion thread.
constexpr double kPlanMargin = 0.01;
} // namespace

void CellController::onVision(const std::shared_ptr<const vision::VisionResult> &result)
{
    if (!result)
        return;
    const double now = vision::steadyNow();
    m_lastVision = now;
    ++m_counters.visionResults;
    if (result->status != vision::FrameStatus::Ok) {
        emit alarm(QStringLiteral("camera"), QStringLiteral("warning"), result->message);
        return;
    }
    if (std::isnan(result->conveyorCounts))
        return; // no encoder position yet: the frame cannot be placed on the belt
    if (!(m_state == CellState::Running || m_state == CellState::Pausing || m_state == CellState::Paused
          || m_state == CellState::Starting || m_state == CellState::Stopping))
        return;
    if (result->oversize > 0 && (m_lastOversizeAlarm == 0.0 || now - m_lastOversizeAlarm > 10.0)) {
        m_lastOversizeAlarm = now;
        emit alarm(QStringLiteral("vision"), QStringLiteral("info"),
                   QStringLiteral("%1 blob(s) larger than one part of their colour: touching parts are not picked (space them on the belt)")
                       .arg(result->oversize));
    }
    m_lastExposure = result->exposureMid;
    m_lastFrameLatency = now - result->exposureMid;
    const vision::TrackerEvents events = m_tracker.update(result->conveyorCounts, result->exposureMid, result->observations);
    emit frameLatency(now - result->exposureMid);
    m_counters.confirmed += events.confirmed.size();
    for (int id : events.created)
        if (auto t = m_tracker.track(id))
            qCDebug(lcCell, "frame %llu counts %.0f: new track %d at belt (%.4f, %.4f)", static_cast<unsigned long long>(result->sequence),
                    result->conveyorCounts, id, t->reference.x(), t->reference.y());
    for (const vision::Track &t : events.lost)
        qCDebug(lcCell, "frame %llu: track %d lost (%s) after %d hits", static_cast<unsigned long long>(result->sequence), t.id,
                vision::lostReasonName(t.lostReason), t.hits);
    for (const vision::Track &lost : events.lost) {
        if (lost.lostReason == vision::LostReason::PickFailed)
            continue; // decided when the pick failed
        if (lost.lostReason == vision::LostReason::MissedInView && lost.hits < m_config.tracker.confirmHits)
            continue; // never confirmed: not a part the cell knew
        QString reason = m_skipped.value(lost.id);
        if (reason.isEmpty())
            reason = lost.lostReason == vision::LostReason::MissedInView ? QStringLiteral("lost_in_view") : QStringLiteral("window_passed");
        decide(lost, false, reason, std::nan(""), std::nan(""), QString(), false);
    }
    if (m_state == CellState::Running)
        schedule();
}

double CellController::planLead() const
{
    return std::max(m_config.planLead, 2.0 * m_planCost + kPlanMargin);
}

void CellController::schedule()
{
    if (m_planning || m_active || m_motion != Motion::None || m_motionState != control::MotionState::Enabled)
        return;
    const double now = vision::steadyNow();
    if (now < m_nextPlanAt)
        return;
    // Command on fresh data: when the newest frame is older than maxFrameAge, the next one (at most a
    // frame period away; onVision schedules) is waited for, unless frames arrive older than that
    // anyway (a slow PC), when waiting would only cost time.
    if (m_lastExposure > 0.0 && now - m_lastExposure > m_config.maxFrameAge && m_lastFrameLatency <= m_config.maxFrameAge)
        return;
    const double earliest = now + 0.25;
    for (int id : m_tracker.available()) {
        if (m_skipped.contains(id))
            continue;
        if (planPick(id, now))
            return; // onPlanned() goes on from here
    }
    // Nothing to pick now: look again at the next vision result or when a waiting part is due.
    m_nextPlanAt = std::min(earliest, m_nextPlanAt > now ? m_nextPlanAt : earliest);
}

bool CellController::planPick(int trackId, double now)
{
    // The pick starts planLead after now, or later where planning itself takes longer on this PC (a
    // loaded or slow machine, a sanitizer build): a trajectory that reaches the motion thread after its
    // start is refused, and with a fixed lead every pick was.
    const double startAt = now + planLead();
    const double counts = m_dev.clock->countsAt(startAt);
    const auto predicted = m_tracker.predictAtCounts(trackId, counts);
    const auto track = m_tracker.track(trackId);
    if (!predicted || !track || std::isnan(counts))
        return false;
    const Bin &bin = binFor(track->classIndex);
    PickRequest request;
    request.start = m_lastTarget;
    request.partAtStart = vision::beltToRobot(m_config.robotFromBelt, {predicted->position.x(), predicted->position.y()}, predicted->height);
    Eigen::Vector3d v = beltVelocityRobot();
    v.z() = 0.0;
    request.beltVelocity = v;
    const Eigen::Vector3d axis = m_config.robotFromBelt.linear() * Eigen::Vector3d(std::cos(predicted->angle), std::sin(predicted->angle), 0.0);
    const bool oriented = track->angleSum.norm() > 0.0 && track->hits > 0;
    const double partAngle = std::atan2(axis.y(), axis.x());
    request.pickPhi = oriented ? PickPlanner::pickAngleFor(partAngle, bin.place.phi) : bin.place.phi;
    request.place = bin.place;
    // Planning takes 5-60 ms here and 150-250 ms in a sanitizer build: on this thread it would hold
    // up the valve's timers of the pick before (a late valve picks nothing) and everything else the
    // cell does. It runs on the planning thread; onPlanned() takes the result back here.
    m_planning = true;
    const std::uint64_t generation = m_pickGeneration;
    const double exposure = m_lastExposure; // the frame this pick is planned on (newer ones arrive meanwhile)
    m_planPool.start([this, trackId, now, exposure, startAt, request, generation] {
        PickPlan plan = m_planner.plan(request);
        const double planned = vision::steadyNow();
        QMetaObject::invokeMethod(this, [this, trackId, now, exposure, startAt, request, generation, planned, plan = std::move(plan)] {
            onPlanned(trackId, now, exposure, startAt, request, plan, planned, generation);
        }, Qt::QueuedConnection);
    });
    return true;
}

void CellController::onPlanned(int trackId, double now, double exposure, double startAt, const PickRequest &request, const PickPlan &plan,
                               double planned, std::uint64_t generation)
{
    m_planning = false;
    m_planCost = std::max(planned - now, 0.98 * m_planCost);
    // Meanwhile the cell may have faulted, paused or stopped, or the part may be gone: the plan is void.
    const auto track = m_tracker.track(trackId);
    const bool stillWanted = generation == m_pickGeneration && m_state == CellState::Running && !m_active && m_motion == Motion::None
                             && m_motionState == control::MotionState::Enabled && track && track->state == vision::TrackState::Confirmed;
    if (!stillWanted) {
        if (m_state == CellState::Running)
            schedule();
        return;
    }
    const double arrived = vision::steadyNow(); // the result's way back here counts too
    if (plan.verdict == PlanVerdict::Ok && arrived > startAt - kPlanMargin) {
        qCDebug(lcCell, "part %d: the plan took %.0f ms (%.0f ms to arrive), past its start; planning again with a lead of %.0f ms", trackId,
                (planned - now) * 1e3, (arrived - now) * 1e3, planLead() * 1e3);
        m_planCost = std::max(arrived - now, m_planCost);
        m_nextPlanAt = arrived; // at the next tick, from this part on
        return;
    }
    if (plan.verdict != PlanVerdict::NotYet)
        qCDebug(lcCell, "part %d (class %d, %d hits, last seen %.2f s ago) at (%.3f, %.3f, %.3f) m: %s %s", trackId, track->classIndex,
                track->hits, now - track->lastSeen, request.partAtStart.x(), request.partAtStart.y(), request.partAtStart.z(),
                planVerdictName(plan.verdict), plan.message.c_str());
    switch (plan.verdict) {
    case PlanVerdict::Ok:
        break;
    case PlanVerdict::NotYet:
        // Parts further upstream reach the window later still: wait for this one.
        m_nextPlanAt = now + std::clamp(plan.waitFor - 0.02, 0.0, 0.25);
        return;
    case PlanVerdict::PastWindow:
        m_skipped.insert(trackId, QStringLiteral("window_passed"));
        schedule();
        return;
    case PlanVerdict::OutOfReach:
        m_skipped.insert(trackId, QStringLiteral("out_of_reach"));
        schedule();
        return;
    case PlanVerdict::Infeasible:
    case PlanVerdict::BadInput:
        m_skipped.insert(trackId, QStringLiteral("out_of_reach"));
        emit alarm(QStringLiteral("cell"), QStringLiteral("warning"),
                   QStringLiteral("part %1 left alone: %2").arg(trackId).arg(QString::fromStdString(plan.message)));
        schedule();
        return;
    }
    if (!m_tracker.claim(trackId))
        return;
    const Bin &bin = binFor(track->classIndex);
    const PickCycleTimes &times = plan.trajectory->times();
    ActivePick pick;
    pick.trackId = trackId;
    pick.classIndex = track->classIndex;
    pick.firstSeen = track->firstSeen;
    pick.claimedAt = now;
    pick.startAt = startAt;
    pick.touchdownAt = startAt + times.touchdown;
    pick.liftOffAt = startAt + times.liftOff;
    pick.arrivalAt = startAt + times.arrival;
    pick.endAt = startAt + times.end;
    // Camera → command: from the mid-exposure of the newest frame the plan used to this command, planning
    // included. (It was the request time minus the newest frame at the command: negative whenever a frame
    // arrived while planning took longer than a frame period, and the database refused the part's record.)
    pick.latency = exposure > 0.0 ? vision::steadyNow() - exposure : std::nan("");
    pick.bin = bin.name;
    m_active = pick;
    m_motion = Motion::Pick;
    m_lastTarget = bin.place;
    ++m_counters.commanded;
    std::shared_ptr<const motion::Trajectory> trajectory = plan.trajectory;
    m_currentTrajectory = trajectory;
    m_currentTrajectoryStart = startAt;
    m_dev.motion->invoke([trajectory, startAt](control::MotionController &c) { c.runTrajectory(trajectory, startAt); });
    // Valve timing on the steady clock, cancelled by a newer generation (fault, abort).
    const std::uint64_t valveGeneration = ++m_pickGeneration;
    const double at0 = vision::steadyNow();
    const auto at = [at0](double t) { return std::max(0, int(std::lround((t - at0) * 1e3))); };
    QTimer::singleShot(at(pick.touchdownAt - m_config.valveLead), Qt::PreciseTimer, this, [this, valveGeneration] {
        if (valveGeneration == m_pickGeneration)
            setValve(true);
    });
    QTimer::singleShot(at(pick.arrivalAt - m_config.releaseLead), Qt::PreciseTimer, this, [this, valveGeneration] {
        if (valveGeneration == m_pickGeneration)
            setValve(false);
    });
    emit pickCommanded({trackId, plan.touchPoint, pick.touchdownAt, now});
}

void CellController::onTrajectoryFinished(bool completed, const QString &message)
{
    const Motion kind = m_motion;
    m_motion = Motion::None;
    m_currentTrajectory.reset();
    if (kind == Motion::Pick) {
        finishPick(completed, message);
    } else if (kind == Motion::Manual) {
        m_lastTarget = measuredPose();
        emit manualMoveFinished(completed, completed ? QStringLiteral("reached") : message);
    } else if (kind == Motion::Move && !completed && m_state != CellState::Fault && m_state != CellState::EStop) {
        fault(QStringLiteral("drives"), QStringLiteral("move refused or interrupted: %1").arg(message));
    }
    if (m_state == CellState::Running)
        schedule();
}

void CellController::finishPick(bool motionCompleted, const QString &why)
{
    if (!m_active)
        return;
    const ActivePick pick = *m_active;
    m_active.reset();
    const auto track = m_tracker.track(pick.trackId);
    if (!motionCompleted) {
        ++m_pickGeneration;
        setValve(false);
        m_tracker.markPickFailed(pick.trackId);
        if (track)
            decide(*track, false, QStringLiteral("aborted"), std::nan(""), pick.latency, pick.bin, false);
        // A refusal (the start came too late, the check failed) is not a device fault, but a cycle
        // the controller broke off is: the controller has already said why.
        if (why.contains(QLatin1String("refused")) || why.contains(QLatin1String("due"))) {
            emit alarm(QStringLiteral("cell"), QStringLiteral("warning"), QStringLiteral("pick of part %1 refused: %2").arg(pick.trackId).arg(why));
            m_lastTarget = measuredPose();
        }
        return;
    }
    const bool bySwitch = m_config.vacuumSwitchFitted;
    const bool picked = !bySwitch || (pick.vacuumSeen && !pick.vacuumLost);
    const double now = vision::steadyNow();
    if (picked) {
        m_tracker.markPicked(pick.trackId);
        m_consecutiveFailures = 0;
        if (track)
            decide(*track, true, QString(), now - pick.claimedAt, pick.latency, pick.bin, bySwitch);
        return;
    }
    m_tracker.markPickFailed(pick.trackId);
    const QString reason = pick.vacuumSeen ? QStringLiteral("dropped") : QStringLiteral("pick_failed");
    qCDebug(lcCell, "part %d %s: %d IO reports between touchdown + %.0f ms and arrival (%.0f ms), the last %s; "
                    "motion ended %.0f ms after the planned end",
            pick.trackId, qPrintable(reason), pick.reportsInWindow, m_config.confirmDelay * 1e3, (pick.arrivalAt - pick.touchdownAt) * 1e3,
            pick.lastReportAt > 0.0 ? qPrintable(QStringLiteral("%1 ms after touchdown").arg((pick.lastReportAt - pick.touchdownAt) * 1e3, 0, 'f', 0))
                                    : "none during the pick",
            (now - pick.endAt) * 1e3);
    if (track)
        decide(*track, false, reason, std::nan(""), pick.latency, pick.bin, false);
    if (++m_consecutiveFailures >= m_config.maxConsecutivePickFailures)
        fault(QStringLiteral("io"), QStringLiteral("vacuum did not build on %1 picks in a row: check the air supply, the valve and the cup")
                                        .arg(m_consecutiveFailures));
}

void CellController::decide(const vision::Track &track, bool picked, const QString &reason, double cycleTime, double latency,
                            const QString &bin, bool bySwitch)
{
    PartEvent e;
    e.trackId = track.id;
    e.classIndex = track.classIndex;
    e.className = track.classIndex >= 0 && std::size_t(track.classIndex) < m_config.classNames.size()
                      ? m_config.classNames[std::size_t(track.classIndex)]
                      : QStringLiteral("class %1").arg(track.classIndex);
    e.firstSeen = track.firstSeen;
    e.decidedAt = vision::steadyNow();
    e.picked = picked;
    e.reason = reason;
    e.cycleTime = cycleTime;
    e.latency = latency;
    e.bin = bin;
    e.confirmedBySwitch = bySwitch && picked;
    if (picked)
        ++m_counters.picked;
    else
        ++m_counters.misses[reason];
    m_skipped.remove(track.id);
    emit partDecided(e);
}

} // namespace deltapick::cell
