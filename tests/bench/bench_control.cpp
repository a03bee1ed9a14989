// deltapick-bench control: the paper's Table 4 reproduced and beaten, through the real Modbus path
// against the virtual rig with wire timing, plus the bus cycle budget and the torque comparison.
//
// For every bus configuration (19200 / 115200 baud, one shared bus / one bus per drive), every
// control law (the paper's P, PD raw, PD+LPF, PID and DeltaPick's FF+PID) and every path of the paper
// (circle r = 100 mm at constant height, helix, pure z move), the controller runs the path on the rig
// and the telemetry gives the joint error [rad] (set-point vs encoder, as the paper measured it) and
// the tool error [mm] (set-point pose vs FK of the encoders). Gains follow the loop period measured
// on the bus (a P loop with a one-cycle delay is best near Kp ≈ 0.4 / T).
#include "bench_commands.h"

#include "core/control/motion_thread.h"
#include "core/motion/path.h"
#include "core/motion/path_trajectory.h"
#include "core/rig/assembly/virtual_rig.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QThread>

#include <chrono>
#include <cmath>
#include <functional>

namespace deltapick::bench {

namespace {

using control::ControlLaw;
using control::MotionState;

bool waitUntil(const std::function<bool()> &done, int ms)
{
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
    while (std::chrono::steady_clock::now() < end) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
        if (done())
            return true;
        QThread::msleep(1);
    }
    return done();
}

struct BusSetup
{
    const char *name;
    int baud;
    rig::BusTopology topology;
};

struct Tracking
{
    double rmsJoint = 0, maxJoint = 0, rmsToolMm = 0, maxToolMm = 0;
    int samples = 0;
    bool completed = false;
    QString failure;
};

struct BusFigures
{
    double medianPeriod = 0, p99Jitter = 0, limit = 0;
};

class Session
{
public:
    Session(const BusSetup &bus, rig::DriveTrainPreset preset, const control::ControllerGains &gains)
    {
        rig::VirtualRigConfig rc;
        rc.line = {bus.baud, 10};
        rc.topology = bus.topology;
        rc.drivePreset = preset;
        rc.withCell = false;
        m_rig = std::make_unique<rig::VirtualRig>(rc);
        std::string why;
        if (!m_rig->start(&why)) {
            m_error = QString::fromStdString(why);
            return;
        }
        control::MotionConfig mc;
        mc.geometry = rc.geometry;
        mc.buses = m_rig->driveBusConfigs(bus.baud < 38400 ? 60 : 30);
        if (preset == rig::DriveTrainPreset::BonmetDirect)
            for (auto &b : mc.buses)
                for (auto &d : b.drives)
                    d.gearRatio = 1.0;
        mc.gains = gains;
        mc.followingErrorLimit = 0.0; // measure, do not trip: the paper's laws lag a lot on slow buses
        m_thread = std::make_unique<control::MotionThread>(mc);
        m_thread->start();
        m_controller = m_thread->controller();
        QObject::connect(m_controller, &control::MotionController::trajectoryFinished, m_controller,
                         [this](bool ok, const QString &message) {
                             m_finished = true;
                             m_completed = ok;
                             m_failure = message;
                         }, Qt::DirectConnection);
        m_thread->invoke([](control::MotionController &c) { c.connectDrives(); });
        if (!waitUntil([&] { return m_controller->state() == MotionState::Connected; }, 5000)) {
            m_error = QStringLiteral("drives did not connect");
            return;
        }
        const kinematics::Pose home = m_rig->initialPose();
        m_thread->invoke([home](control::MotionController &c) {
            c.referenceAt(home);
            c.enableDrives();
        });
        if (!waitUntil([&] { return m_controller->state() == MotionState::Enabled; }, 5000))
            m_error = QStringLiteral("drives did not enable");
    }

    [[nodiscard]] bool ok() const { return m_error.isEmpty(); }
    [[nodiscard]] QString error() const { return m_error; }
    rig::VirtualRig &rig() { return *m_rig; }

