#include "core/rig/bus/serial_transaction_queue.h"

namespace deltapick::rig {

std::optional<SerialTransactionQueue::Clock::time_point> SerialTransactionQueue::advance(Clock::time_point now,
                                                                                         const Timing &timing)
{
    for (;;) {
        if (!m_current) {
            if (m_jobs.empty())
                return std::nullopt;
            Current c{std::move(m_jobs.front()), {}, {}, std::nullopt, {}};
            m_jobs.pop_front();
            if (timing.emulateWire) {
                c.requestEnd = modbus::requestEndOnWire(c.job.firstByte, c.job.lastByte, c.job.requestWireBytes,
                                                        timing.line, m_lineFreeAt);
                c.executeAt = c.requestEnd + modbus::t35(timing.line);
            } else {
                c.requestEnd = c.job.lastByte;
                c.executeAt = c.job.lastByte;
            }
            m_current = std::move(c);
        }
        Current &c = *m_current;
        if (!c.reply) {
            if (now < c.executeAt)
                return c.executeAt;
            c.reply = c.job.execute();
            if (!c.reply) {
                m_lineFreeAt = c.requestEnd;
                m_current.reset();
                continue;
            }
            c.replyEnd = c.executeAt + c.reply->latency
                       + (timing.emulateWire ? modbus::frameTime(c.reply->wireBytes, timing.line)
                                             : std::chrono::nanoseconds{0});
        }
        if (now < c.replyEnd)
            return c.replyEnd;
        if (c.reply->deliver)
            c.reply->deliver();
        m_lineFreeAt = c.replyEnd;
        m_current.reset();
    }
}

void SerialTransactionQueue::clear()
{
    m_jobs.clear();
    m_current.reset();
}

} // namespace deltapick::rig
