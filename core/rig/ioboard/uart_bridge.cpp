#include "core/rig/ioboard/uart_bridge.h"

#include <cstddef>

namespace deltapick::rig {

namespace {
constexpr std::size_t kMaxBacklog = 4096; // bytes kept for a slow reader
} // namespace

bool UartBridge::open(const std::string &linkPath, std::string *error)
{
    m_peerAttached = false;
    return m_pty.open(linkPath, error);
}

void UartBridge::close()
{
    m_pty.close();
    m_peerAttached = false;
    m_toBoard.clear();
    m_fromBoard.clear();
}

std::uint8_t UartBridge::maybeFlip(std::uint8_t byte, std::atomic<int> &noise)
{
    if (byte == '\n' || noise.load() <= 0)
        return byte;
    noise.fetch_sub(1);
    return static_cast<std::uint8_t>(byte ^ 0x01u);
}

void UartBridge::pushFromBoard(std::uint8_t byte)
{
    m_fromBoard.push_back(maybeFlip(byte, m_noiseFromBoard));
    m_counters.fromBoard.fetch_add(1);
}

std::optional<std::uint8_t> UartBridge::popToBoard()
{
    if (m_toBoard.empty())
        return std::nullopt;
    const std::uint8_t byte = maybeFlip(m_toBoard.front(), m_noiseToBoard);
    m_toBoard.pop_front();
    m_counters.toBoard.fetch_add(1);
    return byte;
}

bool UartBridge::service(bool accepting)
{
    if (!m_pty.isOpen())
        return false;
    const bool attached = m_pty.peerAttached();
    const bool justOpened = attached && !m_peerAttached;
    m_peerAttached = attached;

    std::uint8_t buffer[256];
    for (;;) {
        const std::size_t count = m_pty.read(buffer, sizeof(buffer));
        if (count == 0)
            break;
        if (accepting)
            m_toBoard.insert(m_toBoard.end(), buffer, buffer + count);
        else
            m_counters.droppedToBoard.fetch_add(count);
    }

    if (!m_peerAttached) {
        m_counters.droppedFromBoard.fetch_add(m_fromBoard.size());
        m_fromBoard.clear();
        return justOpened;
    }
    while (!m_fromBoard.empty()) {
        std::size_t chunk = 0;
        while (chunk < sizeof(buffer) && chunk < m_fromBoard.size()) {
            buffer[chunk] = m_fromBoard[chunk];
            ++chunk;
        }
        const std::size_t written = m_pty.write(buffer, chunk);
        m_fromBoard.erase(m_fromBoard.begin(), m_fromBoard.begin() + static_cast<std::ptrdiff_t>(written));
        if (written < chunk)
            break;
    }
    if (m_fromBoard.size() > kMaxBacklog) {
        const std::size_t excess = m_fromBoard.size() - kMaxBacklog;
        m_counters.droppedFromBoard.fetch_add(excess);
        m_fromBoard.erase(m_fromBoard.begin(), m_fromBoard.begin() + static_cast<std::ptrdiff_t>(excess));
    }
    return justOpened;
}

} // namespace deltapick::rig
