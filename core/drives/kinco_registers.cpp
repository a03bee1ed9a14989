#include "core/drives/kinco_registers.h"

#include <algorithm>
#include <array>

namespace deltapick::drives::kinco {

namespace {

using enum RegisterId;
using enum Access;
using enum Source;

// clang-format off
constexpr std::array<RegisterInfo, 17> kTable{{
    // id                     addr    w  access     signed storable object  sub source       name                      unit
    {ErrorState,            0x1F00, 1, ReadOnly,  false, false, 0x2601, 0x00, Verified,    "error_state",            "bits"},
    {StoreParameters,       0x2910, 1, ReadWrite, false, false, 0x2FF0, 0x01, Verified,    "store_parameters",       "1 = save all"},
    {Controlword,           0x3100, 1, ReadWrite, false, false, 0x6040, 0x00, Verified,    "controlword",            "bits"},
    {Statusword,            0x3200, 1, ReadOnly,  false, false, 0x6041, 0x00, Verified,    "statusword",             "bits"},
    {QuickStopDeceleration, 0x3300, 2, ReadWrite, false, true,  0x6085, 0x00, PublicCode,  "quick_stop_deceleration","rps/s*65536*res/4e6"},
    {OperationMode,         0x3500, 1, ReadWrite, true,  false, 0x6060, 0x00, Unconfirmed, "operation_mode",         "1, 3, -3, 4, 6"},
    {ActualPosition,        0x3700, 2, ReadOnly,  true,  false, 0x6063, 0x00, Verified,    "actual_position",        "increments"},
    {MaxFollowingError,     0x3800, 2, ReadWrite, false, true,  0x6065, 0x00, PublicCode,  "max_following_error",    "increments"},
    {ActualSpeed,           0x3B00, 2, ReadOnly,  true,  false, 0x606C, 0x00, Verified,    "actual_speed",           "DEC"},
    {ActualCurrent,         0x3E00, 1, ReadOnly,  true,  false, 0x6078, 0x00, Unconfirmed, "actual_current",         "internal"},
    {TargetPosition,        0x4000, 2, ReadWrite, true,  false, 0x607A, 0x00, Verified,    "target_position",        "increments"},
    {InvertDirection,       0x4700, 1, ReadWrite, false, true,  0x607E, 0x00, Verified,    "invert_direction",       "0 / 1"},
    {MaxSpeed,              0x4900, 1, ReadWrite, false, true,  0x6080, 0x00, Unconfirmed, "max_speed",              "rpm"},
    {ProfileSpeed,          0x4A00, 2, ReadWrite, false, true,  0x6081, 0x00, PublicCode,  "profile_speed",          "DEC"},
    {ProfileAcceleration,   0x4B00, 2, ReadWrite, false, true,  0x6083, 0x00, Verified,    "profile_acceleration",   "rps/s*65536*res/4e6"},
    {ProfileDeceleration,   0x4C00, 2, ReadWrite, false, true,  0x6084, 0x00, Verified,    "profile_deceleration",   "rps/s*65536*res/4e6"},
    {TargetVelocity,        0x6F00, 2, ReadWrite, true,  false, 0x60FF, 0x00, Verified,    "target_velocity",        "DEC"},
}};
// clang-format on

constexpr bool sortedWithoutOverlap()
{
    for (std::size_t i = 1; i < kTable.size(); ++i)
        if (kTable[i - 1].address + kTable[i - 1].words > kTable[i].address)
            return false;
    return true;
}
static_assert(sortedWithoutOverlap(), "register table must be sorted by address without overlaps");

} // namespace

std::span<const RegisterInfo> registerTable()
{
    return kTable;
}

const RegisterInfo &registerInfo(RegisterId id)
{
    const auto it = std::find_if(kTable.begin(), kTable.end(), [id](const RegisterInfo &r) { return r.id == id; });
    return *it; // every RegisterId has exactly one row (checked by test_kinco_registers)
}

std::optional<RegisterHit> findRegister(std::uint16_t address)
{
    for (const RegisterInfo &r : kTable) {
        if (address >= r.address && address < r.address + r.words)
            return RegisterHit{&r, static_cast<std::uint8_t>(address - r.address)};
    }
    return std::nullopt;
}

const char *errorBitName(std::uint16_t singleBit)
{
    switch (singleBit) {
    case error_bit::Extended: return "extended error";
    case error_bit::EncoderAbz: return "encoder ABZ";
    case error_bit::EncoderUvw: return "encoder UVW";
    case error_bit::EncoderCount: return "encoder counting";
    case error_bit::DriveTemperature: return "drive temperature";
    case error_bit::OverVoltage: return "over-voltage";
    case error_bit::UnderVoltage: return "under-voltage";
    case error_bit::OverCurrent: return "over-current";
    case error_bit::ChopResistor: return "chopper resistor";
    case error_bit::FollowingError: return "following error";
    case error_bit::LowLogicVoltage: return "low logic voltage";
    case error_bit::MotorI2t: return "motor I2t";
    case error_bit::OverFrequency: return "over-frequency";
    case error_bit::MotorTemperature: return "motor temperature";
    case error_bit::MotorCommunication: return "motor communication";
    case error_bit::Eeprom: return "EEPROM data";
    default: return "unknown";
    }
}

} // namespace deltapick::drives::kinco
