#pragma once
/// The simulated board's USB-serial adapter: byte queues between the MCU's UART and the
/// pseudo-terminal the PC opens (PtyEndpoint), with what a real adapter does at the edges:
/// - output sent while no process has the port open is lost (the PC reads nothing stale);
/// - a process opening the port is reported once (the DTR auto-reset of an Uno);
/// - a reader too slow for the output loses the oldest bytes beyond a 4 KiB backlog;
/// - optional line noise: bit 0 flipped in the next n bytes (LF excepted) of either direction.
/// No simavr here. The byte functions belong to the simulator thread; the counters and the noise
/// requests may be used from any thread.

#include "core/rig/ioboard/pty_endpoint.h"

#include <atomic>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>

namespace deltapick::rig {

class UartBridge
{
public:
    struct Counters
    {
        std::atomic<std::uint64_t> toBoard{0};          ///< bytes handed to the UART
        std::atomic<std::uint64_t> fromBoard{0};        ///< bytes the firmware sent
        std::atomic<std::uint64_t> droppedToBoard{0};   ///< arrived while the MCU could not take them
        std::atomic<std::uint64_t> droppedFromBoard{0}; ///< sent while nobody had the port open
    };

    /// Creates the pty and its link (see PtyEndpoint::open).
    bool open(const std::string &linkPath, std::string *error = nullptr);
    /// "Unplug": closes the pty and forgets all queued bytes.
    void close();
    [[nodiscard]] bool isOpen() const { return m_pty.isOpen(); }
    [[nodiscard]] const std::string &slavePath() const { return m_pty.slavePath(); }

    /// Moves the PC's bytes into the queue to the board (or drops them unless `accepting`) and
    /// writes the board's output to the PC. True when a process has just opened the port.
    bool service(bool accepting);
    /// A byte the firmware sent.
    void pushFromBoard(std::uint8_t byte);
    /// The next byte for the UART, if any.
    std::optional<std::uint8_t> popToBoard();
    /// Drops what is queued towards the board (the MCU was reset).
    void clearToBoard() { m_toBoard.clear(); }

    void injectNoiseToBoard(int bytes) { m_noiseToBoard = bytes > 0 ? bytes : 0; }
    void injectNoiseFromBoard(int bytes) { m_noiseFromBoard = bytes > 0 ? bytes : 0; }
    [[nodiscard]] const Counters &counters() const { return m_counters; }

private:
    static std::uint8_t maybeFlip(std::uint8_t byte, std::atomic<int> &noise);

    PtyEndpoint m_pty;
    bool m_peerAttached = false;
    std::deque<std::uint8_t> m_toBoard;
    std::deque<std::uint8_t> m_fromBoard;
    std::atomic<int> m_noiseToBoard{0};
    std::atomic<int> m_noiseFromBoard{0};
    Counters m_counters;
};

} // namespace deltapick::rig
