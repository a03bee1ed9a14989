#include "ui/teach/step_table_model.h"

#include <QBrush>
#include <QColor>

#include <cmath>

namespace deltapick::ui {

using teach::ProgramStep;

StepTableModel::StepTableModel(TeachEditor *editor, QObject *parent)
    : QAbstractTableModel(parent)
    , m_editor(editor)
{
    connect(editor, &TeachEditor::documentChanged, this, [this] {
        beginResetModel();
        if (m_program >= int(m_editor->document().programs.size()))
            m_program = int(m_editor->document().programs.size()) - 1;
        endResetModel();
    });
}

void StepTableModel::setProgram(int index)
{
    beginResetModel();
    m_program = index >= 0 && index < int(m_editor->document().programs.size()) ? index : -1;
    endResetModel();
}

void StepTableModel::setCurrent(const QString &program, int row)
{
    m_currentProgram = program;
    m_currentRow = row;
    if (rowCount() > 0)
        emit dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1), {Qt::BackgroundRole});
}

int StepTableModel::currentRow() const
{
    const teach::TeachProgram *p = shown();
    return p && p->name == m_currentProgram ? m_currentRow : -1;
}

const teach::TeachProgram *StepTableModel::shown() const
{
    const auto &programs = m_editor->document().programs;
    return m_program >= 0 && m_program < int(programs.size()) ? &programs[std::size_t(m_program)] : nullptr;
}

QString StepTableModel::kindText(ProgramStep::Kind kind)
{
    switch (kind) {
    case ProgramStep::Move:
        return tr("Move");
    case ProgramStep::Vacuum:
        return tr("Vacuum");
    case ProgramStep::Wait:
        return tr("Wait");
    case ProgramStep::Conveyor:
        return tr("Conveyor");
    }
    return {};
}

int StepTableModel::rowCount(const QModelIndex &parent) const
{
    const teach::TeachProgram *p = shown();
    return parent.isValid() || !p ? 0 : int(p->steps.size());
}

int StepTableModel::columnCount(const QModelIndex &parent) const { return parent.isValid() ? 0 : ColumnCount; }

QVariant StepTableModel::data(const QModelIndex &index, int role) const
{
    const teach::TeachProgram *p = shown();
    if (!index.isValid() || !p || index.row() >= int(p->steps.size()))
        return {};
    const ProgramStep &s = p->steps[std::size_t(index.row())];
    if (role == Qt::BackgroundRole)
        return index.row() == currentRow() ? QVariant(QBrush(QColor(0xff, 0xe0, 0x82))) : QVariant();
    const bool show = role == Qt::DisplayRole || role == Qt::EditRole;
    switch (index.column()) {
    case Kind:
        return role == Qt::DisplayRole ? QVariant(kindText(s.kind)) : QVariant();
    case Value:
        switch (s.kind) {
        case ProgramStep::Move:
            return show ? QVariant(s.point) : QVariant();
        case ProgramStep::Vacuum:
            if (role == Qt::CheckStateRole)
                return s.on ? Qt::Checked : Qt::Unchecked;
            return role == Qt::DisplayRole ? QVariant(s.on ? tr("on") : tr("off")) : QVariant();
        case ProgramStep::Wait:
            return role == Qt::DisplayRole ? QVariant(tr("%1 s").arg(s.seconds, 0, 'f', 2)) : role == Qt::EditRole ? QVariant(s.seconds) : QVariant();
        case ProgramStep::Conveyor:
            return role == Qt::DisplayRole ? QVariant(tr("%1 m/s").arg(s.conveyorSpeed, 0, 'f', 3))
                 : role == Qt::EditRole    ? QVariant(s.conveyorSpeed)
                                           : QVariant();
        }
        return {};
    case Speed:
        if (s.kind != ProgramStep::Move)
            return {};
        return role == Qt::DisplayRole ? QVariant(tr("%1 %").arg(s.speed * 100.0, 0, 'f', 0)) : role == Qt::EditRole ? QVariant(s.speed * 100.0) : QVariant();
    default:
        return {};
    }
}

QVariant StepTableModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (role != Qt::DisplayRole)
        return {};
    if (orientation == Qt::Vertical)
        return section + 1;
    switch (section) {
    case Kind:
        return tr("Step");
    case Value:
        return tr("Point / value");
    case Speed:
        return tr("Speed");
    default:
        return {};
    }
}

Qt::ItemFlags StepTableModel::flags(const QModelIndex &index) const
{
    const teach::TeachProgram *p = shown();
    if (!index.isValid() || !p || index.row() >= int(p->steps.size()))
        return Qt::NoItemFlags;
    Qt::ItemFlags f = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
    const ProgramStep &s = p->steps[std::size_t(index.row())];
    if (index.column() == Value)
        f |= s.kind == ProgramStep::Vacuum ? Qt::ItemIsUserCheckable : Qt::ItemIsEditable;
    if (index.column() == Speed && s.kind == ProgramStep::Move)
        f |= Qt::ItemIsEditable;
    return f;
}

bool StepTableModel::setData(const QModelIndex &index, const QVariant &value, int role)
{
    const teach::TeachProgram *p = shown();
    if (!index.isValid() || !p || index.row() >= int(p->steps.size()))
        return false;
    ProgramStep s = p->steps[std::size_t(index.row())];
    auto number = [&](double &out, double scale) {
        bool ok = false;
        const double v = value.toString().trimmed().replace(QLatin1Char(','), QLatin1Char('.')).toDouble(&ok);
        if (!ok || !std::isfinite(v)) {
            emit m_editor->editRefused(tr("Step %1: %2 is not a number").arg(index.row() + 1).arg(value.toString()));
            return false;
        }
        out = v * scale;
        return true;
    };
    if (index.column() == Value && s.kind == ProgramStep::Vacuum && role == Qt::CheckStateRole) {
        s.on = value.toInt() == Qt::Checked;
    } else if (role != Qt::EditRole) {
        return false;
    } else if (index.column() == Value) {
        switch (s.kind) {
        case ProgramStep::Move:
            s.point = value.toString().trimmed();
            break;
        case ProgramStep::Vacuum:
            return false;
        case ProgramStep::Wait:
            if (!number(s.seconds, 1.0))
                return false;
            break;
        case ProgramStep::Conveyor:
            if (!number(s.conveyorSpeed, 1.0))
                return false;
            break;
        }
    } else if (index.column() == Speed && s.kind == ProgramStep::Move) {
        if (!number(s.speed, 0.01))
            return false;
    } else {
        return false;
    }
    return m_editor->setStep(m_program, index.row(), s);
}

} // namespace deltapick::ui
