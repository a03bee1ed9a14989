#include "ui/alarms/alarms_panel.h"

#include "core/production/production_csv.h"
#include "ui/common/status_colors.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDateTime>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QPushButton>
#include <QSet>
#include <QTableView>
#include <QVBoxLayout>

#include <algorithm>

namespace deltapick::ui {

namespace {

double nowUnix() { return double(QDateTime::currentMSecsSinceEpoch()) / 1e3; }

bool newerFirst(const AlarmRow &a, const AlarmRow &b) { return a.record.time > b.record.time; }

} // namespace

AlarmsPanel::AlarmsPanel(QWidget *parent)
    : QWidget(parent)
    , m_model(this)
{
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(buildControls());
    m_note = new QLabel(this);
    m_note->setObjectName(QStringLiteral("alarmsNote"));
    m_note->setWordWrap(true);
    layout->addWidget(m_note);

    m_table = new QTableView(this);
    m_table->setModel(&m_model);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setSelectionMode(QAbstractItemView::ExtendedSelection);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setAlternatingRowColors(true);
    m_table->verticalHeader()->hide();
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->horizontalHeader()->setSectionResizeMode(AlarmTableModel::Message, QHeaderView::Stretch);
    layout->addWidget(m_table, 1);

    m_exportStatus = new QLabel(this);
    m_exportStatus->setObjectName(QStringLiteral("alarmsExportStatus"));
    m_exportStatus->setWordWrap(true);
    m_exportStatus->hide();
    layout->addWidget(m_exportStatus);

    m_refreshTimer.setSingleShot(true);
    connect(&m_refreshTimer, &QTimer::timeout, this, &AlarmsPanel::refreshNow);
    m_sinceRefresh.start();
    reloadHistory();
    refreshNow();
}

QWidget *AlarmsPanel::buildControls()
{
    auto *bar = new QWidget(this);
    auto *row = new QHBoxLayout(bar);
    row->setContentsMargins(0, 0, 0, 0);

    m_unackBox = new QCheckBox(tr("Unacknowledged only"), bar);
    connect(m_unackBox, &QCheckBox::toggled, this, &AlarmsPanel::setUnacknowledgedOnly);

    m_severityBox = new QComboBox(bar);
    m_severityBox->addItem(tr("All severities"), QString());
    m_severityBox->addItem(tr("Alarms"), QStringLiteral("alarm"));
    m_severityBox->addItem(tr("Warnings"), QStringLiteral("warning"));
    m_severityBox->addItem(tr("Information"), QStringLiteral("info"));
    connect(m_severityBox, &QComboBox::currentIndexChanged, this,
            [this](int index) { setSeverityFilter(m_severityBox->itemData(index).toString()); });

    m_runBox = new QComboBox(bar);
    m_runBox->setToolTip(tr("The run whose alarms are listed; earlier runs are the history."));
    connect(m_runBox, &QComboBox::currentIndexChanged, this,
            [this](int index) { setViewedRun(m_runBox->itemData(index).toLongLong()); });

    auto *ackSelected = new QPushButton(tr("Acknowledge selected"), bar);
    connect(ackSelected, &QPushButton::clicked, this, &AlarmsPanel::acknowledgeSelected);
    auto *ackAll = new QPushButton(tr("Acknowledge all"), bar);
    ackAll->setToolTip(tr("Acknowledge every listed alarm."));
    connect(ackAll, &QPushButton::clicked, this, &AlarmsPanel::acknowledgeAll);
    auto *csv = new QPushButton(tr("Export CSV…"), bar);
    csv->setToolTip(tr("Save the listed alarms (filters apply) as CSV."));
    connect(csv, &QPushButton::clicked, this, &AlarmsPanel::exportCsvInteractive);

    row->addWidget(m_unackBox);
    row->addWidget(m_severityBox);
    row->addWidget(new QLabel(tr("Run:"), bar));
    row->addWidget(m_runBox);
    row->addStretch(1);
    row->addWidget(ackSelected);
    row->addWidget(ackAll);
    row->addWidget(csv);
    return bar;
}

void AlarmsPanel::setDatabase(production::ProductionDb *db, qint64 runId)
{
    for (const production::AlarmRecord &a : m_pending)
        m_memory.add(a); // received for the previous database, never checked against it
    m_pending.clear();
    m_db = db;
    m_runId = db ? std::max<qint64>(runId, 0) : 0;
    m_checkedUpTo = 0;
    QVector<production::AlarmRecord> newest;
    if (m_db && m_db->isOpen() && m_db->readAlarms(m_runId, 1, false, &newest) && !newest.isEmpty())
        m_checkedUpTo = newest.front().id;
    reloadHistory();
    refreshNow();
}

void AlarmsPanel::reloadHistory()
{
    const QSignalBlocker block(m_runBox);
    m_runBox->clear();
    if (!m_db) {
        m_runBox->addItem(tr("This session"), qint64(0));
    } else {
        if (m_runId > 0)
            m_runBox->addItem(tr("This run (#%1)").arg(m_runId), m_runId);
        m_runBox->addItem(tr("All runs"), qint64(0));
        const QVector<production::RunRecord> runs = m_db->isOpen() ? m_db->runs() : QVector<production::RunRecord>();
        for (auto it = runs.rbegin(); it != runs.rend(); ++it) {
            if (it->id == m_runId)
                continue;
            m_runBox->addItem(tr("Run #%1, %2 %3").arg(it->id).arg(AlarmTableModel::timeText(it->startedAt), it->description),
                              it->id);
        }
    }
    m_runBox->setCurrentIndex(0);
    m_viewRun = m_runBox->itemData(0).toLongLong();
}

QVector<qint64> AlarmsPanel::historyRuns() const
{
    QVector<qint64> ids;
    for (int i = 0; i < m_runBox->count(); ++i)
        ids.append(m_runBox->itemData(i).toLongLong());
    return ids;
}

void AlarmsPanel::setUnacknowledgedOnly(bool on)
{
    m_unacknowledgedOnly = on;
    const QSignalBlocker block(m_unackBox);
    m_unackBox->setChecked(on);
    refreshNow();
}

bool AlarmsPanel::setSeverityFilter(const QString &severity)
{
    const int index = m_severityBox->findData(severity);
    if (index < 0)
        return false;
    m_severity = severity;
    const QSignalBlocker block(m_severityBox);
    m_severityBox->setCurrentIndex(index);
    refreshNow();
    return true;
}

bool AlarmsPanel::setViewedRun(qint64 runId)
{
    const int index = m_runBox->findData(runId);
    if (index < 0)
        return false;
    m_viewRun = runId;
    const QSignalBlocker block(m_runBox);
    m_runBox->setCurrentIndex(index);
    refreshNow();
    return true;
}

void AlarmsPanel::addAlarm(const QString &source, const QString &severity, const QString &message)
{
    production::AlarmRecord a;
    a.runId = m_runId;
    a.time = nowUnix();
    a.severity = severity;
    a.source = source;
    a.message = message;
    if (m_db)
        m_pending.push_back(a); // the database's owner records it; checked at the refresh
    else
        m_memory.add(a);
    scheduleRefresh();
}

void AlarmsPanel::scheduleRefresh()
{
    if (m_refreshTimer.isActive())
        return;
    const qint64 period = 1000 / kMaxRefreshRate;
    m_refreshTimer.start(int(std::clamp<qint64>(period - m_sinceRefresh.elapsed(), 0, period)));
}

void AlarmsPanel::reconcilePending()
{
    if (m_pending.empty())
        return;
    QVector<production::AlarmRecord> recent;
    const int depth = int(m_pending.size()) + 256;
    if (!m_db || !m_db->isOpen() || !m_db->readAlarms(m_runId, depth, false, &recent)) {
        for (const production::AlarmRecord &a : m_pending)
            m_memory.add(a);
        m_pending.clear();
        return;
    }
    QVector<production::AlarmRecord> fresh; // oldest first
    qint64 newest = m_checkedUpTo;
    for (auto it = recent.rbegin(); it != recent.rend(); ++it) {
        if (it->id > m_checkedUpTo)
            fresh.append(*it);
        newest = std::max(newest, it->id);
    }
    const std::vector<bool> stored = matchRecorded(m_pending, fresh);
    for (std::size_t i = 0; i < m_pending.size(); ++i) {
        if (!stored[i])
            m_memory.add(m_pending[i]);
    }
    m_pending.clear();
    m_checkedUpTo = newest;
}

bool AlarmsPanel::listed(const production::AlarmRecord &a) const
{
    return (!m_unacknowledgedOnly || !a.acknowledged) && (m_severity.isEmpty() || a.severity == m_severity);
}

bool AlarmsPanel::readDatabase(int limit, QVector<production::AlarmRecord> *out, QString *problem) const
{
    if (!m_db->isOpen()) {
        *problem = tr("The production database is not open: alarms are listed from memory and not kept.");
        return false;
    }
    if (!m_db->readAlarms(m_viewRun, limit, m_unacknowledgedOnly, out)) {
        *problem = tr("Cannot read the alarms from the production database: %1").arg(m_db->lastError());
        return false;
    }
    return true;
}

void AlarmsPanel::refreshNow()
{
    m_refreshTimer.stop();
    m_sinceRefresh.restart();
    reconcilePending();

    QString problem;
    QVector<AlarmRow> rows;
    int count = m_memory.unacknowledged(); // memory alarms all belong to the current run
    if (m_db) {
        QVector<production::AlarmRecord> stored;
        if (readDatabase(kRowLimit, &stored, &problem)) {
            for (const production::AlarmRecord &a : stored) {
                if (listed(a))
                    rows.append(AlarmRow{a});
            }
        }
        const qint64 n = m_db->isOpen() ? m_db->unacknowledgedAlarmCount(m_runId) : -1;
        if (n >= 0)
            count += int(n);
        else if (problem.isEmpty())
            problem = tr("Cannot count the unacknowledged alarms: %1").arg(m_db->lastError());
        if (problem.isEmpty() && !m_db->healthy())
            problem = tr("The production database failed: %1. Alarms it could not store are listed as not kept.")
                          .arg(m_db->lastError());
    }
    if (m_viewRun == 0 || m_viewRun == m_runId) {
        const auto &memory = m_memory.records();
        for (auto it = memory.rbegin(); it != memory.rend(); ++it) { // newest first, like the database's
            if (listed(*it))
                rows.append(AlarmRow{*it});
        }
    }
    std::stable_sort(rows.begin(), rows.end(), newerFirst); // ties keep the newest-first order
    if (rows.size() > kRowLimit)
        rows.resize(kRowLimit);

    QSet<qint64> selected;
    for (const QModelIndex &index : m_table->selectionModel()->selectedRows())
        selected.insert(index.data(AlarmTableModel::IdRole).toLongLong());
    m_model.setRows(std::move(rows));
    for (int r = 0; r < m_model.rowCount(); ++r) {
        if (selected.contains(m_model.rows()[r].record.id))
            m_table->selectionModel()->select(m_model.index(r, 0),
                                              QItemSelectionModel::Select | QItemSelectionModel::Rows);
    }

    m_problem = problem;
    showProblem();
    if (count != m_unacknowledged) {
        m_unacknowledged = count;
        emit unacknowledgedChanged(count);
    }
}

void AlarmsPanel::showProblem()
{
    if (!m_problem.isEmpty()) {
        m_note->setText(m_problem);
        m_note->setStyleSheet(colors::statusStyleSheet(Severity::Error));
    } else if (!m_db) {
        m_note->setText(tr("No database: alarms are shown but not kept."));
        m_note->setStyleSheet(colors::statusStyleSheet(Severity::Warning));
    }
    m_note->setVisible(!m_problem.isEmpty() || !m_db);
}

QString AlarmsPanel::problemText() const { return m_note->isVisibleTo(this) ? m_note->text() : QString(); }

void AlarmsPanel::acknowledge(const QVector<qint64> &ids)
{
    QString failure;
    const double now = nowUnix();
    for (const qint64 id : ids) {
        if (id < 0)
            m_memory.acknowledge(id, now);
        else if (m_db && !m_db->acknowledgeAlarm(id) && failure.isEmpty())
            failure = m_db->lastError();
    }
    refreshNow();
    if (!failure.isEmpty()) {
        m_problem = tr("Could not acknowledge: %1").arg(failure)
                    + (m_problem.isEmpty() ? QString() : QStringLiteral("\n") + m_problem);
        showProblem();
    }
}

void AlarmsPanel::acknowledgeSelected()
{
    QVector<qint64> ids;
    for (const QModelIndex &index : m_table->selectionModel()->selectedRows())
        ids.append(index.data(AlarmTableModel::IdRole).toLongLong());
    acknowledge(ids);
}

void AlarmsPanel::acknowledgeAll()
{
    QVector<qint64> ids;
    for (const AlarmRow &row : m_model.rows()) {
        if (!row.record.acknowledged)
            ids.append(row.record.id);
    }
    acknowledge(ids);
}

bool AlarmsPanel::exportCsv(const QString &path, QString *error) const
{
    QVector<production::AlarmRecord> records;
    QString problem;
    if (m_db && !readDatabase(0, &records, &problem)) {
        if (error)
            *error = tr("cannot export the alarms to %1: %2").arg(path, problem);
        return false;
    }
    records.erase(std::remove_if(records.begin(), records.end(),
                                 [this](const production::AlarmRecord &a) { return !listed(a); }),
                  records.end());
    if (m_viewRun == 0 || m_viewRun == m_runId) {
        for (const production::AlarmRecord &a : m_memory.records()) {
            if (listed(a))
                records.append(a);
        }
    }
    std::stable_sort(records.begin(), records.end(),
                     [](const production::AlarmRecord &a, const production::AlarmRecord &b) { return a.time < b.time; });
    QList<QStringList> rows;
    rows.reserve(records.size());
    for (const production::AlarmRecord &a : records) {
        rows.append({a.id > 0 ? QString::number(a.id) : QString(), a.runId == 0 ? QString() : QString::number(a.runId),
                     production::csvTime(a.time), a.severity, a.source, a.message,
                     a.acknowledged ? QStringLiteral("1") : QStringLiteral("0"), production::csvTime(a.acknowledgedAt)});
    }
    const QStringList header{QStringLiteral("id"),       QStringLiteral("run_id"),       QStringLiteral("time"),
                             QStringLiteral("severity"), QStringLiteral("source"),       QStringLiteral("message"),
                             QStringLiteral("acknowledged"), QStringLiteral("acknowledged_at")};
    return production::writeCsvFile(path, header, rows, error);
}

void AlarmsPanel::exportCsvInteractive()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Export alarms as CSV"), QStringLiteral("alarms.csv"),
                                                      tr("CSV files (*.csv)"));
    if (path.isEmpty())
        return;
    QString error;
    const bool ok = exportCsv(path, &error);
    m_exportStatus->setText(ok ? tr("Saved the alarms to %1.").arg(path) : error);
    m_exportStatus->setStyleSheet(colors::statusStyleSheet(ok ? Severity::Ok : Severity::Error));
    m_exportStatus->show();
}

} // namespace deltapick::ui
