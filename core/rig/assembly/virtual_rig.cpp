#include "core/rig/assembly/virtual_rig.h"

#include "core/drives/kinco_units.h"
#include "core/rig/drive/drive_train_params.h"

#if DELTAPICK_HAVE_IO_BOARD
#include "core/rig/ioboard/io_board_cell_link.h"
#include "core/rig/ioboard/simulated_io_board.h"
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace deltapick::rig {

namespace {

DriveTrainParams trainOf(DriveTrainPreset preset)
{
    return preset == DriveTrainPreset::BonmetDirect ? bonmetDirectDrive() : kincoSme80sWithApex50();
}

} // namespace

struct VirtualRig::IoBoardWiring
{
#if DELTAPICK_HAVE_IO_BOARD
    std::unique_ptr<SimulatedIoBoard> board;
    IoBoardCellLink link;
#endif
};

bool VirtualRig::hasIoBoard()
{
    return DELTAPICK_HAVE_IO_BOARD != 0;
}

std::string VirtualRig::ioBoardPortPath() const
{
#if DELTAPICK_HAVE_IO_BOARD
    if (m_io && m_io->board)
        return m_io->board->portPath();
#endif
    return {};
}

VirtualRig::VirtualRig(VirtualRigConfig config)
    : m_config(std::move(config))
    , m_kin(m_config.geometry)
{
    m_initialPose = m_config.initialPose.value_or(m_kin.homePose());
    const DriveTrainParams train = trainOf(m_config.drivePreset);
    if (m_config.brakeHoldingTorque < 0.0)
        m_config.brakeHoldingTorque = m_config.drivePreset == DriveTrainPreset::BonmetDirect ? 12.0 : 3.2;
    m_config.mechanism.drive = jointDriveFrom(train);
    MechanismSimConfig simConfig;
    simConfig.step = m_config.step;
    m_mechanism = std::make_unique<MechanismSim>(m_kin, m_config.mechanism, simConfig);
    if (!m_mechanism->resetToPose(m_initialPose)) {
        m_initialPose = m_kin.homePose();
        m_mechanism->resetToPose(m_initialPose);
    }
    const auto q0 = m_mechanism->groundTruth().q;
    for (int j = 0; j < 4; ++j) {
        m_brakeAngle[std::size_t(j)] = q0[j];
        SimulatedKincoDriveConfig dc;
        dc.unitId = std::uint8_t(j + 1);
        dc.train = train;
        m_drives[std::size_t(j)] = std::make_shared<SimulatedKincoDrive>(dc);
        // The encoder reads 0 where the joint is at power-up.
        const double motorTurns = q0[j] * train.gear.ratio / (2.0 * std::numbers::pi);
        m_encoderOffset[std::size_t(j)] = -std::llround(motorTurns * train.motor.encoderResolution);
    }
    if (m_config.withCell) {
        CellParams cell = m_config.cell;
        cell.spawner.seed = m_config.seed;
        m_cell = std::make_unique<CellWorld>(cell);
    }
}

VirtualRig::~VirtualRig()
{
    stop();
}

bool VirtualRig::start(std::string *why, bool threaded)
{
    if (m_started)
        return true;
    try {
        RtuBusConfig base;
        base.line = m_config.line;
        base.responseLatency = m_config.driveLatency;
        base.emulateWireTiming = m_config.emulateWireTiming;
        base.seed = m_config.seed;
        base.realTimePriority = m_config.freeRunning ? 0 : m_config.realTimePriority;
        std::vector<std::shared_ptr<modbus::SlaveDevice>> devices(m_drives.begin(), m_drives.end());
        m_buses = makeRtuBuses(devices, m_config.topology, base, m_config.linkPrefix);
        for (auto &bus : m_buses)
            bus->start();
        if (m_config.withIoBoard && m_cell) {
#if DELTAPICK_HAVE_IO_BOARD
            SimulatedIoBoardOptions io;
            io.outputFullScale = m_config.cell.conveyor.setPointFullScale;
            io.portPath = m_config.ioBoardPortPath;
            io.realTimePriority = m_config.freeRunning ? 0 : m_config.realTimePriority;
            m_io = std::make_unique<IoBoardWiring>();
            m_io->board = std::make_unique<SimulatedIoBoard>(io);
            std::string ioError;
            if (!m_io->board->start(&ioError))
                throw std::runtime_error("IO board: " + ioError);
#else
            throw std::runtime_error("this build has no IO-board simulator (the firmware toolchain was missing)");
#endif
        }
        if (m_config.tcpGateway) {
            ModbusTcpServerConfig tcp;
            tcp.port = m_config.tcpPort;
            m_tcp = std::make_unique<ModbusTcpServer>(tcp);
            for (auto &d : m_drives)
                m_tcp->addDevice(d);
            m_tcp->start();
        }
    } catch (const std::exception &e) {
        if (why)
            *why = std::string("virtual rig: ") + e.what();
        m_buses.clear();
        m_tcp.reset();
        m_io.reset();
        return false;
    }
    m_started = true;
    if (threaded) {
        PacedRunnerOptions options;
        options.period = m_config.step;
        options.realTimeFactor = m_config.realTimeFactor;
        options.freeRunning = m_config.freeRunning;
        options.realTimePriority = m_config.realTimePriority;
        if (std::isfinite(m_config.maxCatchUp) && m_config.maxCatchUp > 0.0 && m_config.step > 0.0)
            options.maxCatchUpSteps = int(std::clamp(std::lround(m_config.maxCatchUp / m_config.step), 1L, 100000L));
        m_runner = std::make_unique<PacedRunner>(options);
        m_runner->start([this, runner = m_runner.get()] {
            plantStep(runner->stepDue());
            return true;
        });
    }
    return true;
}

void VirtualRig::stop()
{
    if (m_runner)
        m_runner->stop();
    m_runner.reset();
    for (auto &bus : m_buses)
        bus->stop();
    m_buses.clear();
    if (m_tcp)
        m_tcp->stop();
    m_tcp.reset();
#if DELTAPICK_HAVE_IO_BOARD
    if (m_io && m_io->board)
        m_io->board->stop();
#endif
    m_io.reset();
    m_started = false;
}

bool VirtualRig::running() const
{
    return m_runner && m_runner->running();
}

namespace {

double steadySeconds()
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

} // namespace

void VirtualRig::step()
{
    plantStep(steadySeconds());
}

void VirtualRig::plantStep(double worldTime)
{
    std::lock_guard lock(m_mutex);
    m_worldTime = worldTime;
    const double h = m_mechanism->stepSize();
    const MechanismState &s = m_mechanism->groundTruth();
    JointTorque tau = JointTorque::Zero();
    const auto &drive = m_config.mechanism.drive;
    for (int j = 0; j < 4; ++j) {
        const auto uj = std::size_t(j);
        tau[j] = m_drives[uj]->update(h, DriveFeedback{s.q[j], s.qd[j], m_encoderOffset[uj]});
        // Holding brake: released only while the power stage runs (operation enabled or braking a
        // quick stop). Modelled as a critically damped lock at the joint with ω_n = 150 rad/s on the
        // joint's own inertia (ω h = 0.15 and c h / I = 0.3 at 1 ms: well inside the stable range),
        // limited to the brake's holding torque at the motor.
        const auto state = m_drives[uj]->snapshot().state;
        const bool powered = state == drives::ds402::State::OperationEnabled || state == drives::ds402::State::QuickStopActive;
        if (!powered && m_config.brakeHoldingTorque > 0.0) {
            if (!m_braked[uj])
                m_brakeAngle[uj] = s.q[j];
            m_braked[uj] = true;
            const double inertia = drive.reflectedInertia() + m_config.mechanism.armInertia(m_config.geometry.upperArm);
            constexpr double omega = 150.0;
            const double kJoint = inertia * omega * omega, cJoint = 2.0 * inertia * omega;
            const double jointTorque = -(kJoint * (s.q[j] - m_brakeAngle[uj]) + cJoint * s.qd[j]);
            const double motorTorque = jointTorque / (drive.gearRatio * drive.efficiency);
            tau[j] += std::clamp(motorTorque, -m_config.brakeHoldingTorque, m_config.brakeHoldingTorque);
        } else {
            m_braked[uj] = false;
        }
    }
    m_mechanism->setMotorTorques(tau);
    m_mechanism->step();
    if (m_cell) {
#if DELTAPICK_HAVE_IO_BOARD
        if (m_io && m_io->board)
            m_io->link.exchange(*m_io->board, m_cell->conveyor(), m_cell->suction());
#endif
        const MechanismState &after = m_mechanism->groundTruth();
        m_cell->step(h, after.pose.position(), after.pose.phi);
        m_mechanism->setPayloadMass(m_cell->payloadMass());
    }
    if (m_config.onStep)
        m_config.onStep(h);
    ++m_steps;
}

std::vector<std::string> VirtualRig::busDevicePaths() const
{
    std::vector<std::string> paths;
    for (const auto &bus : m_buses)
        paths.push_back(bus->clientPath());
    return paths;
}

std::uint16_t VirtualRig::tcpPort() const
{
    return m_tcp ? m_tcp->port() : 0;
}

bool VirtualRig::realTime() const
{
    if (!m_runner || !m_runner->realTime() || m_buses.empty())
        return false;
#if DELTAPICK_HAVE_IO_BOARD
    if (m_io && m_io->board && !m_io->board->realTime())
        return false;
#endif
    return std::all_of(m_buses.begin(), m_buses.end(), [](const auto &bus) { return bus->realTime(); });
}

int VirtualRig::encoderResolution() const
{
    return trainOf(m_config.drivePreset).motor.encoderResolution;
}

double VirtualRig::gearRatio() const
{
    return trainOf(m_config.drivePreset).gear.ratio;
}

QVector<drivebus::DriveBusConfig> VirtualRig::driveBusConfigs(int timeoutMs) const
{
    QVector<drivebus::DriveBusConfig> buses;
    const auto paths = busDevicePaths();
    for (std::size_t b = 0; b < paths.size(); ++b) {
        drivebus::DriveBusConfig bus;
        bus.name = QStringLiteral("bus %1").arg(b + 1);
        bus.portName = QString::fromStdString(paths[b]);
        bus.baud = m_config.line.baud;
        bus.parity = m_config.line.bitsPerChar == 11 ? 'E' : 'N';
        bus.timeoutMs = timeoutMs;
        bus.driveLatencyUs = int(std::chrono::duration_cast<std::chrono::microseconds>(m_config.driveLatency).count());
        const int first = m_config.topology == BusTopology::SharedBus ? 0 : int(b);
        const int last = m_config.topology == BusTopology::SharedBus ? 3 : int(b);
        for (int j = first; j <= last; ++j) {
            drivebus::DriveChannelConfig d;
            d.slaveId = j + 1;
            d.joint = j;
            d.encoderResolution = encoderResolution();
            d.gearRatio = gearRatio();
            bus.drives << d;
        }
        buses << bus;
    }
    return buses;
}

RigGroundTruth VirtualRig::groundTruth() const
{
    RigGroundTruth g;
    {
        std::lock_guard lock(m_mutex);
        g.mechanism = m_mechanism->groundTruth();
        g.steps = m_steps;
        if (m_mechanism->fault() != MechanismFault::None)
            g.mechanismFault = m_mechanism->faultMessage();
        if (m_cell) {
            g.parts = m_cell->counts();
            g.beltSpeed = m_cell->conveyor().speed();
            g.beltPosition = m_cell->conveyor().position();
            g.vacuum = m_cell->suction().vacuum();
        }
    }
    for (std::size_t j = 0; j < 4; ++j)
        g.drives[j] = m_drives[j]->snapshot();
    return g;
}

void VirtualRig::withCell(const std::function<void(CellWorld &)> &fn)
{
    std::lock_guard lock(m_mutex);
    if (m_cell)
        fn(*m_cell);
}

void VirtualRig::observeCell(const std::function<void(const CellWorld &, double worldTime)> &fn) const
{
    std::lock_guard lock(m_mutex);
    if (m_cell)
        fn(*m_cell, m_steps > 0 ? m_worldTime : steadySeconds());
}

double VirtualRig::achievedRealTimeFactor() const
{
    return m_runner ? m_runner->achievedRealTimeFactor() : 0.0;
}

std::uint64_t VirtualRig::overruns() const
{
    return m_runner ? m_runner->overruns() : 0;
}

double VirtualRig::lostTime() const
{
    return m_runner ? m_runner->lostTime() : 0.0;
}

double VirtualRig::maxLag() const
{
    return m_runner ? m_runner->maxLag() : 0.0;
}

std::uint64_t VirtualRig::holdOffs() const
{
    return m_runner ? m_runner->holdOffs() : 0;
}

double VirtualRig::lastHoldOff() const
{
    return m_runner ? m_runner->lastHoldOff() : 0.0;
}

std::uint64_t VirtualRig::busHoldOffs() const
{
    std::uint64_t n = 0;
    for (const auto &bus : m_buses)
        n += bus->holdOffs();
    return n;
}

double VirtualRig::lastBusHoldOff() const
{
    double longest = 0.0;
    for (const auto &bus : m_buses)
        longest = std::max(longest, bus->lastHoldOff());
    return longest;
}

RtuBusServer *VirtualRig::busOfJoint(int joint) const
{
    if (m_buses.empty() || joint < 0 || joint > 3)
        return nullptr;
    return m_config.topology == BusTopology::SharedBus ? m_buses.front().get() : m_buses[std::size_t(joint)].get();
}

void VirtualRig::setDriveSilent(int joint, bool silent)
{
    if (RtuBusServer *bus = busOfJoint(joint))
        bus->setUnitSilent(std::uint8_t(joint + 1), silent);
    if (m_tcp)
        m_tcp->setUnitSilent(std::uint8_t(joint + 1), silent);
}

void VirtualRig::setCrcCorruption(double probability)
{
    for (auto &bus : m_buses)
        bus->setCrcCorruptionProbability(probability);
}

void VirtualRig::setLatencySpikes(double probability, std::chrono::nanoseconds extra)
{
    for (auto &bus : m_buses)
        bus->setLatencySpikes(probability, extra);
}

void VirtualRig::injectDriveAlarm(int joint, std::uint16_t errorBits)
{
    if (joint >= 0 && joint < 4)
        m_drives[std::size_t(joint)]->injectAlarm(errorBits);
}

void VirtualRig::injectEncoderJump(int joint, std::int64_t increments)
{
    if (joint >= 0 && joint < 4)
        m_drives[std::size_t(joint)]->injectEncoderJump(increments);
}

void VirtualRig::setBusUnplugged(int bus, bool unplugged)
{
    if (bus >= 0 && bus < int(m_buses.size()))
        m_buses[std::size_t(bus)]->setUnplugged(unplugged);
}

void VirtualRig::hangUpBus(int bus)
{
    if (bus >= 0 && bus < int(m_buses.size()))
        m_buses[std::size_t(bus)]->hangUp();
}

void VirtualRig::reopenBus(int bus)
{
    if (bus >= 0 && bus < int(m_buses.size()))
        m_buses[std::size_t(bus)]->reopen();
}

void VirtualRig::setBusAdapterHung(int bus, bool hung)
{
    if (bus >= 0 && bus < int(m_buses.size()))
        m_buses[std::size_t(bus)]->setAdapterHung(hung);
}

void VirtualRig::setConveyorStall(bool stalled)
{
    withCell([stalled](CellWorld &c) { c.setConveyorStall(stalled); });
}

void VirtualRig::setVacuumSupplyLost(bool lost)
{
    withCell([lost](CellWorld &c) { c.suction().setSupplyLost(lost); });
}

bool VirtualRig::resetIoBoard()
{
    if (!m_io || !m_io->board)
        return false;
    m_io->board->resetBoard();
    return true;
}

std::vector<RtuBusServer::Statistics> VirtualRig::busStatistics() const
{
    std::vector<RtuBusServer::Statistics> s;
    for (const auto &bus : m_buses)
        s.push_back(bus->statistics());
    return s;
}

} // namespace deltapick::rig
