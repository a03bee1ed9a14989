#include "ui/teach/program_panel.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QTableView>
#include <QVBoxLayout>

namespace deltapick::ui {

using teach::ProgramStep;

namespace {

QPushButton *button(const QString &text, const char *name, QWidget *parent)
{
    auto *b = new QPushButton(text, parent);
    b->setObjectName(QLatin1String(name));
    return b;
}

} // namespace

ProgramPanel::ProgramPanel(TeachEditor *editor, QWidget *parent)
    : QWidget(parent)
    , m_editor(editor)
    , m_steps(new StepTableModel(editor, this))
{
    m_list = new QListWidget(this);
    m_list->setObjectName(QStringLiteral("programList"));
    m_list->setMaximumHeight(110);
    m_newProgram = button(tr("New program"), "programNew", this);
    m_deleteProgram = button(tr("Delete program"), "programDelete", this);

    m_table = new QTableView(this);
    m_table->setObjectName(QStringLiteral("programSteps"));
    m_table->setModel(m_steps);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setSelectionMode(QAbstractItemView::SingleSelection);
    m_table->horizontalHeader()->setStretchLastSection(true);

    m_kind = new QComboBox(this);
    m_kind->setObjectName(QStringLiteral("stepKind"));
    for (const ProgramStep::Kind k : {ProgramStep::Move, ProgramStep::Vacuum, ProgramStep::Wait, ProgramStep::Conveyor})
        m_kind->addItem(StepTableModel::kindText(k), int(k));
    m_add = button(tr("Add step"), "stepAdd", this);
    m_remove = button(tr("Remove step"), "stepRemove", this);
    m_up = button(tr("Up"), "stepUp", this);
    m_down = button(tr("Down"), "stepDown", this);
    m_run = button(tr("Run"), "programRun", this);
    m_step = button(tr("Step"), "programStep", this);
    m_stop = button(tr("Stop"), "programStop", this);
    m_status = new QLabel(this);
    m_status->setObjectName(QStringLiteral("programStatus"));
    m_status->setWordWrap(true);

    auto *programs = new QHBoxLayout;
    programs->addWidget(m_newProgram);
    programs->addWidget(m_deleteProgram);
    programs->addStretch();
    auto *steps = new QHBoxLayout;
    steps->addWidget(m_kind);
    steps->addWidget(m_add);
    steps->addWidget(m_remove);
    steps->addWidget(m_up);
    steps->addWidget(m_down);
    steps->addStretch();
    auto *run = new QHBoxLayout;
    run->addWidget(m_run);
    run->addWidget(m_step);
    run->addWidget(m_stop);
    run->addStretch();
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(new QLabel(tr("Programs"), this));
    layout->addWidget(m_list);
    layout->addLayout(programs);
    layout->addWidget(m_table, 1);
    layout->addLayout(steps);
    layout->addLayout(run);
    layout->addWidget(m_status);

    connect(m_editor, &TeachEditor::documentChanged, this, &ProgramPanel::rebuildList);
    connect(m_list, &QListWidget::currentRowChanged, this, [this](int row) {
        if (!m_rebuilding)
            m_steps->setProgram(row);
        updateButtons();
    });
    connect(m_list, &QListWidget::itemChanged, this, [this](QListWidgetItem *item) {
        if (m_rebuilding)
            return;
        const int row = m_list->row(item);
        if (row >= 0 && row < int(m_editor->document().programs.size())
            && item->text() != m_editor->document().programs[std::size_t(row)].name)
            if (!m_editor->renameProgram(row, item->text().trimmed()))
                rebuildList();
    });
    connect(m_table->selectionModel(), &QItemSelectionModel::currentRowChanged, this, &ProgramPanel::updateButtons);
    connect(m_newProgram, &QPushButton::clicked, this, [this] {
        if (m_editor->addProgram())
            selectProgram(int(m_editor->document().programs.size()) - 1);
    });
    connect(m_deleteProgram, &QPushButton::clicked, this, [this] { m_editor->removeProgram(selectedProgram()); });
    connect(m_add, &QPushButton::clicked, this, &ProgramPanel::addStep);
    connect(m_remove, &QPushButton::clicked, this, [this] { m_editor->removeStep(selectedProgram(), selectedStep()); });
    auto move = [this](int delta) {
        const int row = selectedStep();
        if (m_editor->moveStep(selectedProgram(), row, delta))
            m_table->selectRow(row + delta);
    };
    connect(m_up, &QPushButton::clicked, this, [move] { move(-1); });
    connect(m_down, &QPushButton::clicked, this, [move] { move(+1); });
    connect(m_run, &QPushButton::clicked, this, &ProgramPanel::runSelected);
    connect(m_step, &QPushButton::clicked, this, &ProgramPanel::stepSelected);
    connect(m_stop, &QPushButton::clicked, this, &ProgramPanel::stopProgram);
    connect(m_editor, &TeachEditor::editRefused, this, [this](const QString &why) { showStatus(why, true); });
    rebuildList();
}

void ProgramPanel::rebuildList()
{
    const int keep = selectedProgram();
    m_rebuilding = true;
    m_list->clear();
    for (const teach::TeachProgram &p : m_editor->document().programs) {
        auto *item = new QListWidgetItem(p.name, m_list);
        item->setFlags(item->flags() | Qt::ItemIsEditable);
    }
    const int count = m_list->count();
    m_list->setCurrentRow(keep >= 0 && keep < count ? keep : count - 1);
    m_rebuilding = false;
    if (m_steps->program() != m_list->currentRow())
        m_steps->setProgram(m_list->currentRow());
    updateButtons();
}

void ProgramPanel::setRunner(teach::ProgramRunner *runner)
{
    if (m_runner)
        disconnect(m_runner, nullptr, this, nullptr);
    m_runner = runner;
    if (runner) {
        connect(runner, &teach::ProgramRunner::stepStarted, this, [this, runner](int index, const QString &) {
            m_steps->setCurrent(runner->programName(), index);
            if (m_steps->currentRow() >= 0)
                m_table->selectRow(index);
            const teach::TeachProgram *shown = m_editor->document().program(runner->programName());
            showStatus(tr("Program %1: step %2 of %3").arg(runner->programName()).arg(index + 1)
                           .arg(shown ? int(shown->steps.size()) : 0),
                       false);
            updateButtons();
        });
        connect(runner, &teach::ProgramRunner::paused, this, [this, runner](int next) {
            m_steps->setCurrent(runner->programName(), next);
            showStatus(tr("Program %1 paused before step %2").arg(runner->programName()).arg(next + 1), false);
            updateButtons();
        });
        connect(runner, &teach::ProgramRunner::finished, this, [this](bool completed, const QString &message) {
            m_steps->setCurrent(QString(), -1);
            showStatus(completed ? tr("Completed: %1").arg(message) : tr("Ended: %1").arg(message), !completed);
            updateButtons();
        });
    }
    updateButtons();
}

void ProgramPanel::setRunAllowed(bool allowed, const QString &why)
{
    m_runAllowed = allowed;
    m_notAllowedWhy = why;
    updateButtons();
}

int ProgramPanel::selectedProgram() const { return m_list->currentRow(); }

void ProgramPanel::selectProgram(int index)
{
    m_list->setCurrentRow(index);
}

int ProgramPanel::selectedStep() const
{
    const QModelIndex i = m_table->selectionModel()->currentIndex();
    return i.isValid() ? i.row() : -1;
}

QString ProgramPanel::statusText() const { return m_status->text(); }

void ProgramPanel::showStatus(const QString &text, bool error)
{
    m_status->setText(text);
    m_status->setStyleSheet(error ? QStringLiteral("color: #c62828;") : QString());
}

void ProgramPanel::addStep()
{
    const int program = selectedProgram();
    if (program < 0 && !m_editor->addProgram())
        return;
    const int p = program < 0 ? int(m_editor->document().programs.size()) - 1 : program;
    ProgramStep step;
    switch (ProgramStep::Kind(m_kind->currentData().toInt())) {
    case ProgramStep::Move: {
        const auto &points = m_editor->document().points;
        if (points.empty()) {
            showStatus(tr("Record a point before adding a move"), true);
            return;
        }
        step = ProgramStep::move(points.front().name, 0.5);
        break;
    }
    case ProgramStep::Vacuum:
        step = ProgramStep::vacuum(true);
        break;
    case ProgramStep::Wait:
        step = ProgramStep::wait(0.5);
        break;
    case ProgramStep::Conveyor:
        step = ProgramStep::conveyor(0.0);
        break;
    }
    const int row = selectedStep() < 0 ? -1 : selectedStep() + 1;
    if (m_editor->addStep(p, step, row)) {
        selectProgram(p);
        m_table->selectRow(row < 0 ? m_steps->rowCount() - 1 : row);
    }
}

void ProgramPanel::runSelected()
{
    if (!m_runner)
        return;
    if (m_runner->isPaused()) {
        m_runner->resume();
        updateButtons();
        return;
    }
    if (!m_runAllowed) {
        showStatus(m_notAllowedWhy, true);
        return;
    }
    const int p = selectedProgram();
    QString why;
    if (p < 0 || !m_runner->run(m_editor->document(), m_editor->document().programs[std::size_t(p)].name, &why))
        showStatus(p < 0 ? tr("Select a program") : why, true);
    updateButtons();
}

void ProgramPanel::stepSelected()
{
    if (!m_runner)
        return;
    if (!m_runner->isActive()) {
        if (!m_runAllowed) {
            showStatus(m_notAllowedWhy, true);
            return;
        }
        const int p = selectedProgram();
        QString why;
        if (p < 0 || !m_runner->load(m_editor->document(), m_editor->document().programs[std::size_t(p)].name, &why)) {
            showStatus(p < 0 ? tr("Select a program") : why, true);
            return;
        }
    }
    m_runner->step();
    updateButtons();
}

void ProgramPanel::stopProgram()
{
    if (m_runner)
        m_runner->stop();
    updateButtons();
}

void ProgramPanel::updateButtons()
{
    const bool active = m_runner && m_runner->isActive();
    const bool hasProgram = selectedProgram() >= 0;
    const int step = selectedStep();
    const int steps = m_steps->rowCount();
    m_deleteProgram->setEnabled(hasProgram);
    m_remove->setEnabled(hasProgram && step >= 0);
    m_up->setEnabled(hasProgram && step > 0);
    m_down->setEnabled(hasProgram && step >= 0 && step + 1 < steps);
    const bool canStart = m_runner && m_runAllowed && hasProgram && steps > 0;
    m_run->setEnabled((canStart && !active) || (active && m_runner->isPaused()));
    m_step->setEnabled((canStart && !active) || (active && m_runner->isPaused()));
    m_stop->setEnabled(active);
    m_run->setToolTip(m_runAllowed ? QString() : m_notAllowedWhy);
}

} // namespace deltapick::ui
