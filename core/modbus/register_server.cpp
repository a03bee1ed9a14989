#include "core/modbus/register_server.h"

namespace deltapick::modbus {

Bytes serveHoldingRegisterRequest(std::span<const std::uint8_t> pdu, HoldingRegisterMap &map, ExceptionStyle style)
{
    const RequestDecodeResult decoded = decodeRequestPdu(pdu);
    if (!decoded.request)
        return encodeExceptionPdu(decoded.functionCode, *decoded.refusal, style);

    if (const auto *read = std::get_if<ReadHoldingRegistersRequest>(&*decoded.request)) {
        ReadHoldingRegistersResponse response;
        response.values.resize(read->count);
        if (const auto refusal = map.readHoldingRegisters(read->start, response.values))
            return encodeExceptionPdu(fc::ReadHoldingRegisters, *refusal, style);
        return encodeResponsePdu(response);
    }
    if (const auto *single = std::get_if<WriteSingleRegisterRequest>(&*decoded.request)) {
        const std::uint16_t value = single->value;
        if (const auto refusal = map.writeHoldingRegisters(fc::WriteSingleRegister, single->address,
                                                           std::span<const std::uint16_t>(&value, 1)))
            return encodeExceptionPdu(fc::WriteSingleRegister, *refusal, style);
        return encodeResponsePdu(WriteSingleRegisterResponse{single->address, single->value});
    }
    const auto &multiple = std::get<WriteMultipleRegistersRequest>(*decoded.request);
    if (const auto refusal = map.writeHoldingRegisters(fc::WriteMultipleRegisters, multiple.start, multiple.values))
        return encodeExceptionPdu(fc::WriteMultipleRegisters, *refusal, style);
    return encodeResponsePdu(
        WriteMultipleRegistersResponse{multiple.start, static_cast<std::uint16_t>(multiple.values.size())});
}

} // namespace deltapick::modbus
