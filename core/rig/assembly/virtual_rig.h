#pragma once
/// The whole virtual cell behind real interfaces: four simulated Kinco FD422 drives on RS485 buses
/// served over pseudo-terminals (one shared bus or one per drive, wire timing emulated), optionally a
/// Modbus TCP gateway on loopback, the delta mechanism's dynamics, and the conveyor, parts and suction.
///
/// The plant (drives' electronics + mechanism + cell) is stepped at a fixed period (1 kHz default) in
/// its own thread, paced to real time (or free-running for benchmarks), deterministic for a seed and a
/// step. The product connects to busDevicePaths() exactly as it would to USB-RS485 adapters.
///
/// Power-up: the arms rest at `initialPose` (the robot parked on its home fixture) and every encoder
/// reads 0 there, like an incremental encoder after power-up. The product must reference the joints
/// (MotionController::referenceAt(home)) before it may move: it never sees the ground truth.
///
/// Ground truth (groundTruth()) is for tests and benchmarks; faults are injected through the
/// set/inject members from any thread.

#include "core/drivebus/bus_config.h"
#include "core/kinematics/delta_kinematics.h"
#include "core/platform/priority_inheritance_mutex.h"
#include "core/rig/bus/bus_topology.h"
#include "core/rig/bus/modbus_tcp_server.h"
#include "core/rig/bus/rtu_bus_server.h"
#include "core/rig/cell/cell_world.h"
#include "core/rig/drive/simulated_kinco_drive.h"
#include "core/rig/mechanism/mechanism_sim.h"
#include "core/rig/mechanism/paced_runner.h"

#include <array>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace deltapick::rig {

enum class DriveTrainPreset {
    KincoGeared,  ///< Kinco SME80S-0075 + Apex PEII 120 1:50 (the industrial version)
    BonmetDirect, ///< the paper's first version: Bonmet 6 N·m direct drive, no gearbox
};

struct VirtualRigConfig
{
    kinematics::DeltaGeometry geometry;
    MechanismParams mechanism;                 ///< its .drive is replaced by the preset's drive train
    DriveTrainPreset drivePreset = DriveTrainPreset::KincoGeared;
    BusTopology topology = BusTopology::SharedBus;
    modbus::SerialLine line{115200, 10};       ///< baud and bits per character (10 = 8N1)
    std::chrono::nanoseconds driveLatency{std::chrono::milliseconds(1)}; ///< drive response time [U]
    bool emulateWireTiming = true;
    std::string linkPrefix;                    ///< optional: bus i is also reachable as linkPrefix + i
    bool tcpGateway = false;                   ///< also serve the drives over Modbus TCP on loopback
    std::uint16_t tcpPort = 0;                 ///< 0: the OS chooses
    double step = 1.0e-3;                      ///< plant period [s]
    double realTimeFactor = 1.0;
    bool freeRunning = false;                  ///< benchmarks: as fast as the CPU allows
    /// [s] of simulated time (wall time at a real-time factor of 1) the plant catches up, stepping back to
    /// back, after its thread was not scheduled; beyond it the world falls behind the wall clock and
    /// lostTime() grows (PacedRunner). 0.25 s: with 10 steps (the runner's default) a 2-core PC under
    /// AddressSanitizer lost time in bursts, a belt that paused for the camera and the encoder.
    double maxCatchUp = 0.25;
    /// SCHED_FIFO priority of the plant thread and the bus threads (0 = normal scheduling; where the
    /// user may have it: platform/thread_scheduling.h). They stand for the drives' and the mechanism's
    /// own processors, which no load on the PC holds off; 40 is above DeltaPick's motion thread (30),
    /// which waits for their answers. Not for a free-running rig (it never sleeps).
    int realTimePriority = 40;
    std::optional<kinematics::Pose> initialPose; ///< default: the kinematics' home pose
    std::uint64_t seed = 1;                    ///< faults and parts
    bool withCell = true;
    CellParams cell;
    /// Motor holding brakes: engaged whenever a drive's power stage is not operating, as on a real delta
    /// (an unbraked arm falls when its drive is disabled). Holding torque at the motor [N·m]; 0 = no brakes.
    /// < 0 = the preset's: 3.2 N·m for the geared SME80S (assumption: ~1.3 × rated), 12 N·m for the direct
    /// drive, which must hold the whole arm without a gearbox (assumption; the paper names no brake).
    double brakeHoldingTorque = -1.0;
    /// Run the real IO-board firmware in simavr, its pins wired to the conveyor and the suction (needs the
    /// firmware toolchain at build time; see hasIoBoard()).
    bool withIoBoard = false;
    std::string ioBoardPortPath;               ///< optional stable path for the board's port
    /// Called inside every plant step (plant thread, rig lock held) with dt: the IO board bridge and
    /// the camera hook in here.
    std::function<void(double dt)> onStep;
};

