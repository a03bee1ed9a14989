#include "core/modbus/pdu.h"

namespace deltapick::modbus {

namespace {

template<class... Ts>
struct Overloaded : Ts...
{
    using Ts::operator()...;
};
template<class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

RequestDecodeResult refuse(std::uint8_t function, ExceptionCode code)
{
    RequestDecodeResult result;
    result.functionCode = function;
    result.refusal = code;
    return result;
}

RequestDecodeResult accept(std::uint8_t function, Request request)
{
    RequestDecodeResult result;
    result.functionCode = function;
    result.request = std::move(request);
    return result;
}

} // namespace

std::uint8_t exceptionFunctionByte(std::uint8_t requestFunction, ExceptionStyle style)
{
    if (style == ExceptionStyle::KincoManual && requestFunction == fc::ReadHoldingRegisters)
        return 0x81;
    return static_cast<std::uint8_t>(requestFunction | fc::ExceptionFlag);
}

bool isExceptionReplyFor(std::uint8_t requestFunction, std::uint8_t replyFunctionByte)
{
    return replyFunctionByte == exceptionFunctionByte(requestFunction, ExceptionStyle::Standard)
        || replyFunctionByte == exceptionFunctionByte(requestFunction, ExceptionStyle::KincoManual);
}

Bytes encodeRequestPdu(const Request &request)
{
    Bytes out;
    std::visit(Overloaded{
                   [&](const ReadHoldingRegistersRequest &r) {
                       out.push_back(fc::ReadHoldingRegisters);
                       appendWordBe(out, r.start);
                       appendWordBe(out, r.count);
                   },
                   [&](const WriteSingleRegisterRequest &r) {
                       out.push_back(fc::WriteSingleRegister);
                       appendWordBe(out, r.address);
                       appendWordBe(out, r.value);
                   },
                   [&](const WriteMultipleRegistersRequest &r) {
                       out.push_back(fc::WriteMultipleRegisters);
                       appendWordBe(out, r.start);
                       appendWordBe(out, static_cast<std::uint16_t>(r.values.size()));
                       out.push_back(static_cast<std::uint8_t>(r.values.size() * 2));
                       for (const std::uint16_t word : r.values)
                           appendWordBe(out, word);
                   },
               },
               request);
    return out;
}

RequestDecodeResult decodeRequestPdu(std::span<const std::uint8_t> pdu)
{
    if (pdu.empty())
        return refuse(0, ExceptionCode::IllegalFunction);
    const std::uint8_t function = pdu[0];
    switch (function) {
    case fc::ReadHoldingRegisters: {
        if (pdu.size() != 5)
            return refuse(function, ExceptionCode::IllegalDataValue);
        const ReadHoldingRegistersRequest r{readWordBe(pdu, 1), readWordBe(pdu, 3)};
        if (r.count < 1 || r.count > kMaxReadRegisters)
            return refuse(function, ExceptionCode::IllegalDataValue);
        return accept(function, r);
    }
    case fc::WriteSingleRegister:
        if (pdu.size() != 5)
            return refuse(function, ExceptionCode::IllegalDataValue);
        return accept(function, WriteSingleRegisterRequest{readWordBe(pdu, 1), readWordBe(pdu, 3)});
    case fc::WriteMultipleRegisters: {
        if (pdu.size() < 6)
            return refuse(function, ExceptionCode::IllegalDataValue);
        const std::uint16_t count = readWordBe(pdu, 3);
        const std::size_t byteCount = pdu[5];
        if (count < 1 || count > kMaxWriteRegisters || byteCount != 2u * count || pdu.size() != 6 + byteCount)
            return refuse(function, ExceptionCode::IllegalDataValue);
        WriteMultipleRegistersRequest r;
        r.start = readWordBe(pdu, 1);
        r.values.reserve(count);
        for (std::size_t i = 0; i < count; ++i)
            r.values.push_back(readWordBe(pdu, 6 + 2 * i));
        return accept(function, std::move(r));
    }
    default:
        return refuse(function, ExceptionCode::IllegalFunction);
    }
}

Bytes encodeResponsePdu(const Response &response)
{
    Bytes out;
    std::visit(Overloaded{
                   [&](const ReadHoldingRegistersResponse &r) {
                       out.push_back(fc::ReadHoldingRegisters);
                       out.push_back(static_cast<std::uint8_t>(r.values.size() * 2));
                       for (const std::uint16_t word : r.values)
                           appendWordBe(out, word);
                   },
                   [&](const WriteSingleRegisterResponse &r) {
                       out.push_back(fc::WriteSingleRegister);
                       appendWordBe(out, r.address);
                       appendWordBe(out, r.value);
                   },
                   [&](const WriteMultipleRegistersResponse &r) {
                       out.push_back(fc::WriteMultipleRegisters);
                       appendWordBe(out, r.start);
                       appendWordBe(out, r.count);
                   },
                   [&](const ExceptionResponse &r) {
                       out.push_back(r.functionByte);
                       out.push_back(static_cast<std::uint8_t>(r.code));
                   },
               },
               response);
    return out;
}

Bytes encodeExceptionPdu(std::uint8_t requestFunction, ExceptionCode code, ExceptionStyle style)
{
    return encodeResponsePdu(ExceptionResponse{exceptionFunctionByte(requestFunction, style), code});
}

std::optional<Response> decodeResponsePdu(std::span<const std::uint8_t> pdu, std::uint8_t requestFunction)
{
    if (pdu.empty())
        return std::nullopt;
    if (isExceptionReplyFor(requestFunction, pdu[0])) {
        if (pdu.size() != 2)
            return std::nullopt;
        return ExceptionResponse{pdu[0], static_cast<ExceptionCode>(pdu[1])};
    }
    if (pdu[0] != requestFunction)
        return std::nullopt;
    switch (requestFunction) {
    case fc::ReadHoldingRegisters: {
        if (pdu.size() < 2 || pdu[1] % 2 != 0 || pdu.size() != 2u + pdu[1])
            return std::nullopt;
        ReadHoldingRegistersResponse r;
        for (std::size_t i = 0; i < pdu[1] / 2u; ++i)
            r.values.push_back(readWordBe(pdu, 2 + 2 * i));
        return r;
    }
    case fc::WriteSingleRegister:
        if (pdu.size() != 5)
            return std::nullopt;
        return WriteSingleRegisterResponse{readWordBe(pdu, 1), readWordBe(pdu, 3)};
    case fc::WriteMultipleRegisters:
        if (pdu.size() != 5)
            return std::nullopt;
        return WriteMultipleRegistersResponse{readWordBe(pdu, 1), readWordBe(pdu, 3)};
    default:
        return std::nullopt;
    }
}

} // namespace deltapick::modbus
