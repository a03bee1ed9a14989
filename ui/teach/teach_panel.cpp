#include "ui/teach/teach_panel.h"

#include "core/cell/cell_controller.h"
#include "core/teach/cell_program_host.h"
#include "core/teach/program_runner.h"
#include "core/teach/teach_file.h"
#include "ui/teach/point_table_model.h"
#include "ui/teach/program_panel.h"
#include "ui/teach/teach_editor.h"

#include <QAction>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QPushButton>
#include <QSplitter>
#include <QTableView>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>

#include <numbers>
#include <utility>

namespace deltapick::ui {

namespace {

QPushButton *button(const QString &text, const char *name, QWidget *parent)
{
    auto *b = new QPushButton(text, parent);
    b->setObjectName(QLatin1String(name));
    return b;
}

} // namespace

TeachPanel::TeachPanel(QWidget *parent)
    : QWidget(parent)
    , m_editor(new TeachEditor(this))
    , m_model(new PointTableModel(m_editor, this))
{
    m_table = new QTableView(this);
    m_table->setObjectName(QStringLiteral("teachPoints"));
    m_table->setModel(m_model);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setSelectionMode(QAbstractItemView::SingleSelection);
    m_table->horizontalHeader()->setStretchLastSection(true);

    m_record = button(tr("Record"), "teachRecord", this);
    m_record->setToolTip(tr("Add the robot's measured pose as a new point"));
    m_delete = button(tr("Delete"), "teachDelete", this);
    m_up = button(tr("Up"), "teachUp", this);
    m_down = button(tr("Down"), "teachDown", this);
    m_goTo = button(tr("Go to"), "teachGoTo", this);
    m_speed = new QDoubleSpinBox(this);
    m_speed->setObjectName(QStringLiteral("teachGoToSpeed"));
    m_speed->setRange(1.0, 100.0);
    m_speed->setDecimals(0);
    m_speed->setValue(25.0);
    m_speed->setSuffix(tr(" %"));
    m_speed->setToolTip(tr("Go-to speed, percent of the robot's limits"));
    m_preview = new QLabel(this);
    m_preview->setObjectName(QStringLiteral("goToPreview"));
    m_preview->setWordWrap(true);

    QUndoStack *stack = m_editor->undoStack();
    QAction *undo = stack->createUndoAction(this, tr("Undo"));
    undo->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Z));
    undo->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    QAction *redo = stack->createRedoAction(this, tr("Redo"));
    redo->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z));
    redo->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    addAction(undo);
    addAction(redo);
    m_undo = new QToolButton(this);
    m_undo->setObjectName(QStringLiteral("teachUndo"));
    m_undo->setDefaultAction(undo);
    m_redo = new QToolButton(this);
    m_redo->setObjectName(QStringLiteral("teachRedo"));
    m_redo->setDefaultAction(redo);
    m_save = button(tr("Save…"), "teachSave", this);
    m_load = button(tr("Load…"), "teachLoad", this);
    m_status = new QLabel(this);
    m_status->setObjectName(QStringLiteral("teachStatus"));
    m_status->setWordWrap(true);

    m_programs = new ProgramPanel(m_editor, this);

    auto *pointButtons = new QHBoxLayout;
    for (QWidget *w : {static_cast<QWidget *>(m_record), static_cast<QWidget *>(m_delete), static_cast<QWidget *>(m_up),
                       static_cast<QWidget *>(m_down)})
        pointButtons->addWidget(w);
    pointButtons->addStretch();
    auto *goTo = new QHBoxLayout;
    goTo->addWidget(m_goTo);
    goTo->addWidget(m_speed);
    goTo->addWidget(m_preview, 1);
    auto *pointsBox = new QGroupBox(tr("Points"), this);
    auto *pointsLayout = new QVBoxLayout(pointsBox);
    pointsLayout->addWidget(m_table, 1);
    pointsLayout->addLayout(pointButtons);
    pointsLayout->addLayout(goTo);
    auto *programsBox = new QGroupBox(tr("Programs"), this);
    auto *programsLayout = new QVBoxLayout(programsBox);
    programsLayout->addWidget(m_programs);
    auto *split = new QSplitter(Qt::Horizontal, this);
    split->addWidget(pointsBox);
    split->addWidget(programsBox);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 2);
    auto *bottom = new QHBoxLayout;
    bottom->addWidget(m_undo);
    bottom->addWidget(m_redo);
    bottom->addWidget(m_save);
    bottom->addWidget(m_load);
    bottom->addWidget(m_status, 1);
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(split, 1);
    layout->addLayout(bottom);

    connect(m_record, &QPushButton::clicked, this, &TeachPanel::recordPoint);
    connect(m_delete, &QPushButton::clicked, this, &TeachPanel::deleteSelected);
    connect(m_up, &QPushButton::clicked, this, [this] { moveSelected(-1); });
    connect(m_down, &QPushButton::clicked, this, [this] { moveSelected(+1); });
    connect(m_goTo, &QPushButton::clicked, this, &TeachPanel::goToSelected);
    connect(m_save, &QPushButton::clicked, this, &TeachPanel::saveWithDialog);
    connect(m_load, &QPushButton::clicked, this, &TeachPanel::loadWithDialog);
    connect(m_table->selectionModel(), &QItemSelectionModel::currentRowChanged, this, [this] {
        updatePreview();
        updateButtons();
    });
    connect(m_editor, &TeachEditor::documentChanged, this, [this] {
        updatePreview();
        updateButtons();
    });
    connect(m_editor, &TeachEditor::editRefused, this, [this](const QString &why) { showStatus(why, true); });
    connect(stack, &QUndoStack::indexChanged, this, [this, stack] {
        if (stack->index() > 0 || stack->canRedo())
            showStatus(stack->canUndo() ? tr("Last edit: %1").arg(stack->undoText()) : tr("Nothing to undo"), false);
    });
    updatePreview();
    updateButtons();
}

