#include "core/modbus/wire_timing.h"

#include <algorithm>

namespace deltapick::modbus {

using std::chrono::nanoseconds;
using std::chrono::steady_clock;

nanoseconds characterTime(const SerialLine &line)
{
    return frameTime(1, line);
}

nanoseconds frameTime(std::size_t bytes, const SerialLine &line)
{
    if (line.baud <= 0)
        return nanoseconds{0};
    const long long bits = static_cast<long long>(bytes) * line.bitsPerChar;
    return nanoseconds{bits * 1'000'000'000LL / line.baud};
}

nanoseconds t35(const SerialLine &line)
{
    if (line.baud > 19200)
        return kFixedT35;
    if (line.baud <= 0)
        return nanoseconds{0};
    return nanoseconds{35LL * line.bitsPerChar * 100'000'000LL / line.baud};
}

nanoseconds transactionTime(std::size_t requestBytes, std::size_t replyBytes, const SerialLine &line,
                            nanoseconds latency)
{
    return frameTime(requestBytes, line) + t35(line) + latency + frameTime(replyBytes, line);
}

nanoseconds pollPeriod(std::size_t requestBytes, std::size_t replyBytes, const SerialLine &line, nanoseconds latency)
{
    return transactionTime(requestBytes, replyBytes, line, latency) + t35(line);
}

steady_clock::time_point requestEndOnWire(steady_clock::time_point firstByte, steady_clock::time_point lastByte,
                                          std::size_t requestBytes, const SerialLine &line,
                                          steady_clock::time_point lineFreeAt)
{
    return std::max(lastByte, std::max(firstByte, lineFreeAt) + frameTime(requestBytes, line));
}

steady_clock::time_point replyEndOnWire(steady_clock::time_point requestEnd, std::size_t replyBytes,
                                        const SerialLine &line, nanoseconds latency)
{
    return requestEnd + t35(line) + latency + frameTime(replyBytes, line);
}

} // namespace deltapick::modbus
