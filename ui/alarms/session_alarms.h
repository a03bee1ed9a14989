#pragma once
/// The alarms the alarms panel holds in memory: every alarm when there is no database, and those the
/// database did not store (closed, full or read-only). Their ids are negative (−1, −2, …) so they never
/// collide with the database's. No widgets.

#include "core/production/production_types.h"

#include <QVector>

#include <deque>
#include <vector>

namespace deltapick::ui {

class SessionAlarms
{
public:
    /// At most this many are kept; the oldest go first.
    static constexpr std::size_t kLimit = 5000;

    /// Keeps `alarm` (its id is replaced) and returns the id it got (< 0).
    qint64 add(production::AlarmRecord alarm);
    /// Marks alarm `id` acknowledged at `now` [s, Unix]; the first time is kept. False for an unknown id.
    bool acknowledge(qint64 id, double now);
    [[nodiscard]] const std::deque<production::AlarmRecord> &records() const { return m_records; }
    [[nodiscard]] int unacknowledged() const;
    void clear() { m_records.clear(); }

private:
    std::deque<production::AlarmRecord> m_records;
    qint64 m_nextId = -1;
};

/// Which of `received` (alarms handed to the panel, oldest first) the database stored: each one is
/// paired with the oldest unpaired row of `recorded` (rows written since the last check, oldest first)
/// with the same source, severity and message. true = stored.
[[nodiscard]] std::vector<bool> matchRecorded(const std::vector<production::AlarmRecord> &received,
                                              const QVector<production::AlarmRecord> &recorded);

} // namespace deltapick::ui
