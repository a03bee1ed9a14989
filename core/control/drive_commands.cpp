#include "core/control/drive_commands.h"

#include "core/drivebus/kinco_requests.h"
#include "core/drives/ds402.h"

namespace deltapick::control {

using drivebus::Transaction;
using drivebus::TransactionBatch;
namespace cw = drives::ds402::control;

namespace {

Transaction write(int drive, const QModbusDataUnit &unit)
{
    return {Transaction::Kind::Write, drive, unit};
}

Transaction read(int drive, const QModbusDataUnit &unit)
{
    return {Transaction::Kind::Read, drive, unit};
}

} // namespace

TransactionBatch cyclicReadBatch(const drivebus::DriveBusConfig &bus, int statusDrive)
{
    TransactionBatch b;
    for (int d = 0; d < int(bus.drives.size()); ++d)
        b << read(d, drivebus::readPositionRequest());
    if (statusDrive >= 0 && statusDrive < int(bus.drives.size()))
        b << read(statusDrive, drivebus::readStatuswordRequest());
    return b;
}

TransactionBatch cyclicWriteBatch(const drivebus::DriveBusConfig &bus, const Eigen::Vector4d &jointVelocity)
{
    TransactionBatch b;
    for (int d = 0; d < int(bus.drives.size()); ++d) {
        const auto &drive = bus.drives[d];
        b << write(d, drivebus::writeVelocityRequest(drive, jointVelocity[drive.joint]));
    }
    return b;
}

TransactionBatch enableBatch(const drivebus::DriveBusConfig &bus)
{
    TransactionBatch b;
    for (int d = 0; d < int(bus.drives.size()); ++d) {
        const auto &drive = bus.drives[d];
        b << write(d, drivebus::writeVelocityRequest(drive, 0.0))
          << write(d, drivebus::writeControlwordRequest(cw::DisableVoltage))
          << write(d, drivebus::writeControlwordRequest(cw::FaultReset))
          << write(d, drivebus::writeControlwordRequest(cw::Shutdown))
          << write(d, drivebus::writeOperationModeRequest(drive.operationMode))
          << write(d, drivebus::writeControlwordRequest(cw::SwitchOn))
          << write(d, drivebus::writeControlwordRequest(cw::EnableOperation));
    }
    return b;
}

TransactionBatch statusBatch(const drivebus::DriveBusConfig &bus)
{
    TransactionBatch b;
    for (int d = 0; d < int(bus.drives.size()); ++d)
        b << read(d, drivebus::readStatuswordRequest()) << read(d, drivebus::readErrorStateRequest());
    return b;
}

TransactionBatch controlwordBatch(const drivebus::DriveBusConfig &bus, std::uint16_t controlword)
{
    TransactionBatch b;
    for (int d = 0; d < int(bus.drives.size()); ++d)
        b << write(d, drivebus::writeVelocityRequest(bus.drives[d], 0.0))
          << write(d, drivebus::writeControlwordRequest(controlword));
    return b;
}

TransactionBatch emergencyBatch(const drivebus::DriveBusConfig &bus)
{
    TransactionBatch b;
    for (int d = 0; d < int(bus.drives.size()); ++d)
        b << write(d, drivebus::writeVelocityRequest(bus.drives[d], 0.0))
          << write(d, drivebus::writeControlwordRequest(cw::QuickStop))
          << write(d, drivebus::writeControlwordRequest(cw::Shutdown));
    return b;
}

TransactionBatch faultResetBatch(const drivebus::DriveBusConfig &bus)
{
    TransactionBatch b;
    for (int d = 0; d < int(bus.drives.size()); ++d)
        b << write(d, drivebus::writeVelocityRequest(bus.drives[d], 0.0))
          << write(d, drivebus::writeControlwordRequest(cw::DisableVoltage))
          << write(d, drivebus::writeControlwordRequest(cw::FaultReset))
          << write(d, drivebus::writeControlwordRequest(cw::Shutdown));
    return b;
}

} // namespace deltapick::control
