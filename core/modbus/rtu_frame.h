#pragma once
/// Modbus RTU ADUs: [unit id][PDU][CRC low][CRC high] (Modbus over Serial Line V1.02, section 2.5.1),
/// and the frame lengths that let a receiver find frame ends in a byte stream without timers.

#include "core/modbus/pdu.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

namespace deltapick::modbus {

inline constexpr std::uint8_t kBroadcastUnit = 0;  ///< writes to unit 0 reach every slave; no reply
inline constexpr std::uint8_t kMaxUnitId = 247;    ///< 248-255 are reserved on a serial line
inline constexpr std::size_t kMinRtuAduSize = 4;   ///< unit + function + CRC
inline constexpr std::size_t kMaxRtuAduSize = 256;

struct RtuAdu
{
    std::uint8_t unit = 0;
    Bytes pdu;
};

/// Unit id + PDU + CRC (low byte first).
[[nodiscard]] Bytes encodeRtuAdu(std::uint8_t unit, std::span<const std::uint8_t> pdu);

/// True if the last two bytes are the CRC-16/MODBUS of the others (frame of at least 4 bytes).
[[nodiscard]] bool hasValidRtuCrc(std::span<const std::uint8_t> frame);

/// Splits a complete frame; nullopt if it is shorter than 4 bytes or the CRC does not match.
[[nodiscard]] std::optional<RtuAdu> decodeRtuAdu(std::span<const std::uint8_t> frame);

/// What the first bytes of a frame tell about its length.
struct FrameLength
{
    enum class Status {
        Known,    ///< `bytes` is the whole ADU length
        NeedMore, ///< the length field has not arrived yet
        Unknown,  ///< the function code does not define a length (only silence can end the frame)
    };
    Status status = Status::Unknown;
    std::size_t bytes = 0;
};

/// Length of the request ADU that starts at `prefix[0]`, from its function code (every public
/// function code of the Modbus spec; MEI only for 0x2B/0x0E).
[[nodiscard]] FrameLength requestAduLength(std::span<const std::uint8_t> prefix);

/// Length of the reply ADU to a request with function code `requestFunction` (master side):
/// exception replies of either ExceptionStyle are 5 bytes.
[[nodiscard]] FrameLength responseAduLength(std::span<const std::uint8_t> prefix, std::uint8_t requestFunction);

} // namespace deltapick::modbus
