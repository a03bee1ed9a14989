#include "core/modbus/crc16.h"

#include <array>

namespace deltapick::modbus {

namespace {

constexpr std::array<std::uint16_t, 256> makeTable()
{
    std::array<std::uint16_t, 256> table{};
    for (unsigned i = 0; i < 256; ++i) {
        unsigned crc = i;
        for (int bit = 0; bit < 8; ++bit)
            crc = (crc & 1u) != 0 ? (crc >> 1) ^ 0xA001u : crc >> 1;
        table[i] = static_cast<std::uint16_t>(crc);
    }
    return table;
}

constexpr auto kTable = makeTable();

} // namespace

std::uint16_t crc16Modbus(std::span<const std::uint8_t> data)
{
    unsigned crc = 0xFFFFu;
    for (const std::uint8_t byte : data)
        crc = (crc >> 8) ^ kTable[(crc ^ byte) & 0xFFu];
    return static_cast<std::uint16_t>(crc);
}

} // namespace deltapick::modbus
