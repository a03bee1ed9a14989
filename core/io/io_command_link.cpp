#include "core/io/io_command_link.h"

#include <algorithm>

namespace deltapick::io {

IoCommandLink::IoCommandLink() : IoCommandLink(Settings{}) {}

IoCommandLink::IoCommandLink(const Settings &settings) : m_settings(settings) {}

IoCommandLink::Submit IoCommandLink::submit(std::string body, bool internal, bool coalesce, std::uint64_t *id)
{
    if (coalesce) {
        const std::string_view name = commandName(body);
        const auto same = std::find_if(m_queue.begin(), m_queue.end(),
                                       [name](const Entry &e) { return commandName(e.body) == name; });
        if (same != m_queue.end()) {
            same->body = std::move(body);
            same->internal = internal;
            if (id)
                *id = same->id;
            return Submit::Coalesced;
        }
    }
    if (m_queue.size() >= m_settings.capacity)
        return Submit::Full;
    const std::uint64_t newId = m_nextId++;
    m_queue.push_back(Entry{newId, std::move(body), internal});
    if (id)
        *id = newId;
    return Submit::Queued;
}

std::optional<std::string> IoCommandLink::transmission(Clock::time_point now)
{
    if (m_inFlight) {
        if (!m_inFlight->retransmitDue)
            return std::nullopt;
        m_inFlight->retransmitDue = false;
        ++m_inFlight->attempts;
        m_inFlight->deadline = now + m_settings.timeout;
        ++m_stats.retries;
        ++m_stats.sent;
        return m_inFlight->frame;
    }
    if (m_queue.empty())
        return std::nullopt;
    Pending pending;
    pending.entry = std::move(m_queue.front());
    m_queue.pop_front();
    pending.seq = m_nextSeq++;
    pending.frame = encodeCommand(pending.seq, pending.entry.body);
    pending.attempts = 1;
    pending.firstSent = now;
    pending.deadline = now + m_settings.timeout;
    m_inFlight = std::move(pending);
    ++m_stats.sent;
    return m_inFlight->frame;
}

IoCommandLink::Result IoCommandLink::finish(bool ok, std::string reason, std::vector<std::string> values,
                                            Clock::time_point now)
{
    Result result;
    result.id = m_inFlight->entry.id;
    result.body = m_inFlight->entry.body;
    result.command = std::string(commandName(result.body));
    result.ok = ok;
    result.reason = std::move(reason);
    result.values = std::move(values);
    result.attempts = m_inFlight->attempts;
    result.latency = now - m_inFlight->firstSent;
    result.internal = m_inFlight->entry.internal;
    if (!ok)
        ++m_stats.failed;
    m_inFlight.reset();
    return result;
}

std::optional<IoCommandLink::Result> IoCommandLink::checkTimeout(Clock::time_point now)
{
    if (!m_inFlight || m_inFlight->retransmitDue || now < m_inFlight->deadline)
        return std::nullopt;
    ++m_stats.timeouts;
    if (m_inFlight->attempts <= m_settings.maxRetries) {
        m_inFlight->retransmitDue = true;
        return std::nullopt;
    }
    return finish(false, "TIMEOUT", {}, now);
}

std::optional<IoCommandLink::Result> IoCommandLink::onAck(const AckFrame &ack, Clock::time_point now)
{
    if (!m_inFlight || ack.seq != m_inFlight->seq || ack.command != commandName(m_inFlight->entry.body)) {
        ++m_stats.staleReplies;
        return std::nullopt;
    }
    return finish(true, {}, ack.values, now);
}

std::optional<IoCommandLink::Result> IoCommandLink::onNak(const NakFrame &nak, Clock::time_point now)
{
    ++m_stats.naks;
    if (!m_inFlight) {
        ++m_stats.staleReplies;
        return std::nullopt;
    }
    if (!nak.seq || isTransportNak(nak.reason)) {
        // The board could not read a frame; with one command in flight it was ours.
        if (m_inFlight->attempts <= m_settings.maxRetries) {
            m_inFlight->retransmitDue = true;
            return std::nullopt;
        }
        return finish(false, nak.reasonText, {}, now);
    }
    if (*nak.seq != m_inFlight->seq) {
        ++m_stats.staleReplies;
        return std::nullopt;
    }
    return finish(false, nak.reasonText, {}, now);
}

std::vector<IoCommandLink::Result> IoCommandLink::abortAll(const std::string &reason)
{
    std::vector<Result> results;
    const auto now = Clock::now();
    if (m_inFlight)
        results.push_back(finish(false, reason, {}, now));
    for (Entry &entry : m_queue) {
        Result result;
        result.id = entry.id;
        result.body = std::move(entry.body);
        result.command = std::string(commandName(result.body));
        result.reason = reason;
        result.internal = entry.internal;
        ++m_stats.failed;
        results.push_back(std::move(result));
    }
    m_queue.clear();
    return results;
}

} // namespace deltapick::io