TeachPanel::~TeachPanel() { detach(); }

bool TeachPanel::attached() const { return !m_cell.isNull(); }

const teach::TeachDocument &TeachPanel::document() const { return m_editor->document(); }

void TeachPanel::attach(cell::CellController *cell, const kinematics::DeltaKinematics &kinematics,
                        const kinematics::WorkspaceEnvelope &envelope)
{
    detach();
    m_cell = cell;
    m_kin = kinematics;
    m_envelope = envelope;
    m_model->setReachCheck([this](const teach::TeachPoint &p) { return teach::checkReach(p, *m_kin, m_envelope); });
    if (cell) {
        m_host = new teach::CellProgramHost(cell, this);
        m_runner = new teach::ProgramRunner(m_host, this);
        connect(m_host, &teach::CellProgramHost::moveFinished, m_runner, &teach::ProgramRunner::onMoveFinished);
        connect(m_host, &teach::CellProgramHost::lost, m_runner, &teach::ProgramRunner::abort);
        connect(m_runner, &teach::ProgramRunner::finished, this, [this] { updateButtons(); });
        connect(m_runner, &teach::ProgramRunner::stepStarted, this, [this] { updateButtons(); });
        m_programs->setRunner(m_runner);
        connect(cell, &cell::CellController::stateChanged, this, &TeachPanel::onCellState);
        connect(cell, &cell::CellController::manualMoveFinished, this, [this](bool completed, const QString &message) {
            if (m_goToPoint.isEmpty())
                return;
            const QString point = std::exchange(m_goToPoint, QString());
            showStatus(completed ? tr("Reached %1").arg(point) : tr("Go to %1 failed: %2").arg(point, message), !completed);
            updateButtons();
            emit goToFinished(completed, message);
        });
    }
    onCellState();
    updatePreview();
}

void TeachPanel::detach()
{
    if (m_runner)
        m_runner->stop();
    if (m_programs)
        m_programs->setRunner(nullptr);
    if (cell::CellController *c = m_cell.data())
        disconnect(c, nullptr, this, nullptr);
    delete m_runner;
    m_runner = nullptr;
    delete m_host;
    m_host = nullptr;
    m_cell = nullptr;
    m_goToPoint.clear();
    if (m_model)
        m_model->setReachCheck({});
    m_kin.reset();
    if (m_programs)
        onCellState();
}

void TeachPanel::onCellState()
{
    const cell::CellController *c = m_cell.data();
    const bool manual = c && c->state() == cell::CellState::Manual;
    m_programs->setRunAllowed(manual, !c ? tr("No cell attached")
                                      : manual ? QString()
                                               : tr("Programs run in manual operation only (now %1)")
                                                     .arg(QLatin1String(cell::cellStateName(c->state()))));
    if (!manual)
        m_goToPoint.clear();
    updateButtons();
}

int TeachPanel::selectedPoint() const
{
    const QModelIndex i = m_table->selectionModel()->currentIndex();
    return i.isValid() && i.row() < m_model->rowCount() ? i.row() : -1;
}

void TeachPanel::selectPoint(int row)
{
    m_table->selectRow(row);
    m_table->setCurrentIndex(m_model->index(row, 0));
}

QString TeachPanel::previewText() const { return m_preview->text(); }

QString TeachPanel::statusText() const { return m_status->text(); }

void TeachPanel::showStatus(const QString &text, bool error)
{
    m_status->setText(text);
    m_status->setStyleSheet(error ? QStringLiteral("color: #c62828;") : QString());
}

void TeachPanel::setMeasured(const kinematics::Pose &pose)
{
    if (!pose.isFinite())
        return;
    m_measured = pose;
    updatePreview();
    updateButtons();
}