/// A consistent copy of everything the rig knows, taken under its lock.
struct RigGroundTruth
{
    MechanismState mechanism;
    std::array<DriveSnapshot, 4> drives{};
    PartCounts parts;
    double beltSpeed = 0.0;    ///< [m/s]
    double beltPosition = 0.0; ///< [m]
    double vacuum = 0.0;       ///< [0, 1]
    std::uint64_t steps = 0;
    std::string mechanismFault;
};

class VirtualRig
{
public:
    explicit VirtualRig(VirtualRigConfig config = {});
    ~VirtualRig();
    VirtualRig(const VirtualRig &) = delete;
    VirtualRig &operator=(const VirtualRig &) = delete;

    /// Opens the pseudo-terminals (and the TCP port) and starts the plant thread unless `threaded` is
    /// false (then step() it yourself). Returns false with a reason on failure.
    bool start(std::string *why = nullptr, bool threaded = true);
    void stop();
    [[nodiscard]] bool running() const;

    /// One plant step (tests and benchmarks that run without the thread).
    void step();

    [[nodiscard]] const VirtualRigConfig &config() const { return m_config; }
    [[nodiscard]] std::vector<std::string> busDevicePaths() const;
    [[nodiscard]] std::uint16_t tcpPort() const;
    /// Whether this build can run the IO board, and the port its firmware answers on ("" without one).
    [[nodiscard]] static bool hasIoBoard();
    [[nodiscard]] std::string ioBoardPortPath() const;
    /// The drive-bus configuration that connects DeltaPick's controller to this rig's buses.
    [[nodiscard]] QVector<drivebus::DriveBusConfig> driveBusConfigs(int timeoutMs = 30) const;
    [[nodiscard]] int encoderResolution() const;
    /// Whether the plant thread, every bus thread and the IO board's simulator thread got SCHED_FIFO
    /// (each sets it as it starts; false before start() and without a plant thread).
    [[nodiscard]] bool realTime() const;
    [[nodiscard]] double gearRatio() const;
    [[nodiscard]] kinematics::Pose initialPose() const { return m_initialPose; }

