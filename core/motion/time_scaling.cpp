#include "core/motion/time_scaling.h"

#include "core/motion/joint_rates.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace deltapick::motion {

using kinematics::JointVector;

const char *rateKindName(RateKind kind)
{
    switch (kind) {
    case RateKind::Velocity: return "velocity";
    case RateKind::Acceleration: return "acceleration";
    case RateKind::Jerk: return "jerk";
    }
    return "unknown";
}

namespace {

struct Evaluation
{
    bool ok = false;
    JointVector joints = JointVector::Zero();
    JointRates rates;
};

Evaluation evaluate(const MotionShape &shape, const kinematics::DeltaKinematics &kin, double tau,
                    const JointVector *previous, std::string *why)
{
    Evaluation ev;
    const ShapeSample s = shape.sampleShape(tau);
    const kinematics::IkResult ik = kin.inverseChecked(s.pose, previous);
    if (!ik.ok()) {
        if (why)
            *why = ik.message();
        return ev;
    }
    ev.joints = ik.joints;
    if (!jointRates(kin, s.pose, ik.joints, s.d1, s.d2, s.d3, ev.rates)) {
        if (why)
            *why = "serial singularity (an arm is stretched or folded)";
        return ev;
    }
    ev.ok = true;
    return ev;
}

double rate(const JointRates &r, RateKind kind, Eigen::Index joint)
{
    switch (kind) {
    case RateKind::Velocity: return std::abs(r.velocity[joint]);
    case RateKind::Acceleration: return std::abs(r.acceleration[joint]);
    case RateKind::Jerk: return std::abs(r.jerk[joint]);
    }
    return 0.0;
}

/// Duration at which `peak` [rad/τ^k] just meets `limit` [rad/s^k].
double durationFor(RateKind kind, double peak, double limit)
{
    switch (kind) {
    case RateKind::Velocity: return peak / limit;
    case RateKind::Acceleration: return std::sqrt(peak / limit);
    case RateKind::Jerk: return std::cbrt(peak / limit);
    }
    return 0.0;
}

} // namespace

Result<TimeScaling> minimumDuration(const MotionShape &shape, const kinematics::DeltaKinematics &kin,
                                    const JointLimits &limits, const TimeScalingOptions &options)
{
    if (options.samples < 8)
        return MotionError{"samples", static_cast<double>(options.samples), "must be >= 8"};
    if (!(options.safetyFactor >= 1.0 && std::isfinite(options.safetyFactor)))
        return MotionError{"safetyFactor", options.safetyFactor, "must be finite and >= 1"};
    if (options.refineIterations < 0)
        return MotionError{"refineIterations", static_cast<double>(options.refineIterations), "must be >= 0"};
    const std::array<std::pair<RateKind, double>, 3> limitOf{
        {{RateKind::Velocity, limits.maxVelocity},
         {RateKind::Acceleration, limits.maxAcceleration},
         {RateKind::Jerk, limits.maxJerk}}};
    const std::array<const char *, 3> limitName{"maxVelocity", "maxAcceleration", "maxJerk"};
    bool any = false;
    for (std::size_t m = 0; m < 3; ++m) {
        if (auto e = requireNonNegative(limitName[m], limitOf[m].second))
            return MotionError{e->parameter, e->value, "must be finite and >= 0 (0 = not limited)"};
        any = any || limitOf[m].second > 0.0;
    }
    if (!any)
        return MotionError{"maxVelocity", 0.0, "at least one joint limit must be > 0"};

    const auto n = static_cast<std::size_t>(options.samples);
    std::vector<Evaluation> grid(n + 1);
    std::string why;
    for (std::size_t k = 0; k <= n; ++k) {
        const double tau = static_cast<double>(k) / static_cast<double>(n);
        grid[k] = evaluate(shape, kin, tau, k > 0 ? &grid[k - 1].joints : nullptr, &why);
        if (!grid[k].ok)
            return MotionError{"tau", tau, why};
    }

    TimeScaling result;
    const int joints = 4;
    struct Candidate
    {
        RateKind kind;
        Eigen::Index joint;
        std::size_t k;
        double peak;
        double limit;
    };
    std::vector<Candidate> candidates;
    double rawWorst = 0.0;
    for (const auto &[kind, limit] : limitOf) {
        for (Eigen::Index i = 0; i < joints; ++i) {
            std::size_t best = 0;
            double peak = 0.0;
            for (std::size_t k = 0; k <= n; ++k) {
                const double r = rate(grid[k].rates, kind, i);
                if (r > peak) {
                    peak = r;
                    best = k;
                }
            }
            switch (kind) {
            case RateKind::Velocity: result.peakVelocity[i] = peak; break;
            case RateKind::Acceleration: result.peakAcceleration[i] = peak; break;
            case RateKind::Jerk: result.peakJerk[i] = peak; break;
            }
            if (limit > 0.0 && peak > 0.0) {
                candidates.push_back({kind, i, best, peak, limit});
                rawWorst = std::max(rawWorst, durationFor(kind, peak, limit));
            }
        }
    }
    if (candidates.empty())
        return result; // nothing moves: duration 0

    // Refine only the peaks that could bind: grid error is far below 10 %, so a peak whose raw
    // duration is more than 10 % below the worst cannot overtake it.
    constexpr double kGolden = 0.6180339887498949;
    double worst = 0.0;
    for (Candidate &c : candidates) {
        double peakTau = static_cast<double>(c.k) / static_cast<double>(n);
        if (options.refineIterations > 0 && durationFor(c.kind, c.peak, c.limit) >= 0.9 * rawWorst) {
            double lo = static_cast<double>(c.k > 0 ? c.k - 1 : 0) / static_cast<double>(n);
            double hi = static_cast<double>(std::min(c.k + 1, n)) / static_cast<double>(n);
            const JointVector &prev = grid[c.k].joints;
            auto f = [&](double tau) {
                const Evaluation ev = evaluate(shape, kin, tau, &prev, nullptr);
                return ev.ok ? rate(ev.rates, c.kind, c.joint) : 0.0;
            };
            double x1 = hi - kGolden * (hi - lo), x2 = lo + kGolden * (hi - lo);
            double f1 = f(x1), f2 = f(x2);
            for (int it = 0; it < options.refineIterations; ++it) {
                if (f1 > f2) {
                    hi = x2;
                    x2 = x1;
                    f2 = f1;
                    x1 = hi - kGolden * (hi - lo);
                    f1 = f(x1);
                } else {
                    lo = x1;
                    x1 = x2;
                    f1 = f2;
                    x2 = lo + kGolden * (hi - lo);
                    f2 = f(x2);
                }
            }
            const double refined = std::max(f1, f2);
            if (refined > c.peak) {
                c.peak = refined;
                peakTau = f1 > f2 ? x1 : x2;
                switch (c.kind) {
                case RateKind::Velocity: result.peakVelocity[c.joint] = refined; break;
                case RateKind::Acceleration: result.peakAcceleration[c.joint] = refined; break;
                case RateKind::Jerk: result.peakJerk[c.joint] = refined; break;
                }
            }
        }
        const double T = durationFor(c.kind, c.peak, c.limit);
        if (T > worst) {
            worst = T;
            result.limitedBy = c.kind;
            result.joint = static_cast<int>(c.joint);
            result.tau = peakTau;
        }
    }
    result.exactDuration = worst;
    result.duration = worst * options.safetyFactor;
    return result;
}

} // namespace deltapick::motion
