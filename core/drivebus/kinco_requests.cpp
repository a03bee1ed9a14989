#include "core/drivebus/kinco_requests.h"

#include "core/drives/kinco_registers.h"
#include "core/drives/kinco_units.h"

namespace deltapick::drivebus {

namespace kinco = deltapick::drives::kinco;
using kinco::RegisterId;

namespace {

QModbusDataUnit readUnit(RegisterId id)
{
    const auto &info = kinco::registerInfo(id);
    return QModbusDataUnit(QModbusDataUnit::HoldingRegisters, int(info.address), quint16(info.words));
}

QModbusDataUnit writeWord(RegisterId id, std::uint16_t value)
{
    QModbusDataUnit unit(QModbusDataUnit::HoldingRegisters, int(kinco::registerAddress(id)), 1);
    unit.setValue(0, value);
    return unit;
}

} // namespace

QModbusDataUnit readPositionRequest() { return readUnit(RegisterId::ActualPosition); }
QModbusDataUnit readCurrentRequest() { return readUnit(RegisterId::ActualCurrent); }
QModbusDataUnit readStatuswordRequest() { return readUnit(RegisterId::Statusword); }
QModbusDataUnit readErrorStateRequest() { return readUnit(RegisterId::ErrorState); }

QModbusDataUnit writeVelocityRequest(const DriveChannelConfig &drive, double jointVelocity)
{
    const std::int32_t dec =
        kinco::jointVelocityToDec(double(drive.direction) * jointVelocity, drive.gearRatio, drive.encoderResolution);
    const auto words = kinco::splitLowWordFirst(dec);
    QModbusDataUnit unit(QModbusDataUnit::HoldingRegisters, int(kinco::registerAddress(RegisterId::TargetVelocity)), 2);
    unit.setValue(0, words[0]);
    unit.setValue(1, words[1]);
    return unit;
}

QModbusDataUnit writeControlwordRequest(std::uint16_t controlword)
{
    return writeWord(RegisterId::Controlword, controlword);
}

QModbusDataUnit writeOperationModeRequest(std::int8_t mode)
{
    return writeWord(RegisterId::OperationMode, kinco::encodeOperationMode(mode));
}

std::optional<std::int32_t> decodePositionIncrements(const QModbusDataUnit &unit)
{
    if (unit.registerType() != QModbusDataUnit::HoldingRegisters || unit.valueCount() != 2
        || unit.startAddress() != int(kinco::registerAddress(RegisterId::ActualPosition)))
        return std::nullopt;
    return kinco::joinLowWordFirstSigned(unit.value(0), unit.value(1));
}

std::optional<std::uint16_t> decodeWord(const QModbusDataUnit &unit)
{
    if (unit.valueCount() < 1)
        return std::nullopt;
    return unit.value(0);
}

double jointAngleFromIncrements(const DriveChannelConfig &drive, std::int64_t increments)
{
    return double(drive.direction)
           * kinco::incrementsToJointAngle(increments - drive.zeroOffset, drive.gearRatio, drive.encoderResolution);
}

std::int64_t unwrapCounter(std::int32_t raw, std::int64_t previous)
{
    const auto low = static_cast<std::uint32_t>(previous);
    const auto delta = static_cast<std::int32_t>(static_cast<std::uint32_t>(raw) - low);
    return previous + delta;
}

} // namespace deltapick::drivebus