    /// Runs a trajectory; with `measure`, returns the tracking figures over it.
    Tracking run(std::shared_ptr<const motion::Trajectory> t, bool measure, double *peakTorque = nullptr)
    {
        Tracking r;
        m_finished = false;
        const auto from = m_thread->telemetry()->written();
        m_thread->invoke([t](control::MotionController &c) { c.runTrajectory(t); });
        double peak = 0.0;
        waitUntil([&] {
            if (peakTorque) {
                const auto g = m_rig->groundTruth();
                for (const auto &d : g.drives)
                    peak = std::max(peak, std::abs(d.motorTorque));
            }
            return m_finished.load();
        }, int(t->duration() * 1000) + 5000);
        if (peakTorque)
            *peakTorque = peak;
        r.completed = m_completed;
        r.failure = m_failure;
        if (!measure)
            return r;
        std::vector<control::TelemetrySample> s;
        m_thread->telemetry()->readSince(from, s);
        double sumJ = 0, sumT = 0;
        for (const auto &x : s) {
            if (x.state != std::int32_t(MotionState::Moving))
                continue;
            for (int j = 0; j < 4; ++j) {
                const double e = x.desired[std::size_t(j)] - x.measured[std::size_t(j)];
                sumJ += e * e;
                r.maxJoint = std::max(r.maxJoint, std::abs(e));
            }
            const double dx = x.desiredPose[0] - x.measuredPose[0], dy = x.desiredPose[1] - x.measuredPose[1],
                         dz = x.desiredPose[2] - x.measuredPose[2];
            const double et = std::sqrt(dx * dx + dy * dy + dz * dz) * 1e3;
            sumT += et * et;
            r.maxToolMm = std::max(r.maxToolMm, et);
            ++r.samples;
        }
        if (r.samples > 0) {
            r.rmsJoint = std::sqrt(sumJ / (4.0 * r.samples));
            r.rmsToolMm = std::sqrt(sumT / r.samples);
        }
        return r;
    }

    BusFigures bus()
    {
        const auto st = m_controller->statistics();
        BusFigures f;
        f.medianPeriod = st.medianPeriod;
        f.p99Jitter = st.p99Jitter;
        double limit = 0;
        for (const auto &b : m_rig->driveBusConfigs())
            limit = std::max(limit, drivebus::physicalCycleLimit(b));
        f.limit = limit;
        return f;
    }

    ~Session()
    {
        m_thread.reset();
        m_rig.reset();
    }

private:
    std::unique_ptr<rig::VirtualRig> m_rig;
    std::unique_ptr<control::MotionThread> m_thread;
    control::MotionController *m_controller = nullptr;
    QString m_error;
    std::atomic<bool> m_finished{false};
    std::atomic<bool> m_completed{false};
    QString m_failure;
};

std::shared_ptr<const motion::Trajectory> timed(std::shared_ptr<const motion::Path> path, double seconds)
{
    auto t = motion::PathTrajectory::withLaw(std::move(path), motion::MotionLaw::Polynomial345, seconds);
    return t ? std::make_shared<motion::PathTrajectory>(t.value()) : nullptr;
}

struct PaperPath
{
    const char *name;
    std::shared_ptr<const motion::Path> path;
    double seconds;
};

std::vector<PaperPath> paperPaths(const kinematics::Pose &home)
{
    const double z = home.z;
    return {
        {"circle", std::make_shared<motion::ArcPath>(motion::circlePath(0.0, 0.0, z, 0.100)), 4.0},
        {"helix", std::make_shared<motion::ArcPath>(motion::helixPath(0.0, 0.0, z, 0.100, 0.0, 4 * M_PI, 0.10)), 6.0},
        {"z move", std::make_shared<motion::LinePath>(motion::zMovePath(kinematics::Pose{0.1, 0.0, z, 0.0}, -0.10)), 1.0},
    };
}

control::ControllerGains gainsFor(ControlLaw law, double period)
{
    control::ControllerGains g;
    g.law = law;
    g.kp = 0.4 / period;
    g.ki = law == ControlLaw::Pid || law == ControlLaw::FeedForwardPid ? 0.25 * g.kp * g.kp * period : 0.0;
    g.kd = law == ControlLaw::PdRaw || law == ControlLaw::PdFiltered || law == ControlLaw::Pid ? 0.05 : 0.0;
    g.derivativeTau = 2.0 * period;
    g.maxVelocity = 6.28;
    g.integralLimit = 0.05;
    return g;
}

} // namespace

