#pragma once
/// CRC-16/MODBUS (poly 0xA001 reflected, init 0xFFFF, no final XOR), as used by Modbus RTU.
/// On the wire the CRC is sent low byte first.

#include <cstdint>
#include <span>

namespace deltapick::modbus {

/// CRC-16/MODBUS of `data`. The standard check value: crc16Modbus("123456789") == 0x4B37.
[[nodiscard]] std::uint16_t crc16Modbus(std::span<const std::uint8_t> data);

} // namespace deltapick::modbus
