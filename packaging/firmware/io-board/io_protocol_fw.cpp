#include "io_protocol_fw.h"

#include "fw_crc16.h"

namespace iofw {

namespace {

bool hexValue(char c, uint8_t &value)
{
    if (c >= '0' && c <= '9')
        value = static_cast<uint8_t>(c - '0');
    else if (c >= 'A' && c <= 'F')
        value = static_cast<uint8_t>(c - 'A' + 10);
    else if (c >= 'a' && c <= 'f')
        value = static_cast<uint8_t>(c - 'a' + 10);
    else
        return false;
    return true;
}

const uint8_t kCrcDigits = 4;

} // namespace

const char *resetCauseName(ResetCause cause)
{
    switch (cause) {
    case ResetCause::PowerOn: return "POWER";
    case ResetCause::External: return "EXT";
    case ResetCause::Watchdog: return "WDT";
    case ResetCause::BrownOut: return "BROWNOUT";
    case ResetCause::Unknown: break;
    }
    return "UNKNOWN";
}

const char *tripCauseName(TripCause cause)
{
    switch (cause) {
    case TripCause::Boot: return "BOOT";
    case TripCause::Link: return "LINK";
    case TripCause::EStop: return "ESTOP";
    case TripCause::None: break;
    }
    return "NONE";
}

const char *nakReasonName(NakReason reason)
{
    switch (reason) {
    case NakReason::Crc: return "CRC";
    case NakReason::Frame: return "FRAME";
    case NakReason::Long: return "LONG";
    case NakReason::Trunc: return "TRUNC";
    case NakReason::Cmd: return "CMD";
    case NakReason::Arg: return "ARG";
    case NakReason::Tripped: return "TRIPPED";
    case NakReason::EStop: return "ESTOP";
    case NakReason::State: return "STATE";
    }
    return "FRAME";
}

bool textEquals(const char *a, const char *b)
{
    while (*a != '\0' && *a == *b) {
        ++a;
        ++b;
    }
    return *a == *b;
}

bool parseUnsigned(const char *text, uint16_t max, uint16_t &value)
{
    uint32_t result = 0;
    uint8_t digits = 0;
    for (const char *p = text; *p != '\0'; ++p) {
        if (*p < '0' || *p > '9' || digits >= 5)
            return false;
        result = result * 10u + static_cast<uint32_t>(*p - '0');
        ++digits;
    }
    if (digits == 0 || result > max)
        return false;
    value = static_cast<uint16_t>(result);
    return true;
}

ParseResult parseFrame(char *line, uint8_t length, Frame &frame)
{
    if (length == 0)
        return ParseResult::Empty;
    // Trailer: the last 5 characters are "*XXXX".
    if (length < kCrcDigits + 2 || line[length - kCrcDigits - 1] != '*')
        return ParseResult::BadFrame;
    const uint8_t bodyLength = static_cast<uint8_t>(length - kCrcDigits - 1);
    uint16_t received = 0;
    for (uint8_t i = 0; i < kCrcDigits; ++i) {
        uint8_t digit = 0;
        if (!hexValue(line[bodyLength + 1 + i], digit))
            return ParseResult::BadFrame;
        received = static_cast<uint16_t>((received << 4) | digit);
    }
    for (uint8_t i = 0; i < bodyLength; ++i) {
        const char c = line[i];
        if (c < ' ' || c > '~' || c == '*')
            return ParseResult::BadFrame;
    }
    if (crc16Ccitt(line, bodyLength) != received)
        return ParseResult::BadCrc;
    line[bodyLength] = '\0';
    if (line[0] < '0' || line[0] > '9')
        return ParseResult::BadFrame; // a frame starts with its sequence number

    // Tokens separated by exactly one space.
    const char *tokens[2 + Frame::kMaxArgs];
    uint8_t count = 0;
    bool tooMany = false;
    bool emptyToken = false;
    char *start = line;
    for (uint8_t i = 0; i <= bodyLength; ++i) {
        if (line[i] != ' ' && line[i] != '\0')
            continue;
        const bool atEnd = line[i] == '\0';
        line[i] = '\0';
        if (*start == '\0')
            emptyToken = true;
        else if (count < sizeof(tokens) / sizeof(tokens[0]))
            tokens[count++] = start;
        else
            tooMany = true;
        if (atEnd)
            break;
        start = line + i + 1;
    }
    uint16_t seq = 0;
    if (count == 0 || !parseUnsigned(tokens[0], 255, seq))
        return ParseResult::BadFrame;
    frame.seq = static_cast<uint8_t>(seq);
    if (count < 2 || tooMany || emptyToken)
        return ParseResult::BadArgs;
    frame.command = tokens[1];
    frame.argCount = static_cast<uint8_t>(count - 2);
    for (uint8_t i = 0; i < Frame::kMaxArgs; ++i)
        frame.args[i] = i < frame.argCount ? tokens[2 + i] : nullptr;
    return ParseResult::Ok;
}

} // namespace iofw
