#pragma once
/// A bare protocol client for the firmware-in-the-loop tests: writes any bytes (including damaged
/// frames the driver would never send) to the board's port and collects what comes back, parsed
/// with the desktop codec. Synchronous, for the test thread only.

#include "core/io/io_line_framer.h"
#include "core/io/io_protocol.h"

#include <QElapsedTimer>
#include <QSerialPort>

#include <functional>
#include <optional>
#include <string>
#include <vector>

class RawBoardClient
{
public:
    bool open(const QString &path)
    {
        m_port.setPortName(path);
        m_port.setBaudRate(115200);
        return m_port.open(QIODevice::ReadWrite);
    }

    void sendRaw(const QByteArray &bytes)
    {
        m_port.write(bytes);
        m_port.waitForBytesWritten(100);
    }

    void send(std::uint8_t seq, const std::string &body)
    {
        sendRaw(QByteArray::fromStdString(deltapick::io::encodeCommand(seq, body)));
    }

    /// Reads until a frame matching `match` arrives (returned) or `timeoutMs` passes (nullopt).
    std::optional<deltapick::io::BoardFrame> waitFor(const std::function<bool(const deltapick::io::BoardFrame &)> &match,
                                                     int timeoutMs)
    {
        QElapsedTimer timer;
        timer.start();
        while (timer.elapsed() < timeoutMs) {
            while (const auto line = m_framer.next()) {
                const deltapick::io::ParseResult parsed = deltapick::io::parseBoardLine(*line);
                if (parsed.frame && match(*parsed.frame))
                    return parsed.frame;
            }
            if (m_port.waitForReadyRead(10)) {
                const QByteArray data = m_port.readAll();
                m_framer.feed(std::string_view(data.constData(), static_cast<std::size_t>(data.size())));
            }
        }
        return std::nullopt;
    }

    template<typename T>
    std::optional<T> waitForType(int timeoutMs, const std::function<bool(const T &)> &match = {})
    {
        const auto frame = waitFor(
            [&match](const deltapick::io::BoardFrame &f) {
                const T *p = std::get_if<T>(&f);
                return p && (!match || match(*p));
            },
            timeoutMs);
        if (!frame)
            return std::nullopt;
        return std::get<T>(*frame);
    }

private:
    QSerialPort m_port;
    deltapick::io::IoLineFramer m_framer{deltapick::io::kMaxBoardLineLength};
};
