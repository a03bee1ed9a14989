#pragma once
/// A Modbus slave as seen by a bus: it has a unit id and turns a request PDU into a reply PDU.
/// Bus servers (RTU over a pseudo-terminal, TCP) only know this interface, so any slave model can be
/// put behind them.

#include "core/modbus/pdu.h"

#include <cstdint>
#include <optional>
#include <span>

namespace deltapick::modbus {

class SlaveDevice
{
public:
    virtual ~SlaveDevice() = default;

    /// Slave address on its bus, 1..247.
    [[nodiscard]] virtual std::uint8_t unitId() const = 0;

    /// Executes one request PDU and returns the reply PDU (a normal or an exception reply), or
    /// nullopt for no reply. `broadcast` requests (unit 0) are executed if they are writes and never
    /// answered. Called from bus threads: implementations must be thread-safe.
    [[nodiscard]] virtual std::optional<Bytes> handleRequestPdu(std::span<const std::uint8_t> pdu, bool broadcast) = 0;
};

} // namespace deltapick::modbus
