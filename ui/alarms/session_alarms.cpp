#include "ui/alarms/session_alarms.h"

#include <algorithm>

namespace deltapick::ui {

qint64 SessionAlarms::add(production::AlarmRecord alarm)
{
    alarm.id = m_nextId--;
    m_records.push_back(alarm);
    while (m_records.size() > kLimit)
        m_records.pop_front();
    return alarm.id;
}

bool SessionAlarms::acknowledge(qint64 id, double now)
{
    const auto it = std::find_if(m_records.begin(), m_records.end(),
                                 [id](const production::AlarmRecord &a) { return a.id == id; });
    if (it == m_records.end())
        return false;
    if (!it->acknowledged) {
        it->acknowledged = true;
        it->acknowledgedAt = now;
    }
    return true;
}

int SessionAlarms::unacknowledged() const
{
    return int(std::count_if(m_records.begin(), m_records.end(),
                             [](const production::AlarmRecord &a) { return !a.acknowledged; }));
}

std::vector<bool> matchRecorded(const std::vector<production::AlarmRecord> &received,
                                const QVector<production::AlarmRecord> &recorded)
{
    std::vector<bool> stored(received.size(), false);
    std::vector<bool> used(std::size_t(recorded.size()), false);
    for (std::size_t i = 0; i < received.size(); ++i) {
        const production::AlarmRecord &a = received[i];
        for (std::size_t r = 0; r < used.size(); ++r) {
            const production::AlarmRecord &b = recorded[qsizetype(r)];
            if (!used[r] && b.source == a.source && b.severity == a.severity && b.message == a.message) {
                used[r] = true;
                stored[i] = true;
                break;
            }
        }
    }
    return stored;
}

} // namespace deltapick::ui
