#pragma once
/// Faults a bus server can inject, and the seeded random source that decides when they hit.
///
/// The generator is SplitMix64 with a hand-written uniform draw, so a seed gives the same fault
/// sequence on every platform and standard library. Each answered request draws exactly three numbers
/// (latency spike?, CRC corruption?, which bits to flip) whatever the probabilities are, so changing one
/// probability does not shift the other's sequence.

#include <chrono>
#include <cstdint>
#include <set>

namespace deltapick::rig {

struct BusFaults
{
    std::set<std::uint8_t> silentUnits;     ///< these unit ids never answer (dead drive, broken drop cable)
    double crcCorruptionProbability = 0.0;  ///< per reply: its CRC is damaged (length kept) [0, 1]
    double latencySpikeProbability = 0.0;   ///< per reply: `latencySpike` is added [0, 1]
    std::chrono::nanoseconds latencySpike{0};
    bool unplugged = false;                 ///< the cable is pulled: every request is swallowed
};

class FaultRandom
{
public:
    explicit FaultRandom(std::uint64_t seed) : m_state(seed) {}
    [[nodiscard]] std::uint64_t next();
    /// Uniform in [0, 1).
    [[nodiscard]] double uniform();
    /// True with probability `p`.
    [[nodiscard]] bool chance(double p) { return uniform() < p; }

private:
    std::uint64_t m_state;
};

} // namespace deltapick::rig
