#pragma once
/// A pseudo-terminal pair in raw mode: the master side stays with the simulator, the slave side
/// (/dev/pts/N) is what a Modbus client opens like a serial port. Optionally a symlink with a stable
/// name points at the slave (e.g. /tmp/deltapick-bus0).
///
/// The simulator also keeps one slave descriptor open, so the master never sees a hang-up when a client
/// closes and reopens the port. Not thread-safe: owned by one bus server.

#include <string>

namespace deltapick::rig {

class PseudoTerminal
{
public:
    /// Opens the pair; throws std::system_error. `linkPath`: symlink to create (an existing symlink is
    /// replaced; any other file there makes the constructor throw).
    explicit PseudoTerminal(std::string linkPath = {});
    ~PseudoTerminal();
    PseudoTerminal(const PseudoTerminal &) = delete;
    PseudoTerminal &operator=(const PseudoTerminal &) = delete;

    [[nodiscard]] bool isOpen() const { return m_master >= 0; }
    /// Non-blocking, close-on-exec master descriptor (-1 when closed).
    [[nodiscard]] int masterFd() const { return m_master; }
    /// The slave device, e.g. "/dev/pts/7" (empty when closed).
    [[nodiscard]] const std::string &slavePath() const { return m_slavePath; }
    /// The symlink, or empty.
    [[nodiscard]] const std::string &linkPath() const { return m_linkPath; }
    /// What a client should open: the symlink if there is one, else the slave device.
    [[nodiscard]] const std::string &clientPath() const { return m_linkPath.empty() ? m_slavePath : m_linkPath; }

    /// Closes both sides and removes the symlink: a client's port reports an error ("unplugged").
    void close();
    /// A new pair (a new /dev/pts number); the symlink, if any, is pointed at it.
    void reopen();
    /// Suspends (true) or resumes (false) the slave side's output, as tcflow(TCOOFF / TCOON) does:
    /// the client's writes stall with nothing on the wire and no error, like a USB adapter whose
    /// driver hangs. Survives the client closing and reopening the port. False when closed.
    bool setClientOutputSuspended(bool suspended);

private:
    void open();

    std::string m_linkPath;
    std::string m_slavePath;
    int m_master = -1;
    int m_slaveKeepAlive = -1;
};

} // namespace deltapick::rig
