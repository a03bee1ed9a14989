// Conveyor tracking: 100 consecutive parts crossing the view at belt speed, with detection noise, missed
// detections and split blobs, keep one ID each (no switch, no duplicate), are confirmed exactly once, and
// once claimed are never offered again; predictions follow p(E) = p_c + s (E − E_c) b̂.
#include "core/vision/tracking/tracker.h"

#include <QTest>

#include <map>
#include <random>
#include <set>

using namespace deltapick::vision;

namespace {

struct SimPart
{
    double x0;      ///< [m] position at counts 0
    double y;       ///< [m]
    double angle;   ///< [rad]
    int cls;
};

} // namespace

class TestTracker : public QObject
{
    Q_OBJECT

private slots:
    void hundredParts_keepTheirIds_noDuplicates_confirmedOnce()
    {
        TrackerParams p;
        p.scale = 2e-5;        // 50 counts/mm
        p.framePeriod = 1.0 / 30.0;
        p.viewMinX = -0.45;
        p.viewMaxX = 0.45;
        p.exitX = 1.2;
        Tracker tracker(p);
        const double beltSpeed = 0.3; // [m/s]
        const double countsPerSecond = beltSpeed / p.scale;

        // Parts 60-90 mm apart along the belt, entering upstream of the view.
        std::mt19937_64 rng(42);
        std::uniform_real_distribution<double> gap(0.06, 0.09), lateral(-0.17, 0.17), angle(-1.5, 1.5);
        std::uniform_int_distribution<int> cls(0, 3);
        std::normal_distribution<double> noise(0.0, 0.0007);
        std::normal_distribution<double> angleNoise(0.0, 0.01);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        std::vector<SimPart> parts;
        double x = -0.5;
        for (int i = 0; i < 100; ++i) {
            parts.push_back({x, lateral(rng), angle(rng), cls(rng)});
            x -= gap(rng);
        }

        std::map<int, int> partOfTrack;        // track ID → part index
        std::map<int, std::set<int>> tracksOfPart;
        std::map<int, int> confirmations;
        int frames = 0;
        for (double t = 0.0;; t += p.framePeriod) {
            const double counts = countsPerSecond * t;
            std::vector<PartObservation> seen;
            std::vector<int> truth;
            for (std::size_t i = 0; i < parts.size(); ++i) {
                const double px = parts[i].x0 + p.scale * counts;
                if (px < p.viewMinX + 0.02 || px > p.viewMaxX - 0.02)
                    continue;
                if (unit(rng) < 0.15)
                    continue; // missed detection
                PartObservation o;
                o.classIndex = parts[i].cls;
                o.position = {px + noise(rng), parts[i].y + noise(rng)};
                o.angle = parts[i].angle + angleNoise(rng);
                seen.push_back(o);
                truth.push_back(int(i));
                if (unit(rng) < 0.03) { // the same part seen twice (split blob)
                    PartObservation twin = o;
                    twin.position.x += 0.0008;
                    seen.push_back(twin);
                    truth.push_back(int(i));
                }
            }
            const TrackerEvents events = tracker.update(counts, t, seen);
            for (int id : events.confirmed)
                ++confirmations[id];
            for (std::size_t k = 0; k < seen.size(); ++k) {
                const int id = events.associations[k];
                if (id == 0)
                    continue;
                const auto it = partOfTrack.find(id);
                if (it == partOfTrack.end())
                    partOfTrack[id] = truth[k];
                else
                    QVERIFY2(it->second == truth[k], qPrintable(QStringLiteral("track %1 switched from part %2 to %3")
                                                                    .arg(id).arg(it->second).arg(truth[k])));
                tracksOfPart[truth[k]].insert(id);
            }
            ++frames;
            if (parts.back().x0 + p.scale * counts > p.exitX + 0.2)
                break;
        }
        QCOMPARE(int(tracksOfPart.size()), 100);
        for (const auto &[part, ids] : tracksOfPart)
            QVERIFY2(ids.size() == 1, qPrintable(QStringLiteral("part %1 got %2 IDs").arg(part).arg(ids.size())));
        QCOMPARE(int(confirmations.size()), 100);
        for (const auto &[id, n] : confirmations)
            QCOMPARE(n, 1);
        qInfo("%d frames, gate %.2f mm", frames, tracker.gate() * 1e3);
        QVERIFY(tracker.gate() > 0.3 * p.framePeriod && tracker.gate() < 0.3 * p.framePeriod + 0.003);
    }

