#pragma once
/// Firmware side of the IO-board line protocol (docs/io-board-protocol.md): checks the frame
/// syntax and CRC of a received line and splits it into sequence number, command and arguments.
/// Also the names of the enums that appear on the wire.
///
/// Plain C++11 without the standard library: compiled by avr-gcc for the Uno and by the host
/// compiler for the unit tests and the fuzz target.

#include <stdint.h>

namespace iofw {

const char kBoardName[] = "DELTAPICK-IO";
const char kFirmwareVersion[] = "1.0.0";
const uint8_t kProtocolVersion = 1;

/// Why the MCU last started (from MCUSR).
enum class ResetCause : uint8_t { Unknown, PowerOn, External, Watchdog, BrownOut };
/// Why the board is tripped.
enum class TripCause : uint8_t { None, Boot, Link, EStop };
/// What the valve does on a trip.
enum class ValveSafeState : uint8_t { Off, Keep };
/// How encoder edges are counted.
enum class EncoderMode : uint8_t { Quadrature, Pulse };
/// Why a frame was refused.
enum class NakReason : uint8_t { Crc, Frame, Long, Trunc, Cmd, Arg, Tripped, EStop, State };

const char *resetCauseName(ResetCause cause);
const char *tripCauseName(TripCause cause);
const char *nakReasonName(NakReason reason);

/// A frame whose syntax and CRC are good, tokenised in place.
struct Frame
{
    static const uint8_t kMaxArgs = 3;
    uint8_t seq = 0;
    const char *command = nullptr;
    const char *args[kMaxArgs] = {};
    uint8_t argCount = 0;
};

enum class ParseResult : uint8_t {
    Ok,        ///< `frame` is filled in
    Empty,     ///< blank line: ignored by the protocol
    BadFrame,  ///< no "*XXXX" trailer, bad characters or no valid sequence number
    BadCrc,    ///< trailer present, checksum mismatch
    BadArgs,   ///< checksum good, but empty tokens or too many arguments (frame.seq is valid)
};

/// Parses `line` (`length` chars, no LF). Overwrites separators in `line` with NULs.
ParseResult parseFrame(char *line, uint8_t length, Frame &frame);

/// Parses a decimal number without sign, at most 5 digits; false if `text` is not one or > `max`.
bool parseUnsigned(const char *text, uint16_t max, uint16_t &value);

/// True if the NUL-terminated strings are equal.
bool textEquals(const char *a, const char *b);

} // namespace iofw
