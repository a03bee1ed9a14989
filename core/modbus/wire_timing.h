#pragma once
/// How long Modbus RTU frames take on an RS485 line.
///
///   character time  t_c  = bitsPerChar / baud                      (10 bits for 8N1, 11 for 8E1 / 8N2)
///   frame time           = bytes × t_c
///   t3.5                 = 3.5 × t_c for baud ≤ 19200, fixed 1.750 ms above (Modbus over Serial Line
///                          V1.02, section 2.5.1.1)
///   transaction          = request frame + t3.5 (slave detects the end) + drive latency + reply frame
///                          (first request byte on the wire to last reply byte on the wire)
///   poll cycle           = Σ (transaction + t3.5 before the master's next request)
///
/// FC 0x03 reading 2 registers: 8 B request + 9 B reply; FC 0x10 writing 2 registers: 13 B + 8 B.

#include <chrono>
#include <cstddef>

namespace deltapick::modbus {

struct SerialLine
{
    int baud = 19200;     ///< [bit/s]
    int bitsPerChar = 10; ///< start + data + parity + stop bits: 10 (8N1) or 11 (8E1, 8O1, 8N2)
};

/// Bits per character of a frame format: 1 start bit + data + parity + stop bits.
[[nodiscard]] constexpr int bitsPerCharacter(int dataBits, bool parity, int stopBits)
{
    return 1 + dataBits + (parity ? 1 : 0) + stopBits;
}

/// Fixed t3.5 above 19200 baud [ns].
inline constexpr std::chrono::nanoseconds kFixedT35{1'750'000};

/// One character on the wire.
[[nodiscard]] std::chrono::nanoseconds characterTime(const SerialLine &line);
/// `bytes` characters back to back.
[[nodiscard]] std::chrono::nanoseconds frameTime(std::size_t bytes, const SerialLine &line);
/// The inter-frame silence t3.5.
[[nodiscard]] std::chrono::nanoseconds t35(const SerialLine &line);
/// First request byte sent to last reply byte received, with `latency` between the slave detecting the
/// request's end (t3.5 after its last byte) and starting its reply.
[[nodiscard]] std::chrono::nanoseconds transactionTime(std::size_t requestBytes, std::size_t replyBytes,
                                                       const SerialLine &line, std::chrono::nanoseconds latency);
/// A transaction plus the master's own t3.5 before its next request: the period of back-to-back polling.
[[nodiscard]] std::chrono::nanoseconds pollPeriod(std::size_t requestBytes, std::size_t replyBytes,
                                                  const SerialLine &line, std::chrono::nanoseconds latency);

/// When a request's last byte would have left the master on a real line. A pseudo-terminal hands the
/// whole request over at once (`firstByte` ≈ `lastByte`), so the request's own wire time is added from
/// the first byte, or from `lineFreeAt` if the line was still busy with an earlier reply.
[[nodiscard]] std::chrono::steady_clock::time_point
requestEndOnWire(std::chrono::steady_clock::time_point firstByte, std::chrono::steady_clock::time_point lastByte,
                 std::size_t requestBytes, const SerialLine &line, std::chrono::steady_clock::time_point lineFreeAt);

/// When the reply's last byte leaves the slave: request end + t3.5 + latency + reply frame time.
[[nodiscard]] std::chrono::steady_clock::time_point
replyEndOnWire(std::chrono::steady_clock::time_point requestEnd, std::size_t replyBytes, const SerialLine &line,
               std::chrono::nanoseconds latency);

} // namespace deltapick::modbus
