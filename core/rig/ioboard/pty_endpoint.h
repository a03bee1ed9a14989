#pragma once
/// The host side of the simulated board's USB-serial adapter: a pseudo-terminal whose slave the
/// application opens exactly like /dev/ttyACM0, published under a stable symlink so that an
/// unplug/replug (a new pty) keeps the same port name, as udev does for a real adapter.
///
/// The endpoint owns the master side. It notices when a process opens the slave (the kernel stops
/// reporting POLLHUP on the master), which is what the Uno's DTR auto-reset reacts to. The slave
/// is put in raw mode when created, so nothing is echoed before the application configures it.
/// Non-blocking; not thread-safe (one owner thread).

#include <cstddef>
#include <cstdint>
#include <string>

namespace deltapick::rig {

class PtyEndpoint
{
public:
    PtyEndpoint() = default;
    ~PtyEndpoint();
    PtyEndpoint(const PtyEndpoint &) = delete;
    PtyEndpoint &operator=(const PtyEndpoint &) = delete;

    /// Creates a new pty and points `linkPath` at its slave (replacing an existing symlink, never
    /// any other file). False with `error` set on failure.
    bool open(const std::string &linkPath, std::string *error = nullptr);
    /// Closes the master (an open slave sees a hang-up) and removes the link: "unplugged".
    void close();
    [[nodiscard]] bool isOpen() const { return m_master >= 0; }
    /// The pty slave device, e.g. /dev/pts/7 (changes with every open()).
    [[nodiscard]] const std::string &slavePath() const { return m_slavePath; }
    [[nodiscard]] const std::string &linkPath() const { return m_linkPath; }

    /// True while some process has the slave open.
    [[nodiscard]] bool peerAttached() const;
    /// Reads what the peer wrote, up to `capacity` bytes; 0 if nothing.
    std::size_t read(std::uint8_t *buffer, std::size_t capacity);
    /// Writes towards the peer; returns the bytes accepted (the rest did not fit).
    std::size_t write(const std::uint8_t *data, std::size_t size);

private:
    int m_master = -1;
    std::string m_slavePath;
    std::string m_linkPath;
};

} // namespace deltapick::rig
