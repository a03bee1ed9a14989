#include "core/rig/ioboard/pty_endpoint.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

namespace deltapick::rig {

namespace {

void setError(std::string *error, const std::string &what)
{
    if (error)
        *error = what + ": " + std::strerror(errno);
}

} // namespace

PtyEndpoint::~PtyEndpoint()
{
    close();
}

bool PtyEndpoint::open(const std::string &linkPath, std::string *error)
{
    close();
    const int master = ::posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (master < 0) {
        setError(error, "posix_openpt");
        return false;
    }
    if (::grantpt(master) != 0 || ::unlockpt(master) != 0) {
        setError(error, "grantpt/unlockpt");
        ::close(master);
        return false;
    }
    char name[128] = {};
    if (::ptsname_r(master, name, sizeof(name)) != 0) {
        setError(error, "ptsname_r");
        ::close(master);
        return false;
    }
    // Raw mode now: the settings outlive this descriptor, and with the default echo the board would
    // read its own output until the application sets the port up. Opening and closing the slave
    // also puts the master into the "no peer" (POLLHUP) state that peerAttached() relies on.
    const int slave = ::open(name, O_RDWR | O_NOCTTY);
    if (slave < 0) {
        setError(error, std::string("open ") + name);
        ::close(master);
        return false;
    }
    termios tio{};
    if (::tcgetattr(slave, &tio) == 0) {
        ::cfmakeraw(&tio);
        ::tcsetattr(slave, TCSANOW, &tio);
    }
    ::close(slave);

    struct stat existing{};
    if (::lstat(linkPath.c_str(), &existing) == 0) {
        if (!S_ISLNK(existing.st_mode)) { // never replace anything but a (stale) link
            errno = EEXIST;
            setError(error, "port path " + linkPath);
            ::close(master);
            return false;
        }
        ::unlink(linkPath.c_str());
    }
    if (::symlink(name, linkPath.c_str()) != 0) {
        setError(error, "symlink " + linkPath);
        ::close(master);
        return false;
    }
    m_master = master;
    m_slavePath = name;
    m_linkPath = linkPath;
    return true;
}

void PtyEndpoint::close()
{
    if (m_master < 0)
        return;
    ::close(m_master);
    m_master = -1;
    // Only remove the link if it is still ours.
    char target[128] = {};
    const ssize_t length = ::readlink(m_linkPath.c_str(), target, sizeof(target) - 1);
    if (length > 0 && m_slavePath == std::string(target, static_cast<std::size_t>(length)))
        ::unlink(m_linkPath.c_str());
}

bool PtyEndpoint::peerAttached() const
{
    if (m_master < 0)
        return false;
    pollfd descriptor{m_master, POLLIN, 0};
    if (::poll(&descriptor, 1, 0) < 0)
        return false;
    return (descriptor.revents & POLLHUP) == 0;
}

std::size_t PtyEndpoint::read(std::uint8_t *buffer, std::size_t capacity)
{
    if (m_master < 0 || capacity == 0)
        return 0;
    const ssize_t count = ::read(m_master, buffer, capacity);
    return count > 0 ? static_cast<std::size_t>(count) : 0; // EAGAIN, or EIO while nobody has the slave
}

std::size_t PtyEndpoint::write(const std::uint8_t *data, std::size_t size)
{
    if (m_master < 0 || size == 0)
        return 0;
    const ssize_t count = ::write(m_master, data, size);
    return count > 0 ? static_cast<std::size_t>(count) : 0;
}

} // namespace deltapick::rig
