#include "core/rig/bus/bus_faults.h"

namespace deltapick::rig {

std::uint64_t FaultRandom::next()
{
    std::uint64_t z = (m_state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

double FaultRandom::uniform()
{
    return static_cast<double>(next() >> 11) * 0x1.0p-53;
}

} // namespace deltapick::rig