    void claimedParts_areNeverAvailableAgain_andPredictionsFollowTheBelt()
    {
        TrackerParams p;
        p.scale = 1e-5;
        Tracker tracker(p);
        const double cps = 0.2 / p.scale;
        std::vector<int> claimed;
        for (int f = 0; f < 40; ++f) {
            const double t = f * p.framePeriod, counts = cps * t;
            std::vector<PartObservation> seen;
            for (int i = 0; i < 3; ++i) {
                PartObservation o;
                o.classIndex = i;
                o.position = {-0.3 + 0.1 * i + p.scale * counts, 0.05 * i};
                o.angle = 0.2 * i;
                seen.push_back(o);
            }
            tracker.update(counts, t, seen);
            const std::vector<int> available = tracker.available();
            for (int id : claimed)
                QVERIFY(std::find(available.begin(), available.end(), id) == available.end());
            if (f == 5) {
                QCOMPARE(int(available.size()), 3);
                // Most downstream first: the class-2 part at the largest x.
                QCOMPARE(tracker.track(available.front())->classIndex, 2);
                const auto c = tracker.claim(available.front());
                QVERIFY(c);
                QCOMPARE(c->state, TrackState::Claimed);
                QVERIFY(!tracker.claim(available.front())); // a part is never handed out twice
                claimed.push_back(available.front());
            }
            if (f == 20) {
                QVERIFY(tracker.markPicked(claimed.front()));
                QVERIFY(!tracker.markPicked(claimed.front()));
                QVERIFY(!tracker.claim(claimed.front()));
            }
        }
        // Prediction at a later count and at a later time.
        const int id = tracker.available().front();
        const Track t = *tracker.track(id);
        const double later = tracker.conveyor().counts() + 10000;
        const auto pose = tracker.predictAtCounts(id, later);
        QVERIFY(pose);
        QVERIFY(std::abs(pose->position.x() - (t.positionAt(tracker.conveyor().counts(), p.scale, p.direction).x() + 0.1)) < 1e-9);
        const auto atTime = tracker.predictAtTime(id, tracker.conveyor().time() + 0.5);
        QVERIFY(atTime);
        QVERIFY(std::abs(atTime->position.x() - (t.positionAt(tracker.conveyor().counts(), p.scale, p.direction).x() + 0.1)) < 1e-6);
        QVERIFY(std::abs(pose->angle - t.angle) < 1e-12);
    }

    void unclaimedPartsPassingThePickWindow_areLost_withTheReason()
    {
        TrackerParams p;
        p.scale = 1e-5;
        p.exitX = 0.6;
        Tracker tracker(p);
        int lost = 0;
        for (int f = 0; f < 200; ++f) {
            const double counts = 1000.0 * f;
            std::vector<PartObservation> seen;
            const double x = -0.3 + p.scale * counts;
            if (x < p.viewMaxX) {
                PartObservation o;
                o.classIndex = 0;
                o.position = {x, 0.0};
                seen.push_back(o);
            }
            const TrackerEvents e = tracker.update(counts, f * p.framePeriod, seen);
            for (const Track &t : e.lost) {
                ++lost;
                QCOMPARE(t.lostReason, LostReason::PassedPickWindow);
                QCOMPARE(t.state, TrackState::Lost);
            }
        }
        QCOMPARE(lost, 1);
        QVERIFY(tracker.tracks().empty()); // purged once past the window
    }

    void claimedPart_passingTheExit_staysClaimed_untilThePickEnds()
    {
        // Found reading the cell's bookkeeping (issue #9, while explaining why the ASan soak's rig placed
        // more parts than the cell counted as picked): a pick near the window's end still carries its
        // part when the part's prediction passes the exit. The claimed track was lost as
        // "window_passed", the cell counted a miss, and the pick's own end found the track lost (and
        // counted it picked as well) or already purged (and counted nothing).
        TrackerParams p;
        p.scale = 1e-5;
        p.exitX = 0.6;
        Tracker tracker(p);
        int claimed = 0;
        int lost = 0;
        for (int f = 0; f < 200; ++f) {
            const double counts = 1000.0 * f;
            const double x = -0.3 + p.scale * counts;
            std::vector<PartObservation> seen;
            if (x < p.viewMaxX && claimed == 0) {
                PartObservation o;
                o.classIndex = 0;
                o.position = {x, 0.0};
                seen.push_back(o);
            }
            const TrackerEvents e = tracker.update(counts, f * p.framePeriod, seen);
            lost += int(e.lost.size());
            if (claimed == 0 && !tracker.available().empty()) {
                claimed = tracker.available().front();
                QVERIFY(tracker.claim(claimed));
            }
        }
        QVERIFY(claimed != 0);
        QCOMPARE(lost, 0); // predicted at 1.69 m by now, the exit is at 0.6 m
        QCOMPARE(tracker.track(claimed)->state, TrackState::Claimed);
        QVERIFY(tracker.markPicked(claimed));
        tracker.update(200000.0, 200 * p.framePeriod, {});
        QVERIFY(tracker.tracks().empty()); // picked and past the exit: purged
    }

    void partMissedInView_isLost_thenReacquiredWithItsId()
    {
        TrackerParams p;
        p.scale = 1e-5;
        p.maxMissesConfirmed = 2;
        Tracker tracker(p);
        int id = 0;
        for (int f = 0; f < 20; ++f) {
            const double counts = 500.0 * f;
            std::vector<PartObservation> seen;
            const bool hidden = f >= 6 && f < 10; // e.g. the robot arm passes over it
            if (!hidden) {
                PartObservation o;
                o.classIndex = 1;
                o.position = {-0.2 + p.scale * counts, 0.1};
                seen.push_back(o);
            }
            const TrackerEvents e = tracker.update(counts, f * p.framePeriod, seen);
            if (f == 0)
                id = e.created.front();
            if (f == 8)
                QCOMPARE(tracker.track(id)->state, TrackState::Lost);
            if (f == 10) {
                QCOMPARE(e.reacquired, std::vector<int>{id});
                QVERIFY(e.created.empty());
                QCOMPARE(tracker.track(id)->state, TrackState::Confirmed);
            }
        }
    }
};

QTEST_GUILESS_MAIN(TestTracker)
#include "test_tracker.moc"
