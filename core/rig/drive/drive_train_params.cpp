#include "core/rig/drive/drive_train_params.h"

namespace deltapick::rig {

DriveTrainParams kincoSme80sWithApex50()
{
    DriveTrainParams p;
    p.name = "kinco-sme80s-apex50";
    MotorParams &m = p.motor;
    m.model = "Kinco SME80S-0075-30AAK-3LKH";
    m.ratedPower = 750.0;     // paper, model code "0075"
    m.ratedSpeed = 3000.0;    // paper, model code "30"
    m.maxSpeed = 3000.0;      // assumption: limited to the rated speed, as DeltaPick's motion limits are
    m.ratedTorque = 2.39;     // 750 W / (3000 rpm · 2π/60)
    m.peakTorque = 7.1;       // assumption: 3 × rated, usual for 80-flange 750 W servo motors
    m.ratedCurrent = 4.8;     // assumption (750 W / 220 V class motors: 4-5 A)
    m.torqueConstant = m.ratedTorque / m.ratedCurrent; // 0.50 N·m/A
    m.peakCurrent = m.peakTorque / m.torqueConstant;   // 14.3 A
    m.rotorInertia = 1.8e-4;  // assumption: 1.8 kg·cm², typical for this class
    m.encoderResolution = 10000; // assumption [U]: 2500-line incremental encoder × 4
    GearParams &g = p.gear;
    g.model = "Apex PEII 120, 1:50";
    g.ratio = 50.0;           // paper
    g.efficiency = 0.92;      // assumption: two-stage planetary, ≥ 92 % in catalogues
    g.backlash = 0.0;         // off by default; catalogues give 3-5 arcmin for two stages
    g.inertia = 0.6e-4;       // assumption: 0.6 kg·cm² at the input
    return p;
}

DriveTrainParams bonmetDirectDrive()
{
    DriveTrainParams p;
    p.name = "bonmet-direct";
    MotorParams &m = p.motor;
    m.model = "Bonmet 130-frame 6 N·m";
    m.ratedTorque = 6.0;      // paper Table 2
    m.ratedCurrent = 6.0;     // paper Table 2
    m.ratedSpeed = 2000.0;    // paper Table 2
    m.ratedPower = 1200.0;    // paper Table 2
    m.maxSpeed = 2500.0;      // assumption: usual for 130-frame 2000 rpm motors
    m.peakTorque = 18.0;      // assumption: 3 × rated
    m.torqueConstant = m.ratedTorque / m.ratedCurrent; // 1.0 N·m/A
    m.peakCurrent = m.peakTorque / m.torqueConstant;   // 18 A
    m.rotorInertia = 1.26e-3; // assumption: 12.6 kg·cm², usual for 130-frame 1.2 kW motors
    m.encoderResolution = 10000; // assumption: 2500-line incremental encoder × 4
    GearParams &g = p.gear;
    g.model = "none (direct drive)";
    g.ratio = 1.0;
    g.efficiency = 1.0;
    g.backlash = 0.0;
    g.inertia = 0.0;
    return p;
}

} // namespace deltapick::rig
