#include "fw_line_writer.h"

#include "fw_crc16.h"

namespace iofw {

namespace {
const uint8_t kTrailer = 6; // "*XXXX\n"
const char kHex[] = "0123456789ABCDEF";
} // namespace

void LineWriter::put(char c)
{
    if (m_length + kTrailer >= kCapacity) {
        m_overflow = true;
        return;
    }
    m_buffer[m_length] = c;
    ++m_length;
}

void LineWriter::text(const char *s)
{
    while (*s != '\0') {
        put(*s);
        ++s;
    }
}

void LineWriter::decimal(uint32_t value)
{
    char digits[10];
    uint8_t count = 0;
    do {
        digits[count] = static_cast<char>('0' + static_cast<char>(value % 10u));
        ++count;
        value /= 10u;
    } while (value != 0 && count < sizeof(digits));
    while (count > 0) {
        --count;
        put(digits[count]);
    }
}

void LineWriter::start(char type)
{
    m_length = 0;
    m_overflow = false;
    put(type);
}

void LineWriter::word(const char *s)
{
    put(' ');
    text(s);
}

void LineWriter::number(uint32_t value)
{
    put(' ');
    decimal(value);
}

void LineWriter::field(const char *key, int32_t value)
{
    put(' ');
    text(key);
    if (value < 0) {
        put('-');
        // Two's complement magnitude, correct for INT32_MIN too.
        decimal(static_cast<uint32_t>(0u - static_cast<uint32_t>(value)));
    } else {
        decimal(static_cast<uint32_t>(value));
    }
}

void LineWriter::field(const char *key, const char *value)
{
    put(' ');
    text(key);
    text(value);
}

uint8_t LineWriter::finish()
{
    const uint16_t crc = crc16Ccitt(m_buffer, m_length);
    m_buffer[m_length++] = '*';
    for (int shift = 12; shift >= 0; shift -= 4)
        m_buffer[m_length++] = kHex[(crc >> shift) & 0x0F];
    m_buffer[m_length++] = '\n';
    m_buffer[m_length] = '\0';
    return m_length;
}

} // namespace iofw
