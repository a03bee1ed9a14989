// deltapick-bench rig: real-time factor of the virtual rig's plant — the mechanism alone, and the
// full plant step with four simulated drives, the mechanism and the cell — at a 1 kHz step.
#include "bench_commands.h"

#include "core/rig/assembly/virtual_rig.h"
#include "core/rig/mechanism/mechanism_sim.h"

#include <QJsonObject>

#include <chrono>

namespace deltapick::bench {

namespace {

/// Simulated seconds per wall second for `steps` calls of `step` at period h, median over repeats.
template<typename Step>
double realTimeFactor(int repeats, int steps, double h, Step &&step)
{
    const double ns = medianNsPerCall(repeats, steps, [&](int) { step(); });
    return h / (ns * 1e-9);
}

} // namespace

int runRig(const BenchOptions &o)
{
    const int steps = o.quick ? 2000 : 20000;
    const double h = 1e-3;

    // The mechanism alone under a constant torque that keeps it moving (drives off, no cell).
    const kinematics::DeltaKinematics kin;
    rig::MechanismSim mech(kin);
    rig::JointTorque tau;
    tau << 0.05, -0.05, 0.05, -0.05;
    mech.setMotorTorques(tau);
    int n = 0;
    const double plantFactor = realTimeFactor(o.repeats, steps, h, [&] {
        if (++n % 500 == 0) {
            tau = -tau;
            mech.setMotorTorques(tau);
        }
        mech.step();
    });

    // The full plant step: four drives' electronics + mechanism + conveyor, parts and suction.
    rig::VirtualRigConfig rc;
    rc.step = h;
    rig::VirtualRig full(rc);
    std::string why;
    const bool started = full.start(&why, false); // buses up, no plant thread: stepped here
    const double fullFactor = started ? realTimeFactor(o.repeats, steps, h, [&] { full.step(); }) : 0.0;
    full.stop();

    Table t({"plant", "real-time factor at 1 kHz", "µs per step"});
    t.add({"mechanism alone", fmt(plantFactor, 0), fmt(1e3 / plantFactor, 2)});
    t.add({"4 drives + mechanism + cell", started ? fmt(fullFactor, 0) : "not started: " + why,
           started ? fmt(1e3 / fullFactor, 2) : "-"});
    t.print();
    std::printf("target: plant >= 20x real time at 1 kHz (a 1 ms step in <= 50 µs)\n");
    printJsonLine(QJsonObject{{QStringLiteral("benchmark"), QStringLiteral("rig")},
                              {QStringLiteral("step_s"), h},
                              {QStringLiteral("steps"), steps},
                              {QStringLiteral("mechanism_real_time_factor"), plantFactor},
                              {QStringLiteral("full_plant_real_time_factor"), fullFactor}});
    return 0;
}

} // namespace deltapick::bench