int runControl(const BenchOptions &o)
{
    std::vector<BusSetup> buses = {
        {"19200, one bus", 19200, rig::BusTopology::SharedBus},
        {"19200, bus per drive", 19200, rig::BusTopology::BusPerDrive},
        {"115200, one bus", 115200, rig::BusTopology::SharedBus},
        {"115200, bus per drive", 115200, rig::BusTopology::BusPerDrive},
    };
    std::vector<ControlLaw> laws = {ControlLaw::P, ControlLaw::PdRaw, ControlLaw::PdFiltered, ControlLaw::Pid,
                                    ControlLaw::FeedForwardPid};
    if (o.quick) {
        buses = {buses[2]};
        laws = {ControlLaw::Pid, ControlLaw::FeedForwardPid};
    }

    QJsonArray busJson, trackingJson;
    Table busTable({"bus", "median period [ms]", "p99 jitter [ms]", "physical limit [ms]", "ratio"});
    Table trackTable({"bus", "path", "law", "RMS joint [rad]", "max joint [rad]", "RMS tool [mm]", "max tool [mm]"});
    double helixDefault115Shared = -1;

    for (const BusSetup &bus : buses) {
        // Measure the period once with the default gains, then size every law's gains on it.
        double period = 0.05;
        BusFigures figures;
        {
            Session probe(bus, rig::DriveTrainPreset::KincoGeared, control::ControllerGains{});
            if (!probe.ok()) {
                std::fprintf(stderr, "%s: %s\n", bus.name, qPrintable(probe.error()));
                continue;
            }
            waitUntil([] { return false; }, 1500);
            figures = probe.bus();
            period = figures.medianPeriod > 0 ? figures.medianPeriod : period;
        }
        busTable.add({bus.name, fmt(figures.medianPeriod * 1e3), fmt(figures.p99Jitter * 1e3, 2), fmt(figures.limit * 1e3),
                      fmt(figures.medianPeriod / figures.limit, 2)});
        busJson.append(QJsonObject{{QStringLiteral("bus"), QLatin1String(bus.name)},
                                   {QStringLiteral("median_period_ms"), figures.medianPeriod * 1e3},
                                   {QStringLiteral("p99_jitter_ms"), figures.p99Jitter * 1e3},
                                   {QStringLiteral("physical_limit_ms"), figures.limit * 1e3},
                                   {QStringLiteral("ratio"), figures.medianPeriod / figures.limit}});
        for (ControlLaw law : laws) {
            Session s(bus, rig::DriveTrainPreset::KincoGeared, gainsFor(law, period));
            if (!s.ok()) {
                std::fprintf(stderr, "%s: %s\n", bus.name, qPrintable(s.error()));
                continue;
            }
            const kinematics::Pose home = s.rig().initialPose();
            for (const PaperPath &p : paperPaths(home)) {
                if (o.quick && std::string_view(p.name) != "helix")
                    continue;
                const kinematics::Pose start = p.path->startPose();
                auto approach = timed(std::make_shared<motion::LinePath>(home, start), 1.0);
                s.run(approach, false);
                waitUntil([] { return false; }, 300);
                const Tracking t = s.run(timed(p.path, p.seconds), true);
                trackTable.add({bus.name, p.name, std::string(control::controlLawName(law)),
                                t.completed ? fmt(t.rmsJoint, 5) : "failed: " + t.failure.toStdString(), fmt(t.maxJoint, 5),
                                fmt(t.rmsToolMm, 3), fmt(t.maxToolMm, 3)});
                trackingJson.append(QJsonObject{{QStringLiteral("bus"), QLatin1String(bus.name)},
                                                {QStringLiteral("path"), QLatin1String(p.name)},
                                                {QStringLiteral("law"), QString::fromLatin1(control::controlLawName(law).data())},
                                                {QStringLiteral("completed"), t.completed},
                                                {QStringLiteral("rms_joint_rad"), t.rmsJoint},
                                                {QStringLiteral("max_joint_rad"), t.maxJoint},
                                                {QStringLiteral("rms_tool_mm"), t.rmsToolMm},
                                                {QStringLiteral("max_tool_mm"), t.maxToolMm}});
                if (law == ControlLaw::FeedForwardPid && bus.baud == 115200 && bus.topology == rig::BusTopology::SharedBus
                    && std::string_view(p.name) == "helix")
                    helixDefault115Shared = t.rmsJoint;
                auto back = timed(std::make_shared<motion::LinePath>(p.path->endPose(), home), 1.0);
                s.run(back, false);
            }
        }
    }

    // Torque: the paper's circle on the geared drive train and on the first version's direct drive.
    QJsonObject torque;
    Table torqueTable({"drive train", "peak motor torque [N·m]", "rated [N·m]", "completed"});
    for (auto preset : {rig::DriveTrainPreset::KincoGeared, rig::DriveTrainPreset::BonmetDirect}) {
        const BusSetup bus{"115200, bus per drive", 115200, rig::BusTopology::BusPerDrive};
        Session s(bus, preset, gainsFor(ControlLaw::FeedForwardPid, 0.02));
        const char *name = preset == rig::DriveTrainPreset::KincoGeared ? "Kinco SME80S + 1:50" : "Bonmet direct drive";
        const double rated = preset == rig::DriveTrainPreset::KincoGeared ? 2.39 : 6.0;
        if (!s.ok()) {
            torqueTable.add({name, "-", fmt(rated, 2), "no: " + s.error().toStdString()});
            torque.insert(QLatin1String(name), QJsonObject{{QStringLiteral("completed"), false}, {QStringLiteral("error"), s.error()}});
            continue;
        }
        const kinematics::Pose home = s.rig().initialPose();
        const auto circle = std::make_shared<motion::ArcPath>(motion::circlePath(0.0, 0.0, home.z, 0.100));
        s.run(timed(std::make_shared<motion::LinePath>(home, circle->startPose()), 1.0), false);
        double peak = 0;
        const Tracking t = s.run(timed(circle, 2.0), false, &peak);
        torqueTable.add({name, fmt(peak, 2), fmt(rated, 2), t.completed ? "yes" : "no: " + t.failure.toStdString()});
        torque.insert(QLatin1String(name), QJsonObject{{QStringLiteral("peak_motor_torque_nm"), peak},
                                                        {QStringLiteral("rated_nm"), rated},
                                                        {QStringLiteral("completed"), t.completed}});
    }

    std::printf("Drive bus (4 drives, 8N1, drive latency 1 ms; limit = wire + t3.5 + latency)\n");
    busTable.print();
    std::printf("\nTracking (the paper's Table 4 format; joint error = set-point - encoder)\n");
    trackTable.print();
    std::printf("\nTorque along the paper's circle (2 s)\n");
    torqueTable.print();
    std::printf("\ntargets: cycle period <= 1.2 x limit; FF+PID helix on one 115200 bus <= 0.0007 rad RMS (paper PID: 0.0068)\n");
    printJsonLine(QJsonObject{{QStringLiteral("benchmark"), QStringLiteral("control")},
                              {QStringLiteral("buses"), busJson},
                              {QStringLiteral("tracking"), trackingJson},
                              {QStringLiteral("torque"), torque},
                              {QStringLiteral("helix_ffpid_115200_one_bus_rms_rad"), helixDefault115Shared}});
    return 0;
}

} // namespace deltapick::bench
