#pragma once
/// Serves holding-register requests (FC 0x03 / 0x06 / 0x10) against a register map: decode the PDU,
/// execute it, encode the reply or the exception. The map decides which addresses exist and which
/// are writable; this file only does the protocol.

#include "core/modbus/pdu.h"

#include <cstdint>
#include <optional>
#include <span>

namespace deltapick::modbus {

class HoldingRegisterMap
{
public:
    virtual ~HoldingRegisterMap() = default;

    /// Fills `out` (out.size() words from `start`); nullopt on success, else the exception to send.
    [[nodiscard]] virtual std::optional<ExceptionCode> readHoldingRegisters(std::uint16_t start,
                                                                            std::span<std::uint16_t> out) = 0;

    /// Writes `values` from `start`, received with `functionCode` (0x06 or 0x10). All or nothing:
    /// on an exception no register may have changed.
    [[nodiscard]] virtual std::optional<ExceptionCode> writeHoldingRegisters(std::uint8_t functionCode,
                                                                             std::uint16_t start,
                                                                             std::span<const std::uint16_t> values) = 0;
};

/// The reply PDU to `pdu`, executed against `map`. Unsupported function codes give IllegalFunction,
/// malformed PDUs IllegalDataValue, and the map's own refusals are passed through.
[[nodiscard]] Bytes serveHoldingRegisterRequest(std::span<const std::uint8_t> pdu, HoldingRegisterMap &map,
                                                ExceptionStyle style = ExceptionStyle::Standard);

} // namespace deltapick::modbus
