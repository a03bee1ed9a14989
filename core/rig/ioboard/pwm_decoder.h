#pragma once
/// Mean level of the Timer0 output-compare pin OC0A (Uno D6) from the timer and port registers,
/// i.e. what an RC low-pass filter behind the pin settles to, as a fraction of VCC.
///
/// Debian's simavr 1.6 does not draw the compare-output waveform on the pin, so the duty is read
/// from the registers the way the hardware would apply them (ATmega328P datasheet 15.7):
/// - DDR bit clear: the pin floats; the filter's load pulls it to 0.
/// - COM0A1 clear: no compare output, the pin is the PORT bit.
/// - Fast PWM (WGM 3, TOP 0xFF): non-inverting high for OCR0A+1 of 256 counts, inverting the rest.
/// - Phase-correct PWM (WGM 1, TOP 0xFF): non-inverting OCR0A/255.
/// - Other modes (not used by the firmware) or a stopped timer: the PORT bit.

#include <cstdint>

namespace deltapick::rig {

struct Timer0Snapshot
{
    std::uint8_t tccr0a = 0;
    std::uint8_t tccr0b = 0;
    std::uint8_t ocr0a = 0;
    bool pinIsOutput = false; ///< DDRD bit 6
    bool portBit = false;     ///< PORTD bit 6
};

/// Mean duty of OC0A in [0, 1].
[[nodiscard]] double oc0aDuty(const Timer0Snapshot &registers);

} // namespace deltapick::rig
