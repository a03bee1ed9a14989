#include "fw_crc16.h"

namespace iofw {

uint16_t crc16Update(uint16_t crc, uint8_t byte)
{
    crc = static_cast<uint16_t>(crc ^ (static_cast<unsigned>(byte) << 8u));
    for (uint8_t bit = 0; bit < 8; ++bit) {
        const unsigned shifted = static_cast<unsigned>(crc) << 1u;
        crc = static_cast<uint16_t>((crc & 0x8000u) != 0 ? shifted ^ 0x1021u : shifted);
    }
    return crc;
}

uint16_t crc16Ccitt(const char *data, size_t length)
{
    uint16_t crc = kCrcInit;
    for (size_t i = 0; i < length; ++i)
        crc = crc16Update(crc, static_cast<uint8_t>(data[i]));
    return crc;
}

} // namespace iofw
