#pragma once
/// One emulated RS485 line: transactions go over it one after the other, each timed as on a real wire.
///
///   request end  = max(last byte received, max(first byte received, line free) + request wire time)
///   execute at   = request end + t3.5                       (the slave has seen the frame end)
///   reply end    = execute at + latency + reply wire time   (the reply's last byte leaves)
///   line free    = reply end, or request end if nobody answers
///
/// The request is executed on the slave at "execute at", so the values it reads are those of that
/// instant, and the reply is delivered at "reply end" in one piece (a pseudo-terminal passes it on at
/// once). Without wire emulation both times collapse to the arrival time (+ latency).
///
/// Not thread-safe: owned by one bus thread, which calls advance() whenever its poll times out.

#include "core/modbus/pdu.h"
#include "core/modbus/wire_timing.h"

#include <chrono>
#include <cstddef>
#include <deque>
#include <functional>
#include <optional>

namespace deltapick::rig {

class SerialTransactionQueue
{
public:
    using Clock = std::chrono::steady_clock;

    struct Reply
    {
        std::size_t wireBytes = 0;            ///< RTU size of the reply on the line
        std::chrono::nanoseconds latency{0};  ///< slave response latency for this reply
        std::function<void()> deliver;        ///< sends it (called at reply end)
    };

    struct Job
    {
        Clock::time_point firstByte;
        Clock::time_point lastByte;
        std::size_t requestWireBytes = 0;             ///< RTU size of the request on the line
        std::function<std::optional<Reply>()> execute; ///< runs the request on the slave; nullopt = no reply
    };

    struct Timing
    {
        modbus::SerialLine line;
        bool emulateWire = true;
    };

    void push(Job job) { m_jobs.push_back(std::move(job)); }

    /// Runs everything due at `now`; returns when it next needs to run (nullopt when idle).
    std::optional<Clock::time_point> advance(Clock::time_point now, const Timing &timing);

    /// Drops queued and running transactions (bus reset, unplug).
    void clear();
    [[nodiscard]] bool idle() const { return m_jobs.empty() && !m_current; }
    [[nodiscard]] Clock::time_point lineFreeAt() const { return m_lineFreeAt; }

private:
    struct Current
    {
        Job job;
        Clock::time_point requestEnd;
        Clock::time_point executeAt;
        std::optional<Reply> reply;
        Clock::time_point replyEnd;
    };

    std::deque<Job> m_jobs;
    std::optional<Current> m_current;
    Clock::time_point m_lineFreeAt{};
};

} // namespace deltapick::rig
