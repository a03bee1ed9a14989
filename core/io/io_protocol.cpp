#include "core/io/io_protocol.h"

#include "core/io/io_crc16.h"

#include <algorithm>
#include <array>
#include <charconv>

namespace deltapick::io {

namespace {

constexpr std::size_t kTrailerLength = 5; // "*XXXX"
constexpr std::array<char, 16> kHex = {'0', '1', '2', '3', '4', '5', '6', '7',
                                       '8', '9', 'A', 'B', 'C', 'D', 'E', 'F'};

template<typename T>
std::optional<T> parseNumber(std::string_view text)
{
    if (text.empty() || text.front() == '+')
        return std::nullopt;
    T value{};
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size())
        return std::nullopt;
    return value;
}

std::optional<std::uint8_t> parseSeq(std::string_view text)
{
    const auto value = parseNumber<unsigned>(text);
    if (!value || *value > 255u || text.size() > 3)
        return std::nullopt;
    return static_cast<std::uint8_t>(*value);
}

std::optional<bool> parseBit(std::string_view text)
{
    if (text == "0")
        return false;
    if (text == "1")
        return true;
    return std::nullopt;
}

std::optional<int> hexDigit(char c)
{
    if (c >= '0' && c <= '9')
        return c - '0';
    if (c >= 'A' && c <= 'F')
        return c - 'A' + 10;
    if (c >= 'a' && c <= 'f')
        return c - 'a' + 10;
    return std::nullopt;
}

/// Splits on single spaces; nullopt if any token is empty (leading, trailing or double space).
std::optional<std::vector<std::string_view>> tokenize(std::string_view body)
{
    std::vector<std::string_view> tokens;
    std::size_t start = 0;
    for (;;) {
        const std::size_t space = body.find(' ', start);
        const std::string_view token = body.substr(start, space == std::string_view::npos ? body.size() - start : space - start);
        if (token.empty())
            return std::nullopt;
        tokens.push_back(token);
        if (space == std::string_view::npos)
            break;
        start = space + 1;
    }
    return tokens;
}

NakReason nakReasonFromName(std::string_view name)
{
    for (const NakReason r : {NakReason::Crc, NakReason::Frame, NakReason::Long, NakReason::Trunc,
                              NakReason::Cmd, NakReason::Arg, NakReason::Tripped, NakReason::EStop,
                              NakReason::State}) {
        if (nakReasonName(r) == name)
            return r;
    }
    return NakReason::Unknown;
}

std::optional<TripCause> tripCauseFromName(std::string_view name)
{
    for (const TripCause c : {TripCause::None, TripCause::Boot, TripCause::Link, TripCause::EStop}) {
        if (tripCauseName(c) == name)
            return c;
    }
    return std::nullopt;
}

ResetCause resetCauseFromName(std::string_view name)
{
    for (const ResetCause c : {ResetCause::PowerOn, ResetCause::External, ResetCause::Watchdog,
                               ResetCause::BrownOut}) {
        if (resetCauseName(c) == name)
            return c;
    }
    return ResetCause::Unknown;
}

ParseResult bad(ParseError error)
{
    return ParseResult{std::nullopt, error};
}

ParseResult parseAck(const std::vector<std::string_view> &t)
{
    if (t.size() < 3)
        return bad(ParseError::BadField);
    const auto seq = parseSeq(t[1]);
    if (!seq)
        return bad(ParseError::BadField);
    AckFrame ack;
    ack.seq = *seq;
    ack.command = std::string(t[2]);
    for (std::size_t i = 3; i < t.size(); ++i)
        ack.values.emplace_back(t[i]);
    return ParseResult{BoardFrame{std::move(ack)}, ParseError::None};
}

ParseResult parseNak(const std::vector<std::string_view> &t)
{
    if (t.size() != 3)
        return bad(ParseError::BadField);
    NakFrame nak;
    if (t[1] != "-") {
        nak.seq = parseSeq(t[1]);
        if (!nak.seq)
            return bad(ParseError::BadField);
    }
    nak.reasonText = std::string(t[2]);
    nak.reason = nakReasonFromName(t[2]);
    return ParseResult{BoardFrame{std::move(nak)}, ParseError::None};
}

ParseResult parseStatus(const std::vector<std::string_view> &t)
{
    if (t.size() < 2)
        return bad(ParseError::BadField);
    const auto seq = parseSeq(t[1]);
    if (!seq)
        return bad(ParseError::BadField);
    StatusFrame s;
    s.seq = *seq;
    bool haveEnc = false;
    bool haveVac = false;
    bool haveEst = false;
    bool haveTrip = false;
    bool haveCause = false;
    for (std::size_t i = 2; i < t.size(); ++i) {
        const std::size_t eq = t[i].find('=');
        if (eq == std::string_view::npos || eq == 0)
            return bad(ParseError::BadField);
        const std::string_view key = t[i].substr(0, eq);
        const std::string_view value = t[i].substr(eq + 1);
        bool ok = true;
        const auto setBit = [&](bool &field, bool &have) {
            const auto bit = parseBit(value);
            ok = bit.has_value();
            field = bit.value_or(false);
            have = true;
        };
        const auto setU16 = [&](std::uint16_t &field) {
            const auto n = parseNumber<std::uint16_t>(value);
            ok = n.has_value();
            field = n.value_or(0);
        };
        bool ignored = false;
        if (key == "ENC") {
            const auto n = parseNumber<std::int32_t>(value);
            ok = n.has_value();
            s.encoderCount = n.value_or(0);
            haveEnc = true;
        } else if (key == "VAC") {
            setBit(s.vacuumPresent, haveVac);
        } else if (key == "EST") {
            setBit(s.estopActive, haveEst);
        } else if (key == "TRIP") {
            setBit(s.tripped, haveTrip);
        } else if (key == "CAUSE") {
            // A cause this driver does not know (newer firmware) is still a trip.
            ok = !value.empty();
            s.tripCause = tripCauseFromName(value).value_or(TripCause::Unknown);
            haveCause = true;
        } else if (key == "SPD") {
            setU16(s.speedPermille);
            ok = ok && s.speedPermille <= 1000;
        } else if (key == "VLV") {
            setBit(s.valveOn, ignored);
        } else if (key == "LAMP") {
            setBit(s.lampRequested, ignored);
        } else if (key == "AGE") {
            const auto n = parseNumber<std::uint32_t>(value);
            ok = n.has_value();
            s.linkAgeMs = n.value_or(0);
        } else if (key == "WDT") {
            setU16(s.linkTimeoutMs);
        } else if (key == "ERR") {
            setU16(s.rejectedFrames);
        }
        // Unknown keys are skipped: a newer firmware may report more.
        if (!ok)
            return bad(ParseError::BadField);
    }
    if (!haveEnc || !haveVac || !haveEst || !haveTrip || !haveCause)
        return bad(ParseError::BadField);
    if (s.tripped != (s.tripCause != TripCause::None))
        return bad(ParseError::BadField);
    return ParseResult{BoardFrame{s}, ParseError::None};
}

ParseResult parseIdentity(const std::vector<std::string_view> &t)
{
    if (t.size() != 6)
        return bad(ParseError::BadField);
    const auto seq = parseSeq(t[1]);
    const auto protocol = parseNumber<int>(t[4]);
    if (!seq || !protocol)
        return bad(ParseError::BadField);
    IdentityFrame id;
    id.seq = *seq;
    id.board = std::string(t[2]);
    id.firmwareVersion = std::string(t[3]);
    id.protocolVersion = *protocol;
    id.resetCause = resetCauseFromName(t[5]);
    return ParseResult{BoardFrame{std::move(id)}, ParseError::None};
}

} // namespace

