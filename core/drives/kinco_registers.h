#pragma once
/// The Kinco FD-series Modbus register table: the one place in DeltaPick that knows addresses.
///
/// Kinco maps CANopen objects to a fixed table, (table << 8) | (subindex << 4); the address cannot be
/// computed from the object index, so every served object is listed here with its width and access.
/// Addresses are protocol addresses (no 40001 offset). 32-bit objects occupy two consecutive registers,
/// LOW WORD FIRST, each word big-endian (kinco_units.h packs them).
///
/// Sources (see docs/virtual-drives.md): V = Kinco manual frames / ../shared/reference/drives-modbus.md;
/// C = public code driving Kinco FD drives over Modbus (ktgilliam/SlewDriveTestApp KincoNamespace.h);
/// U = width or behaviour not confirmed for the FD422. Hardware-neutral: used by the simulated drives and
/// by the hardware driver alike.

#include <cstdint>
#include <optional>
#include <span>

namespace deltapick::drives::kinco {

enum class RegisterId {
    Controlword,
    Statusword,
    OperationMode,
    ActualPosition,
    ActualSpeed,
    ActualCurrent,
    TargetVelocity,
    TargetPosition,
    ProfileSpeed,
    MaxSpeed,
    ProfileAcceleration,
    ProfileDeceleration,
    QuickStopDeceleration,
    InvertDirection,
    MaxFollowingError,
    ErrorState,
    StoreParameters,
};

enum class Access { ReadOnly, ReadWrite };

enum class Source { Verified, PublicCode, Unconfirmed };

struct RegisterInfo
{
    RegisterId id;
    std::uint16_t address;   ///< Modbus protocol address of the (low) word
    std::uint8_t words;      ///< 1 or 2 registers
    Access access;
    bool isSigned;           ///< two's complement value
    bool storable;           ///< saved by "store parameters" and restored at power-up
    std::uint16_t canObject; ///< CANopen index
    std::uint8_t canSubindex;
    Source source;
    const char *name;        ///< short identifier, e.g. "target_velocity"
    const char *unit;        ///< e.g. "DEC", "increments", "rpm"
};

/// Every served register, sorted by address.
[[nodiscard]] std::span<const RegisterInfo> registerTable();

/// The entry of `id` (every id has one).
[[nodiscard]] const RegisterInfo &registerInfo(RegisterId id);

[[nodiscard]] inline std::uint16_t registerAddress(RegisterId id)
{
    return registerInfo(id).address;
}

/// The register whose words include `address`, and the word offset of `address` inside it (0 = low
/// word). nullopt for gaps.
struct RegisterHit
{
    const RegisterInfo *info = nullptr;
    std::uint8_t wordOffset = 0;
};
[[nodiscard]] std::optional<RegisterHit> findRegister(std::uint16_t address);

/// Error-state bits of object 0x2601 at 0x1F00 (drives-modbus.md; names as in the FD manuals).
namespace error_bit {
inline constexpr std::uint16_t Extended = 1u << 0;
inline constexpr std::uint16_t EncoderAbz = 1u << 1;
inline constexpr std::uint16_t EncoderUvw = 1u << 2;
inline constexpr std::uint16_t EncoderCount = 1u << 3;
inline constexpr std::uint16_t DriveTemperature = 1u << 4;
inline constexpr std::uint16_t OverVoltage = 1u << 5;
inline constexpr std::uint16_t UnderVoltage = 1u << 6;
inline constexpr std::uint16_t OverCurrent = 1u << 7;
inline constexpr std::uint16_t ChopResistor = 1u << 8;
inline constexpr std::uint16_t FollowingError = 1u << 9;
inline constexpr std::uint16_t LowLogicVoltage = 1u << 10;
inline constexpr std::uint16_t MotorI2t = 1u << 11;
inline constexpr std::uint16_t OverFrequency = 1u << 12;
inline constexpr std::uint16_t MotorTemperature = 1u << 13;
inline constexpr std::uint16_t MotorCommunication = 1u << 14;
inline constexpr std::uint16_t Eeprom = 1u << 15;
} // namespace error_bit

/// Human-readable name of ONE error bit (e.g. error_bit::OverCurrent → "over-current").
[[nodiscard]] const char *errorBitName(std::uint16_t singleBit);

/// Values of the operation mode object 0x6060.
enum class OperationMode : std::int8_t {
    ProfilePosition = 1,
    Velocity = 3,           ///< speed with the profile acceleration / deceleration ramps
    VelocityImmediate = -3, ///< speed without ramp (Kinco-specific)
    Torque = 4,
    Homing = 6,
};

/// Value written to 0x2910 (object 0x2FF0.01) to save all parameters.
inline constexpr std::uint16_t kStoreAllParameters = 1;

} // namespace deltapick::drives::kinco