    [[nodiscard]] RigGroundTruth groundTruth() const;
    /// Runs `fn` on the cell under the rig's lock (IO board bridge, camera, tests).
    void withCell(const std::function<void(CellWorld &)> &fn);
    /// Reads the cell under the rig's lock together with the steady-clock time [s] its state stands for
    /// (vision::steadyNow()'s clock). That is the wall clock to within a step, but behind it while the
    /// plant thread catches up after the host held it off: an observer that wants the world at time t
    /// (the rendered camera at mid-exposure, a benchmark's ground truth) extrapolates from this time,
    /// not from "now", or it sees the belt that much too far upstream.
    void observeCell(const std::function<void(const CellWorld &, double worldTime)> &fn) const;
    [[nodiscard]] double achievedRealTimeFactor() const;
    [[nodiscard]] std::uint64_t overruns() const;
    /// [s] the world has fallen behind the wall clock (the overruns' total; PacedRunner::lostTime()).
    [[nodiscard]] double lostTime() const;
    /// [s] the longest the plant thread has been behind its schedule (PacedRunner::maxLag()).
    [[nodiscard]] double maxLag() const;
    /// Times the host did not run the plant thread for more than 25 ms (PacedRunner::holdOffs()). The
    /// plant then runs the missed steps back to back: the drives ran on their last commands meanwhile,
    /// as real drives would while the PC froze, so a timing fault that follows is the PC's.
    [[nodiscard]] std::uint64_t holdOffs() const;
    /// [s] the longest lag of the latest hold-off (PacedRunner::lastHoldOff()).
    [[nodiscard]] double lastHoldOff() const;
    /// Times this PC held a drive bus thread off, ready to run, for more than 25 ms, all buses together
    /// (RtuBusServer::holdOffs()): its drives' replies went late meanwhile, as no real drive's would.
    [[nodiscard]] std::uint64_t busHoldOffs() const;
    /// [s] the longest wait for a CPU among the buses' latest hold-offs.
    [[nodiscard]] double lastBusHoldOff() const;

    // --- fault injection (any thread) ---------------------------------------------------------------
    void setDriveSilent(int joint, bool silent);
    void setCrcCorruption(double probability);
    void setLatencySpikes(double probability, std::chrono::nanoseconds extra);
    void injectDriveAlarm(int joint, std::uint16_t errorBits);
    void injectEncoderJump(int joint, std::int64_t increments);
    /// Pull (true) or plug back (false) the cable of bus `bus`: requests are swallowed.
    void setBusUnplugged(int bus, bool unplugged);
    /// Closes the bus's pseudo-terminal (the adapter is gone) / opens a new one (same symlink).
    void hangUpBus(int bus);
    void reopenBus(int bus);
    /// The bus's adapter hangs (true) or recovers (false): writes stall without an error (see
    /// RtuBusServer::setAdapterHung).
    void setBusAdapterHung(int bus, bool hung);
    void setConveyorStall(bool stalled);
    /// The suction's air supply fails (true) or returns (false): picks no longer build vacuum.
    void setVacuumSupplyLost(bool lost);
    /// Pulses the IO board's RESET pin (as a brown-out or a pressed reset button does); false without a board.
    bool resetIoBoard();
    [[nodiscard]] std::vector<RtuBusServer::Statistics> busStatistics() const;

private:
    void plantStep(double worldTime);
    [[nodiscard]] RtuBusServer *busOfJoint(int joint) const;

    VirtualRigConfig m_config;
    kinematics::DeltaKinematics m_kin;
    kinematics::Pose m_initialPose;
    std::array<std::shared_ptr<SimulatedKincoDrive>, 4> m_drives;
    std::array<std::int64_t, 4> m_encoderOffset{};
    std::array<bool, 4> m_braked{true, true, true, true};
    std::array<double, 4> m_brakeAngle{};       ///< joint angle where each brake locked [rad]
    std::vector<std::unique_ptr<RtuBusServer>> m_buses;
    std::unique_ptr<ModbusTcpServer> m_tcp;
    std::unique_ptr<MechanismSim> m_mechanism;
    std::unique_ptr<CellWorld> m_cell;
    std::unique_ptr<PacedRunner> m_runner;
    struct IoBoardWiring;
    std::unique_ptr<IoBoardWiring> m_io;
    /// Plant state: mechanism, cell (drives lock themselves). Priority-inheriting: the real-time plant
    /// thread waits on it while normal threads (the rendered camera, ground truth) hold it.
    mutable platform::PriorityInheritanceMutex m_mutex;
    std::uint64_t m_steps = 0;
    double m_worldTime = 0.0; ///< steady-clock time the plant state stands for (m_mutex)
    bool m_started = false;
};

} // namespace deltapick::rig