std::string_view nakReasonName(NakReason reason)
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
    case NakReason::Unknown: break;
    }
    return "UNKNOWN";
}

std::string_view tripCauseName(TripCause cause)
{
    switch (cause) {
    case TripCause::None: return "NONE";
    case TripCause::Boot: return "BOOT";
    case TripCause::Link: return "LINK";
    case TripCause::EStop: return "ESTOP";
    case TripCause::Unknown: break;
    }
    return "UNKNOWN";
}

std::string_view resetCauseName(ResetCause cause)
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

bool isTransportNak(NakReason reason)
{
    return reason == NakReason::Crc || reason == NakReason::Frame || reason == NakReason::Long
           || reason == NakReason::Trunc;
}

ParseResult parseBoardLine(std::string_view line)
{
    if (line.size() < kTrailerLength + 1 || line[line.size() - kTrailerLength] != '*')
        return bad(ParseError::Syntax);
    const std::string_view body = line.substr(0, line.size() - kTrailerLength);
    unsigned received = 0;
    for (std::size_t i = line.size() - kTrailerLength + 1; i < line.size(); ++i) {
        const auto digit = hexDigit(line[i]);
        if (!digit)
            return bad(ParseError::Syntax);
        received = (received << 4) | static_cast<unsigned>(*digit);
    }
    if (!std::all_of(body.begin(), body.end(), [](char c) { return c >= ' ' && c <= '~' && c != '*'; }))
        return bad(ParseError::Syntax);
    if (ioCrc16(body) != received)
        return bad(ParseError::Crc);
    const auto tokens = tokenize(body);
    if (!tokens)
        return bad(ParseError::BadField);
    const std::string_view type = tokens->front();
    if (type == "A")
        return parseAck(*tokens);
    if (type == "N")
        return parseNak(*tokens);
    if (type == "S")
        return parseStatus(*tokens);
    if (type == "I")
        return parseIdentity(*tokens);
    return bad(ParseError::UnknownType);
}

std::string encodeFrame(std::string_view body)
{
    const std::uint16_t crc = ioCrc16(body);
    std::string frame;
    frame.reserve(body.size() + kTrailerLength + 1);
    frame.append(body);
    frame.push_back('*');
    for (int shift = 12; shift >= 0; shift -= 4)
        frame.push_back(kHex[(crc >> shift) & 0x0Fu]);
    frame.push_back('\n');
    return frame;
}

std::string encodeCommand(std::uint8_t seq, std::string_view body)
{
    std::string text = std::to_string(seq);
    text.push_back(' ');
    text.append(body);
    return encodeFrame(text);
}

std::string_view commandName(std::string_view body)
{
    return body.substr(0, body.find(' '));
}

namespace commands {

std::string hello() { return "HELLO"; }
std::string ping() { return "PING"; }
std::string status() { return "STATUS"; }
std::string clear() { return "CLEAR"; }
std::string speed(int permille) { return "SPEED " + std::to_string(std::clamp(permille, 0, 1000)); }
std::string valve(bool on) { return on ? "VALVE 1" : "VALVE 0"; }
std::string lamp(bool on) { return on ? "LAMP 1" : "LAMP 0"; }
std::string configLinkTimeout(int milliseconds) { return "CONFIG WDT " + std::to_string(milliseconds); }
std::string configStatusPeriod(int milliseconds) { return "CONFIG STATUS " + std::to_string(milliseconds); }
std::string configValveSafeKeep(bool keep) { return keep ? "CONFIG SAFE KEEP" : "CONFIG SAFE OFF"; }
std::string configEncoderPulse(bool pulse) { return pulse ? "CONFIG ENC PULSE" : "CONFIG ENC QUAD"; }
std::string testWatchdog() { return "TEST WDT"; }

} // namespace commands

} // namespace deltapick::io
