#pragma once
/// Modbus TCP framing: MBAP header [transaction id][protocol id = 0][length][unit id] + PDU
/// (Modbus Messaging on TCP/IP Implementation Guide V1.0b, section 3.1.3). `length` counts the unit id
/// and the PDU, so it is 2..254.

#include "core/modbus/pdu.h"

#include <cstdint>
#include <optional>
#include <span>

namespace deltapick::modbus {

inline constexpr std::size_t kMbapHeaderSize = 7; ///< including the unit id
inline constexpr std::size_t kMaxMbapLength = 254;

struct MbapAdu
{
    std::uint16_t transactionId = 0;
    std::uint8_t unit = 0;
    Bytes pdu;
};

[[nodiscard]] Bytes encodeMbapAdu(std::uint16_t transactionId, std::uint8_t unit, std::span<const std::uint8_t> pdu);

/// Splits a TCP byte stream into MBAP ADUs. A protocol id other than 0 or a length outside 2..254
/// makes the stream unusable (failed()): the connection has to be closed, as a real server does.
class MbapStreamParser
{
public:
    void feed(std::span<const std::uint8_t> bytes);
    [[nodiscard]] std::optional<MbapAdu> next();
    [[nodiscard]] bool failed() const { return m_failed; }

private:
    Bytes m_buffer;
    bool m_failed = false;
};

} // namespace deltapick::modbus
