#pragma once
/// CRC-16/CCITT-FALSE (polynomial 0x1021, initial value 0xFFFF, no reflection, no final XOR): the
/// checksum of every IO-board frame (docs/io-board-protocol.md). Check value:
/// ioCrc16("123456789") == 0x29B1. Deliberately a separate implementation from the firmware's
/// (packaging/firmware/io-board/fw_crc16.cpp): the tests cross-check the two.

#include <cstdint>
#include <string_view>

namespace deltapick::io {

[[nodiscard]] std::uint16_t ioCrc16(std::string_view data);

} // namespace deltapick::io
