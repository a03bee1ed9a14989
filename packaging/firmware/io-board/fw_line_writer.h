#pragma once
/// Builds one outgoing IO-board frame: "<type> <field> <field>...*<CRC-16 as 4 upper-case hex>\n"
/// (see docs/io-board-protocol.md). Appends are bounded: text that does not fit is dropped and
/// overflowed() turns true, so a frame is never written past its buffer.
///
/// Plain C++11 without the standard library (avr-gcc and host builds).

#include <stdint.h>

namespace iofw {

class LineWriter
{
public:
    static const uint8_t kCapacity = 120; ///< longest frame, "*XXXX\n" included [chars]

    /// Starts a new frame with its one-letter type.
    void start(char type);
    /// Appends " <text>".
    void word(const char *text);
    /// Appends " <value>" in decimal.
    void number(uint32_t value);
    /// Appends " <key><value>" in decimal, e.g. key "ENC=".
    void field(const char *key, int32_t value);
    /// Appends " <key><text>".
    void field(const char *key, const char *text);
    /// Appends "*XXXX\n" and returns the frame length [bytes].
    uint8_t finish();

    const char *data() const { return m_buffer; }
    bool overflowed() const { return m_overflow; }

private:
    void put(char c);
    void text(const char *s);
    void decimal(uint32_t value);

    char m_buffer[kCapacity + 1] = {};
    uint8_t m_length = 0;
    bool m_overflow = false;
};

} // namespace iofw
