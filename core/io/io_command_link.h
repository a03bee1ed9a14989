#pragma once
/// Stop-and-wait command transport to the IO board: one command in flight, each with a sequence
/// number (0..255, wrapping), a per-attempt timeout and a bounded number of retransmissions.
///
/// - A retransmission reuses the sequence number: all commands are idempotent (they set levels),
///   so a late acknowledgement of an earlier attempt completes the command just as well.
/// - Transport NAKs ("N - CRC", FRAME, LONG, TRUNC: the board could not read the frame) trigger an
///   immediate retransmission; other NAKs (ARG, TRIPPED, ...) finish the command as failed.
/// - Level commands may coalesce: a queued, not yet sent "SPEED" is replaced by a newer one.
/// Pure logic without Qt or I/O; the owner writes the frames it returns. Not thread-safe.

#include "core/io/io_protocol.h"

#include <chrono>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <vector>

namespace deltapick::io {

class IoCommandLink
{
public:
    using Clock = std::chrono::steady_clock;

    struct Settings
    {
        std::chrono::milliseconds timeout{150}; ///< wait for the reply to one attempt [ms]
        int maxRetries = 3;                     ///< retransmissions after the first attempt
        std::size_t capacity = 32;              ///< queued commands, in flight excluded
    };

    struct Result
    {
        std::uint64_t id = 0;
        std::string command;             ///< e.g. "SPEED"
        std::string body;                ///< e.g. "SPEED 400"
        bool ok = false;
        std::string reason;              ///< NAK reason ("TRIPPED"), "TIMEOUT" or the abort reason
        std::vector<std::string> values; ///< what the acknowledgement carried
        int attempts = 0;
        Clock::duration latency{};       ///< first transmission → completion
        bool internal = false;           ///< heartbeat or handshake, not asked for by the user
    };

    struct Stats
    {
        std::uint64_t sent = 0;          ///< frames written, retransmissions included
        std::uint64_t retries = 0;       ///< retransmissions
        std::uint64_t timeouts = 0;      ///< attempts that got no reply in time
        std::uint64_t naks = 0;          ///< NAK frames received
        std::uint64_t staleReplies = 0;  ///< replies that matched no command in flight
        std::uint64_t failed = 0;        ///< commands finished without success
    };

    enum class Submit { Queued, Coalesced, Full };

    IoCommandLink();
    explicit IoCommandLink(const Settings &settings);

    /// Queues `body`. With `coalesce`, replaces a queued command of the same name instead.
    Submit submit(std::string body, bool internal, bool coalesce, std::uint64_t *id = nullptr);

    /// A frame to write now: a retransmission or the next command; nullopt if none is due.
    [[nodiscard]] std::optional<std::string> transmission(Clock::time_point now);
    /// Checks the attempt timeout; returns the command if it has now failed for good.
    [[nodiscard]] std::optional<Result> checkTimeout(Clock::time_point now);
    [[nodiscard]] std::optional<Result> onAck(const AckFrame &ack, Clock::time_point now);
    [[nodiscard]] std::optional<Result> onNak(const NakFrame &nak, Clock::time_point now);
    /// Fails the command in flight and every queued one with `reason`.
    [[nodiscard]] std::vector<Result> abortAll(const std::string &reason);

    [[nodiscard]] bool idle() const { return !m_inFlight && m_queue.empty(); }
    [[nodiscard]] bool inFlight() const { return m_inFlight.has_value(); }
    [[nodiscard]] std::size_t queued() const { return m_queue.size(); }
    [[nodiscard]] const Stats &stats() const { return m_stats; }
    [[nodiscard]] const Settings &settings() const { return m_settings; }

private:
    struct Entry
    {
        std::uint64_t id = 0;
        std::string body;
        bool internal = false;
    };
    struct Pending
    {
        Entry entry;
        std::uint8_t seq = 0;
        std::string frame;
        int attempts = 0;
        bool retransmitDue = false;
        Clock::time_point firstSent;
        Clock::time_point deadline;
    };

    Result finish(bool ok, std::string reason, std::vector<std::string> values, Clock::time_point now);

    Settings m_settings;
    std::deque<Entry> m_queue;
    std::optional<Pending> m_inFlight;
    std::uint8_t m_nextSeq = 1;
    std::uint64_t m_nextId = 1;
    Stats m_stats;
};

} // namespace deltapick::io
