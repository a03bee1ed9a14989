#pragma once
/// Modbus PDUs (function code + data, no address, no checksum) for the three function codes the
/// Kinco FD drives document: 0x03 read holding registers, 0x06 write single register, 0x10 write
/// multiple registers, plus exception replies. Every register word is big-endian on the wire
/// (Modbus Application Protocol V1.1b3, sections 6.3, 6.6, 6.12, 7).
///
/// Pure functions, no Qt, no I/O: used by the simulated drives, the bus servers and (later) the
/// hardware driver.

#include <cstdint>
#include <optional>
#include <span>
#include <variant>
#include <vector>

namespace deltapick::modbus {

using Bytes = std::vector<std::uint8_t>;

/// Function codes. Only the three marked "served" are implemented by DeltaPick; the others are
/// listed so a slave can frame them and answer "illegal function".
namespace fc {
inline constexpr std::uint8_t ReadCoils = 0x01;
inline constexpr std::uint8_t ReadDiscreteInputs = 0x02;
inline constexpr std::uint8_t ReadHoldingRegisters = 0x03;   ///< served
inline constexpr std::uint8_t ReadInputRegisters = 0x04;
inline constexpr std::uint8_t WriteSingleCoil = 0x05;
inline constexpr std::uint8_t WriteSingleRegister = 0x06;    ///< served
inline constexpr std::uint8_t ReadExceptionStatus = 0x07;
inline constexpr std::uint8_t Diagnostics = 0x08;
inline constexpr std::uint8_t GetCommEventCounter = 0x0B;
inline constexpr std::uint8_t GetCommEventLog = 0x0C;
inline constexpr std::uint8_t WriteMultipleCoils = 0x0F;
inline constexpr std::uint8_t WriteMultipleRegisters = 0x10; ///< served
inline constexpr std::uint8_t ReportServerId = 0x11;
inline constexpr std::uint8_t ReadFileRecord = 0x14;
inline constexpr std::uint8_t WriteFileRecord = 0x15;
inline constexpr std::uint8_t MaskWriteRegister = 0x16;
inline constexpr std::uint8_t ReadWriteMultipleRegisters = 0x17;
inline constexpr std::uint8_t ReadFifoQueue = 0x18;
inline constexpr std::uint8_t EncapsulatedInterface = 0x2B;
inline constexpr std::uint8_t ExceptionFlag = 0x80; ///< set in the function code of an exception reply
} // namespace fc

enum class ExceptionCode : std::uint8_t {
    IllegalFunction = 0x01,
    IllegalDataAddress = 0x02,
    IllegalDataValue = 0x03,
    ServerDeviceFailure = 0x04,
    Acknowledge = 0x05,
    ServerDeviceBusy = 0x06,
    GatewayPathUnavailable = 0x0A,
    GatewayTargetFailedToRespond = 0x0B,
};

inline constexpr std::uint16_t kMaxReadRegisters = 125;  ///< FC 0x03 quantity limit
inline constexpr std::uint16_t kMaxWriteRegisters = 123; ///< FC 0x10 quantity limit

struct ReadHoldingRegistersRequest
{
    std::uint16_t start = 0; ///< protocol address (no 40001 offset)
    std::uint16_t count = 0; ///< 1..125
};

struct WriteSingleRegisterRequest
{
    std::uint16_t address = 0;
    std::uint16_t value = 0;
};

struct WriteMultipleRegistersRequest
{
    std::uint16_t start = 0;
    std::vector<std::uint16_t> values; ///< 1..123 words
};

using Request = std::variant<ReadHoldingRegistersRequest, WriteSingleRegisterRequest, WriteMultipleRegistersRequest>;

struct ReadHoldingRegistersResponse
{
    std::vector<std::uint16_t> values;
};

struct WriteSingleRegisterResponse
{
    std::uint16_t address = 0;
    std::uint16_t value = 0;
};

struct WriteMultipleRegistersResponse
{
    std::uint16_t start = 0;
    std::uint16_t count = 0;
};

struct ExceptionResponse
{
    std::uint8_t functionByte = 0; ///< the function code byte as sent (0x83, or Kinco's 0x81 for FC 0x03)
    ExceptionCode code = ExceptionCode::IllegalFunction;
};

using Response = std::variant<ReadHoldingRegistersResponse, WriteSingleRegisterResponse,
                              WriteMultipleRegistersResponse, ExceptionResponse>;

/// How a slave encodes the function code byte of an exception reply.
enum class ExceptionStyle {
    /// Modbus standard: request function code | 0x80 (0x83, 0x86, 0x90). Qt and mbpoll decode it.
    Standard,
    /// As printed in the Kinco manuals: 0x81 for FC 0x03, 0x86 / 0x90 for writes. Qt 6.4 cannot match
    /// 0x81 to a FC 0x03 request and reports a timeout (drives-modbus.md).
    KincoManual,
};

/// The function code byte of an exception reply to `requestFunction` in the given style.
[[nodiscard]] std::uint8_t exceptionFunctionByte(std::uint8_t requestFunction, ExceptionStyle style);

/// True if `replyFunctionByte` is an exception reply to `requestFunction` in either style.
[[nodiscard]] bool isExceptionReplyFor(std::uint8_t requestFunction, std::uint8_t replyFunctionByte);

/// Request PDU bytes (function code first).
[[nodiscard]] Bytes encodeRequestPdu(const Request &request);

/// Result of decoding a request PDU on the slave side.
struct RequestDecodeResult
{
    std::uint8_t functionCode = 0;        ///< as received (0 for an empty PDU)
    std::optional<Request> request;       ///< set when the PDU is a valid, served request
    std::optional<ExceptionCode> refusal; ///< set otherwise: what a slave answers
};

/// Decodes a request PDU. Unserved function codes give IllegalFunction; a wrong length, a quantity out
/// of range or a byte count that does not match gives IllegalDataValue (Modbus spec, figures 15-17).
[[nodiscard]] RequestDecodeResult decodeRequestPdu(std::span<const std::uint8_t> pdu);

/// Response PDU bytes.
[[nodiscard]] Bytes encodeResponsePdu(const Response &response);

/// Exception reply PDU to `requestFunction`.
[[nodiscard]] Bytes encodeExceptionPdu(std::uint8_t requestFunction, ExceptionCode code,
                                       ExceptionStyle style = ExceptionStyle::Standard);

/// Decodes the reply to a request with function code `requestFunction` (master side). Exception
/// replies of either style become ExceptionResponse. Returns nullopt for a malformed PDU or a reply
/// to another function code.
[[nodiscard]] std::optional<Response> decodeResponsePdu(std::span<const std::uint8_t> pdu,
                                                        std::uint8_t requestFunction);

/// Big-endian word helpers.
[[nodiscard]] inline std::uint16_t readWordBe(std::span<const std::uint8_t> bytes, std::size_t at)
{
    return static_cast<std::uint16_t>((unsigned{bytes[at]} << 8) | unsigned{bytes[at + 1]});
}
inline void appendWordBe(Bytes &out, std::uint16_t word)
{
    out.push_back(static_cast<std::uint8_t>(word >> 8));
    out.push_back(static_cast<std::uint8_t>(word & 0xFFu));
}

} // namespace deltapick::modbus
