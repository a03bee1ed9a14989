#include "core/rig/ioboard/pwm_decoder.h"

namespace deltapick::rig {

namespace {
constexpr std::uint8_t kCom0A1 = 1u << 7;
constexpr std::uint8_t kCom0A0 = 1u << 6;
constexpr std::uint8_t kWgm01 = 1u << 1;
constexpr std::uint8_t kWgm00 = 1u << 0;
constexpr std::uint8_t kWgm02 = 1u << 3; // in TCCR0B
constexpr std::uint8_t kClockSelect = 0x07; // CS02..CS00 in TCCR0B
} // namespace

double oc0aDuty(const Timer0Snapshot &r)
{
    if (!r.pinIsOutput)
        return 0.0;
    const double staticLevel = r.portBit ? 1.0 : 0.0;
    if ((r.tccr0a & kCom0A1) == 0 || (r.tccr0b & kClockSelect) == 0)
        return staticLevel;
    const bool inverting = (r.tccr0a & kCom0A0) != 0;
    const unsigned mode = ((r.tccr0b & kWgm02) != 0 ? 4u : 0u) | ((r.tccr0a & kWgm01) != 0 ? 2u : 0u)
                          | ((r.tccr0a & kWgm00) != 0 ? 1u : 0u);
    double duty = 0.0;
    if (mode == 3u)
        duty = (static_cast<double>(r.ocr0a) + 1.0) / 256.0;
    else if (mode == 1u)
        duty = static_cast<double>(r.ocr0a) / 255.0;
    else
        return staticLevel;
    return inverting ? 1.0 - duty : duty;
}

} // namespace deltapick::rig