void TeachPanel::recordPoint()
{
    if (!m_measured) {
        showStatus(tr("No measured pose yet: nothing recorded"), true);
        return;
    }
    const int row = selectedPoint() < 0 ? -1 : selectedPoint() + 1;
    teach::TeachPoint p{m_editor->uniquePointName(), *m_measured, {}};
    if (m_editor->addPoint(p, row))
        selectPoint(row < 0 ? m_model->rowCount() - 1 : row);
}

void TeachPanel::deleteSelected()
{
    const int row = selectedPoint();
    if (row >= 0 && m_editor->removePoint(row) && m_model->rowCount() > 0)
        selectPoint(std::min(row, m_model->rowCount() - 1));
}

void TeachPanel::moveSelected(int delta)
{
    const int row = selectedPoint();
    if (m_editor->movePoint(row, delta))
        selectPoint(row + delta);
}

void TeachPanel::goToSelected()
{
    const int row = selectedPoint();
    cell::CellController *c = m_cell.data();
    if (row < 0 || !c)
        return;
    if (c->state() != cell::CellState::Manual) {
        showStatus(tr("Go to needs manual operation (now %1)").arg(QLatin1String(cell::cellStateName(c->state()))), true);
        return;
    }
    if (m_runner && m_runner->isActive()) {
        showStatus(tr("A program is running"), true);
        return;
    }
    const teach::TeachPoint point = m_editor->document().points[std::size_t(row)];
    if (const teach::ReachCheck r = m_model->reach(row); !r.ok) {
        showStatus(tr("Go to %1 refused: %2").arg(point.name, r.reason), true);
        return;
    }
    m_goToPoint = point.name;
    showStatus(tr("Going to %1…").arg(point.name), false);
    c->moveToPose(point.pose, m_speed->value() / 100.0); // ends with manualMoveFinished
    updateButtons();
}

void TeachPanel::updatePreview()
{
    const int row = selectedPoint();
    if (row < 0) {
        m_preview->setText(tr("Select a point to preview the move"));
        return;
    }
    const teach::TeachPoint &p = m_editor->document().points[std::size_t(row)];
    const QString distance = m_measured ? tr("%1 mm, Δφ %2° from here")
                                              .arg((p.pose.position() - m_measured->position()).norm() * 1e3, 0, 'f', 1)
                                              .arg((p.pose.phi - m_measured->phi) * 180.0 / std::numbers::pi, 0, 'f', 1)
                                        : tr("distance unknown (no measured pose)");
    const teach::ReachCheck r = m_model->reach(row);
    m_preview->setText(tr("%1: %2; %3").arg(p.name, distance, r.ok ? tr("reachable") : tr("not reachable: %1").arg(r.reason)));
}

void TeachPanel::updateButtons()
{
    const int row = selectedPoint();
    const int rows = m_model->rowCount();
    m_record->setEnabled(m_measured.has_value());
    m_delete->setEnabled(row >= 0);
    m_up->setEnabled(row > 0);
    m_down->setEnabled(row >= 0 && row + 1 < rows);
    const cell::CellController *c = m_cell.data();
    const bool manual = c && c->state() == cell::CellState::Manual;
    const bool programActive = m_runner && m_runner->isActive();
    m_goTo->setEnabled(manual && row >= 0 && m_goToPoint.isEmpty() && !programActive);
    m_goTo->setToolTip(manual ? tr("Move the robot to the selected point") : tr("Needs the cell in manual operation"));
}

QString TeachPanel::saveTo(const QString &path)
{
    const QString why = teach::saveTeachFile(path, m_editor->document());
    if (why.isEmpty()) {
        m_path = path;
        showStatus(tr("Saved %1").arg(path), false);
    } else {
        showStatus(tr("Not saved: %1").arg(why), true);
    }
    return why;
}

QString TeachPanel::loadFrom(const QString &path)
{
    const teach::TeachLoadResult r = teach::loadTeachFile(path);
    if (!r.ok) {
        const QString why = r.errors.join(QLatin1Char('\n'));
        showStatus(tr("Not loaded: %1").arg(why), true);
        return why;
    }
    m_editor->apply(r.document, tr("Load %1").arg(path));
    m_path = path;
    showStatus(r.errors.isEmpty() ? tr("Loaded %1").arg(path) : tr("Loaded %1 (%2)").arg(path, r.errors.join(QStringLiteral("; "))),
               false);
    return {};
}

void TeachPanel::saveWithDialog()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Save teach file"), m_path, tr("Teach files (*.json)"));
    if (!path.isEmpty())
        saveTo(path);
}

void TeachPanel::loadWithDialog()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Load teach file"), m_path, tr("Teach files (*.json)"));
    if (!path.isEmpty())
        loadFrom(path);
}

} // namespace deltapick::ui
