#include "core/rig/bus/pseudo_terminal.h"

#include <cerrno>
#include <climits>
#include <fcntl.h>
#include <pty.h>
#include <sys/stat.h>
#include <system_error>
#include <termios.h>
#include <unistd.h>

namespace deltapick::rig {

namespace {

[[noreturn]] void throwErrno(const std::string &what)
{
    throw std::system_error(errno, std::generic_category(), what);
}

void setFlags(int fd, bool nonBlocking)
{
    const int fl = fcntl(fd, F_GETFL);
    if (fl < 0 || (nonBlocking && fcntl(fd, F_SETFL, fl | O_NONBLOCK) < 0))
        throwErrno("fcntl(F_SETFL)");
    const int fdFlags = fcntl(fd, F_GETFD);
    if (fdFlags < 0 || fcntl(fd, F_SETFD, fdFlags | FD_CLOEXEC) < 0)
        throwErrno("fcntl(F_SETFD)");
}

} // namespace

PseudoTerminal::PseudoTerminal(std::string linkPath)
    : m_linkPath(std::move(linkPath))
{
    open();
}

PseudoTerminal::~PseudoTerminal()
{
    close();
}

void PseudoTerminal::open()
{
    termios raw{};
    cfmakeraw(&raw);
    cfsetispeed(&raw, B19200);
    cfsetospeed(&raw, B19200);
    char name[PATH_MAX] = {};
    int master = -1;
    int slave = -1;
    if (openpty(&master, &slave, name, &raw, nullptr) != 0)
        throwErrno("openpty");
    m_master = master;
    m_slaveKeepAlive = slave;
    m_slavePath = name;
    setFlags(m_master, true);
    setFlags(m_slaveKeepAlive, false);

    if (!m_linkPath.empty()) {
        struct stat st{};
        if (lstat(m_linkPath.c_str(), &st) == 0) {
            if (!S_ISLNK(st.st_mode)) {
                const std::string path = m_linkPath;
                m_linkPath.clear();
                close();
                errno = EEXIST;
                throwErrno("refusing to replace " + path + ", not a symlink");
            }
            ::unlink(m_linkPath.c_str());
        }
        if (::symlink(m_slavePath.c_str(), m_linkPath.c_str()) != 0) {
            const std::string path = m_linkPath;
            m_linkPath.clear();
            close();
            throwErrno("symlink " + path);
        }
    }
}

void PseudoTerminal::close()
{
    if (!m_linkPath.empty() && m_master >= 0)
        ::unlink(m_linkPath.c_str());
    if (m_slaveKeepAlive >= 0)
        ::close(m_slaveKeepAlive);
    if (m_master >= 0)
        ::close(m_master);
    m_master = -1;
    m_slaveKeepAlive = -1;
    m_slavePath.clear();
}

void PseudoTerminal::reopen()
{
    close();
    open();
}

bool PseudoTerminal::setClientOutputSuspended(bool suspended)
{
    return m_slaveKeepAlive >= 0 && tcflow(m_slaveKeepAlive, suspended ? TCOOFF : TCOON) == 0;
}

} // namespace deltapick::rig
