#include "core/modbus/rtu_frame.h"

#include "core/modbus/crc16.h"

namespace deltapick::modbus {

namespace {

FrameLength known(std::size_t bytes)
{
    return {FrameLength::Status::Known, bytes};
}

FrameLength needMore()
{
    return {FrameLength::Status::NeedMore, 0};
}

FrameLength unknown()
{
    return {FrameLength::Status::Unknown, 0};
}

/// A frame whose length is `fixed` + the byte count found at `countIndex`.
FrameLength withByteCount(std::span<const std::uint8_t> prefix, std::size_t countIndex, std::size_t fixed)
{
    if (prefix.size() <= countIndex)
        return needMore();
    return known(fixed + prefix[countIndex]);
}

} // namespace

Bytes encodeRtuAdu(std::uint8_t unit, std::span<const std::uint8_t> pdu)
{
    Bytes out;
    out.reserve(pdu.size() + 3);
    out.push_back(unit);
    out.insert(out.end(), pdu.begin(), pdu.end());
    const std::uint16_t crc = crc16Modbus(out);
    out.push_back(static_cast<std::uint8_t>(crc & 0xFFu));
    out.push_back(static_cast<std::uint8_t>(crc >> 8));
    return out;
}

bool hasValidRtuCrc(std::span<const std::uint8_t> frame)
{
    if (frame.size() < kMinRtuAduSize)
        return false;
    const std::uint16_t crc = crc16Modbus(frame.first(frame.size() - 2));
    return frame[frame.size() - 2] == (crc & 0xFFu) && frame[frame.size() - 1] == (crc >> 8);
}

std::optional<RtuAdu> decodeRtuAdu(std::span<const std::uint8_t> frame)
{
    if (!hasValidRtuCrc(frame))
        return std::nullopt;
    RtuAdu adu;
    adu.unit = frame[0];
    adu.pdu.assign(frame.begin() + 1, frame.end() - 2);
    return adu;
}

FrameLength requestAduLength(std::span<const std::uint8_t> prefix)
{
    if (prefix.size() < 2)
        return needMore();
    switch (prefix[1]) {
    case fc::ReadCoils:
    case fc::ReadDiscreteInputs:
    case fc::ReadHoldingRegisters:
    case fc::ReadInputRegisters:
    case fc::WriteSingleCoil:
    case fc::WriteSingleRegister:
    case fc::Diagnostics:
        return known(8);
    case fc::ReadExceptionStatus:
    case fc::GetCommEventCounter:
    case fc::GetCommEventLog:
    case fc::ReportServerId:
        return known(4);
    case fc::WriteMultipleCoils:
    case fc::WriteMultipleRegisters:
        return withByteCount(prefix, 6, 9);
    case fc::ReadFileRecord:
    case fc::WriteFileRecord:
        return withByteCount(prefix, 2, 5);
    case fc::MaskWriteRegister:
        return known(10);
    case fc::ReadWriteMultipleRegisters:
        return withByteCount(prefix, 10, 13);
    case fc::ReadFifoQueue:
        return known(6);
    case fc::EncapsulatedInterface:
        if (prefix.size() < 3)
            return needMore();
        return prefix[2] == 0x0E ? known(7) : unknown();
    default:
        return unknown();
    }
}

FrameLength responseAduLength(std::span<const std::uint8_t> prefix, std::uint8_t requestFunction)
{
    if (prefix.size() < 2)
        return needMore();
    if (isExceptionReplyFor(requestFunction, prefix[1]))
        return known(5);
    if (prefix[1] != requestFunction)
        return unknown();
    switch (requestFunction) {
    case fc::ReadCoils:
    case fc::ReadDiscreteInputs:
    case fc::ReadHoldingRegisters:
    case fc::ReadInputRegisters:
        return withByteCount(prefix, 2, 5);
    case fc::WriteSingleCoil:
    case fc::WriteSingleRegister:
    case fc::WriteMultipleCoils:
    case fc::WriteMultipleRegisters:
        return known(8);
    default:
        return unknown();
    }
}

} // namespace deltapick::modbus
