// deltapick-bench kinematics: ns per call of 4-arm IK, FK, Jacobian and per-sample trajectory check,
// for each platform model, on seeded random reachable poses.
#include "bench_commands.h"

#include "core/kinematics/delta_kinematics.h"
#include "core/kinematics/workspace.h"
#include "core/motion/path.h"
#include "core/motion/path_trajectory.h"
#include "core/motion/trajectory_check.h"

#include <QJsonObject>

#include <cmath>
#include <random>
#include <vector>

namespace deltapick::bench {

using namespace deltapick::kinematics;

namespace {

struct ModelFigures
{
    double ikNs = 0, fkNs = 0, jacobianNs = 0;
    double fkIterations = 0;
    double checkNsPerSample = 0;
    int checkSamples = 0;
};

std::vector<Pose> reachablePoses(const DeltaKinematics &kin, std::size_t count, unsigned seed,
                                 std::vector<JointVector> &joints)
{
    std::mt19937_64 rng(seed);
    const Pose home = kin.homePose();
    std::uniform_real_distribution<double> xy(-0.25, 0.25), dz(-0.15, 0.15), phi(-1.2, 1.2);
    std::vector<Pose> poses;
    while (poses.size() < count) {
        const Pose p{xy(rng), xy(rng), home.z + dz(rng), phi(rng)};
        const IkResult r = kin.inverse(p);
        if (r.ok()) {
            poses.push_back(p);
            joints.push_back(r.joints);
        }
    }
    return poses;
}

ModelFigures measure(PlatformKind kind, const BenchOptions &o)
{
    const DeltaKinematics kin(DeltaGeometry::defaultFor(kind));
    std::vector<JointVector> joints;
    const std::size_t n = o.quick ? 2000 : 20000;
    const auto poses = reachablePoses(kin, n, o.seed, joints);
    ModelFigures f;
    f.ikNs = medianNsPerCall(o.repeats, int(n), [&](int i) { keep(kin.inverse(poses[std::size_t(i)])); });
    // FK warm-started from a pose 1 mm / 10 mrad away, as in a control loop that tracks the last pose.
    std::vector<Pose> guesses;
    for (const Pose &p : poses)
        guesses.push_back(Pose{p.x + 1e-3, p.y - 1e-3, p.z + 1e-3, p.phi + 1e-2});
    f.fkNs = medianNsPerCall(o.repeats, int(n), [&](int i) {
        keep(kin.forward(joints[std::size_t(i)], guesses[std::size_t(i)]));
    });
    double its = 0;
    for (std::size_t i = 0; i < n; ++i)
        its += kin.forward(joints[i], guesses[i]).iterations;
    f.fkIterations = its / double(n);
    f.jacobianNs = medianNsPerCall(o.repeats, int(n), [&](int i) {
        keep(kin.jacobian(poses[std::size_t(i)], joints[std::size_t(i)]));
    });
    // Whole-trajectory pre-check: the paper's circle (r = 100 mm, 4 s) sampled every 1 ms, IK with
    // continuity plus joint speed/acceleration/jerk checks, per sample.
    const Pose home = kin.homePose();
    auto circle = std::make_shared<motion::ArcPath>(motion::circlePath(0.0, 0.0, home.z, 0.100));
    const auto trajectory = motion::PathTrajectory::withLaw(circle, motion::MotionLaw::Polynomial345, 4.0);
    if (trajectory) {
        const auto limits = motion::JointLimits::from(motion::DriveTrain{});
        const motion::TrajectoryCheck first = motion::checkTrajectory(trajectory.value(), kin, limits, 1e-3);
        // A model that cannot follow the circle stops at its first failing sample: divide by what was checked.
        f.checkSamples = first.ok() ? 4001 : first.sample + 1;
        f.checkNsPerSample = medianNsPerCall(o.repeats, 1, [&](int) {
                                 keep(motion::checkTrajectory(trajectory.value(), kin, limits, 1e-3));
                             }) / double(std::max(1, f.checkSamples));
    }
    return f;
}

/// libm costs measured in the same run: machines differ by 3× in libm speed, so the IK figure is
/// also reported against the cost of the four inverse-trigonometric calls it cannot avoid.
struct LibmBaseline
{
    double atan2Ns = 0, asinNs = 0, sqrtNs = 0;
};

LibmBaseline measureLibm(const BenchOptions &o)
{
    std::mt19937_64 rng(o.seed);
    std::uniform_real_distribution<double> d(-0.7, 0.7);
    std::vector<double> x(4096);
    for (double &v : x)
        v = d(rng);
    const int n = int(x.size());
    LibmBaseline b;
    b.atan2Ns = medianNsPerCall(o.repeats, n, [&](int i) { keep(std::atan2(x[std::size_t(i)], 0.5)); });
    b.asinNs = medianNsPerCall(o.repeats, n, [&](int i) { keep(std::asin(x[std::size_t(i)])); });
    b.sqrtNs = medianNsPerCall(o.repeats, n, [&](int i) { keep(std::sqrt(x[std::size_t(i)] + 1.0)); });
    return b;
}

} // namespace

int runKinematics(const BenchOptions &o)
{
    const LibmBaseline libm = measureLibm(o);
    Table table({"platform model", "IK [ns]", "FK [ns]", "FK iterations", "Jacobian [ns]", "path check [ns/sample]"});
    QJsonObject json{{QStringLiteral("benchmark"), QStringLiteral("kinematics")},
                     {QStringLiteral("repeats"), o.repeats},
                     {QStringLiteral("seed"), double(o.seed)}};
    QJsonObject models;
    for (auto kind : {PlatformKind::ArticulatedPlate, PlatformKind::PaperRigid, PlatformKind::ThreeArmsRotary}) {
        const ModelFigures f = measure(kind, o);
        table.add({platformKindName(kind), fmt(f.ikNs), fmt(f.fkNs), fmt(f.fkIterations, 2), fmt(f.jacobianNs),
                   fmt(f.checkNsPerSample)});
        models.insert(QString::fromLatin1(platformKindName(kind)),
                      QJsonObject{{QStringLiteral("ik_ns"), f.ikNs},
                                  {QStringLiteral("fk_ns"), f.fkNs},
                                  {QStringLiteral("fk_iterations"), f.fkIterations},
                                  {QStringLiteral("jacobian_ns"), f.jacobianNs},
                                  {QStringLiteral("path_check_ns_per_sample"), f.checkNsPerSample},
                                  {QStringLiteral("path_check_samples"), f.checkSamples}});
    }
    table.print();
    const double ikDefault = models.value(QStringLiteral("articulated-plate")).toObject().value(QStringLiteral("ik_ns")).toDouble();
    std::printf("\nlibm in this run: atan2 %.1f ns, asin %.1f ns, sqrt %.1f ns; default-model IK = %.2f x (4 x asin)\n",
                libm.atan2Ns, libm.asinNs, libm.sqrtNs, ikDefault / (4 * libm.asinNs));
    std::printf("targets: IK <= 100 ns, FK <= 1500 ns (4-arm IK, FK warm-started 1 mm / 10 mrad away)\n");
    json.insert(QStringLiteral("models"), models);
    json.insert(QStringLiteral("libm_atan2_ns"), libm.atan2Ns);
    json.insert(QStringLiteral("libm_asin_ns"), libm.asinNs);
    json.insert(QStringLiteral("libm_sqrt_ns"), libm.sqrtNs);
    json.insert(QStringLiteral("ik_over_4_asin"), ikDefault / (4 * libm.asinNs));
    printJsonLine(json);
    return 0;
}

} // namespace deltapick::bench
