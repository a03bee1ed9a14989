#pragma once
/// Desktop side of the IO-board line protocol, version 1 (docs/io-board-protocol.md):
/// builds command frames and parses the board's frames. Plain C++20, no Qt, no I/O, no exceptions
/// escape: any line, however malformed, yields a ParseError.
///
///   PC → board   "<seq> <COMMAND>[ <arg>]...*<CRC4>\n"           seq 0..255, CRC-16/CCITT-FALSE
///   board → PC   "A <seq> <COMMAND>[ <value>]...*<CRC4>\n"      acknowledge
///                "N <seq|-> <REASON>*<CRC4>\n"                    refuse
///                "S <bseq> ENC=<n> VAC=<0|1> ... *<CRC4>\n"      status
///                "I <bseq> DELTAPICK-IO <fw> <proto> <reset>*<CRC4>\n"  identity (after reset)
/// The CRC covers every byte before '*'.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace deltapick::io {

inline constexpr int kProtocolVersion = 1;
inline constexpr std::string_view kBoardName = "DELTAPICK-IO";
/// Longest board frame the firmware emits is 119 chars; anything longer is not a frame [chars].
inline constexpr std::size_t kMaxBoardLineLength = 128;
/// Longest command line the firmware accepts, LF excluded [chars].
inline constexpr std::size_t kMaxCommandLineLength = 64;

enum class NakReason { Crc, Frame, Long, Trunc, Cmd, Arg, Tripped, EStop, State, Unknown };
enum class TripCause { None, Boot, Link, EStop, Unknown };
enum class ResetCause { Unknown, PowerOn, External, Watchdog, BrownOut };

[[nodiscard]] std::string_view nakReasonName(NakReason reason);
[[nodiscard]] std::string_view tripCauseName(TripCause cause);
[[nodiscard]] std::string_view resetCauseName(ResetCause cause);
/// Transport-level refusals (the frame was damaged, not the command wrong): worth a retransmit.
[[nodiscard]] bool isTransportNak(NakReason reason);

struct AckFrame
{
    std::uint8_t seq = 0;
    std::string command;
    std::vector<std::string> values; ///< what the board echoes after the command name
};

struct NakFrame
{
    std::optional<std::uint8_t> seq; ///< nullopt for "-" (frame too damaged to trust its seq)
    NakReason reason = NakReason::Unknown;
    std::string reasonText;
};

struct StatusFrame
{
    std::uint8_t seq = 0;              ///< board frame counter (shared with identity frames)
    std::int32_t encoderCount = 0;     ///< [counts]
    bool vacuumPresent = false;        ///< vacuum switch closed (debounced)
    bool estopActive = false;          ///< e-stop input open (debounced)
    bool tripped = false;
    TripCause tripCause = TripCause::None;
    std::uint16_t speedPermille = 0;   ///< set-point applied by the board [‰ of full scale]
    bool valveOn = false;
    bool lampRequested = false;
    std::uint32_t linkAgeMs = 0;       ///< since the board's last valid frame [ms]
    std::uint16_t linkTimeoutMs = 0;   ///< the board's link watchdog [ms]
    std::uint16_t rejectedFrames = 0;  ///< frames the board NAKed since reset
};

struct IdentityFrame
{
    std::uint8_t seq = 0;
    std::string board;
    std::string firmwareVersion;
    int protocolVersion = 0;
    ResetCause resetCause = ResetCause::Unknown;
};

using BoardFrame = std::variant<AckFrame, NakFrame, StatusFrame, IdentityFrame>;

enum class ParseError {
    None,
    Syntax,      ///< no "*XXXX" trailer, or characters outside 0x20..0x7E
    Crc,         ///< checksum mismatch
    UnknownType, ///< first token is not A, N, S or I
    BadField,    ///< checksum good but a field is missing or out of range
};

struct ParseResult
{
    std::optional<BoardFrame> frame;
    ParseError error = ParseError::None;
};

/// Parses one line from the board (no LF).
[[nodiscard]] ParseResult parseBoardLine(std::string_view line);

/// Builds "<seq> <body>*XXXX\n" where body is "<COMMAND>[ <arg>]...".
[[nodiscard]] std::string encodeCommand(std::uint8_t seq, std::string_view body);

/// Builds any frame "<body>*XXXX\n" (also used by tests to play the board's part).
[[nodiscard]] std::string encodeFrame(std::string_view body);

/// Command bodies, as the firmware expects them.
namespace commands {
[[nodiscard]] std::string hello();
[[nodiscard]] std::string ping();
[[nodiscard]] std::string status();
[[nodiscard]] std::string clear();
/// `permille` is clamped to 0..1000.
[[nodiscard]] std::string speed(int permille);
[[nodiscard]] std::string valve(bool on);
[[nodiscard]] std::string lamp(bool on);
[[nodiscard]] std::string configLinkTimeout(int milliseconds);
[[nodiscard]] std::string configStatusPeriod(int milliseconds);
[[nodiscard]] std::string configValveSafeKeep(bool keep);
[[nodiscard]] std::string configEncoderPulse(bool pulse);
[[nodiscard]] std::string testWatchdog();
} // namespace commands

/// The command name of a body ("SPEED 400" → "SPEED").
[[nodiscard]] std::string_view commandName(std::string_view body);

} // namespace deltapick::io
