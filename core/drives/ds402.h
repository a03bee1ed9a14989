#pragma once
/// CiA 402 (DS402) device control as used by Kinco drives: controlword commands, statusword bits,
/// the power state machine's states and a statusword decoder. Hardware-neutral (CiA 402 part 2,
/// section 6; values as in drives-modbus.md).

#include <cstdint>

namespace deltapick::drives::ds402 {

/// Controlword (0x6040) bits and the commands the Kinco manuals use.
namespace control {
inline constexpr std::uint16_t SwitchOnBit = 1u << 0;
inline constexpr std::uint16_t EnableVoltageBit = 1u << 1;
inline constexpr std::uint16_t QuickStopBit = 1u << 2;       ///< active LOW: 0 requests quick stop
inline constexpr std::uint16_t EnableOperationBit = 1u << 3;
inline constexpr std::uint16_t NewSetPointBit = 1u << 4;     ///< profile position: rising edge starts a move
inline constexpr std::uint16_t ChangeImmediatelyBit = 1u << 5; ///< profile position: replace the running move
inline constexpr std::uint16_t RelativeBit = 1u << 6;        ///< profile position: target is relative
inline constexpr std::uint16_t FaultResetBit = 1u << 7;      ///< rising edge resets a fault
inline constexpr std::uint16_t HaltBit = 1u << 8;

inline constexpr std::uint16_t DisableVoltage = 0x0000;
inline constexpr std::uint16_t Shutdown = 0x0006;         ///< → ready to switch on (also "disable")
inline constexpr std::uint16_t SwitchOn = 0x0007;         ///< → switched on
inline constexpr std::uint16_t EnableOperation = 0x000F;  ///< → operation enabled
inline constexpr std::uint16_t QuickStop = 0x000B;        ///< Kinco's quick stop value
inline constexpr std::uint16_t FaultReset = 0x0080;
inline constexpr std::uint16_t StartAbsoluteMove = 0x003F; ///< after 0x2F: new set-point edge
inline constexpr std::uint16_t StartRelativeMove = 0x005F; ///< after 0x4F
} // namespace control

/// Statusword (0x6041) bits.
namespace status {
inline constexpr std::uint16_t ReadyToSwitchOnBit = 1u << 0;
inline constexpr std::uint16_t SwitchedOnBit = 1u << 1;
inline constexpr std::uint16_t OperationEnabledBit = 1u << 2;
inline constexpr std::uint16_t FaultBit = 1u << 3;
inline constexpr std::uint16_t VoltageEnabledBit = 1u << 4;
inline constexpr std::uint16_t QuickStopBit = 1u << 5;         ///< 1 = NOT in quick stop
inline constexpr std::uint16_t SwitchOnDisabledBit = 1u << 6;
inline constexpr std::uint16_t WarningBit = 1u << 7;
inline constexpr std::uint16_t RemoteBit = 1u << 9;
inline constexpr std::uint16_t TargetReachedBit = 1u << 10;
inline constexpr std::uint16_t InternalLimitBit = 1u << 11;
inline constexpr std::uint16_t SetPointAcknowledgeBit = 1u << 12; ///< profile position
inline constexpr std::uint16_t FollowingErrorBit = 1u << 13;
inline constexpr std::uint16_t HomeFoundBit = 1u << 15;          ///< Kinco
} // namespace status

enum class State {
    NotReadyToSwitchOn,
    SwitchOnDisabled,
    ReadyToSwitchOn,
    SwitchedOn,
    OperationEnabled,
    QuickStopActive,
    FaultReactionActive,
    Fault,
};

[[nodiscard]] const char *stateName(State state);

/// The state bits 0-6 of the statusword for `state` (bit 4 "voltage enabled" not included).
[[nodiscard]] std::uint16_t stateBits(State state);

/// Device-control command encoded in a controlword (CiA 402 table "device control commands").
/// FaultReset is reported for any value with bit 7 set; whether it is an edge is the caller's business.
enum class Command { DisableVoltage, Shutdown, SwitchOn, EnableOperation, QuickStop, FaultReset };

[[nodiscard]] Command decodeCommand(std::uint16_t controlword);

struct StatusInfo
{
    State state = State::NotReadyToSwitchOn;
    bool voltageEnabled = false;
    bool warning = false;
    bool remote = false;
    bool targetReached = false;
    bool internalLimit = false;
    bool setPointAcknowledge = false;
    bool followingError = false;
    bool homeFound = false;
};

/// Decodes a statusword with the CiA 402 state masks (0x4F / 0x6F).
[[nodiscard]] StatusInfo decodeStatusword(std::uint16_t statusword);

} // namespace deltapick::drives::ds402
