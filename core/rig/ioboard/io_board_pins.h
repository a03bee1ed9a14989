#pragma once
/// Where the IO-board firmware (packaging/firmware/io-board/io-board.ino) has its signals, as
/// ATmega328P port/bit and data-space register addresses for the simulator. Keep in step with
/// the sketch and docs/io-board-wiring.md.

#include <cstdint>

namespace deltapick::rig::ioboard_pins {

struct Pin
{
    char port;        ///< 'B' or 'D'
    std::uint8_t bit; ///< 0..7
};

inline constexpr Pin kEncoderA{'D', 2};    ///< Uno D2, INT0
inline constexpr Pin kEncoderB{'D', 3};    ///< Uno D3, INT1
inline constexpr Pin kEStop{'D', 4};       ///< Uno D4, HIGH = e-stop active
inline constexpr Pin kConveyorPwm{'D', 6}; ///< Uno D6, OC0A
inline constexpr Pin kValveRelay{'D', 7};  ///< Uno D7, HIGH = relay energised
inline constexpr Pin kVacuumSwitch{'B', 0};///< Uno D8, LOW = vacuum present
inline constexpr Pin kLamp{'B', 5};        ///< Uno D13

/// ATmega328P data-space addresses (datasheet, register summary: I/O address + 0x20).
inline constexpr std::uint16_t kRegPinB = 0x23;
inline constexpr std::uint16_t kRegDdrB = 0x24;
inline constexpr std::uint16_t kRegPortB = 0x25;
inline constexpr std::uint16_t kRegPinD = 0x29;
inline constexpr std::uint16_t kRegDdrD = 0x2A;
inline constexpr std::uint16_t kRegPortD = 0x2B;
inline constexpr std::uint16_t kRegTccr0A = 0x44;
inline constexpr std::uint16_t kRegTccr0B = 0x45;
inline constexpr std::uint16_t kRegOcr0A = 0x47;
inline constexpr std::uint16_t kRegMcusr = 0x54;

/// MCUSR bits.
inline constexpr std::uint8_t kPorf = 1u << 0;
inline constexpr std::uint8_t kExtrf = 1u << 1;
inline constexpr std::uint8_t kWdrf = 1u << 3;

inline constexpr std::uint32_t kCpuFrequency = 16'000'000; ///< Uno crystal [Hz]

} // namespace deltapick::rig::ioboard_pins
