#include "ui/teach/teach_editor.h"

#include <QUndoCommand>

namespace deltapick::ui {

/// One edit: the document before and after (teach documents are small; snapshots keep undo exact).
class TeachDocumentEdit : public QUndoCommand
{
public:
    TeachDocumentEdit(TeachEditor *editor, teach::TeachDocument before, teach::TeachDocument after, const QString &text)
        : QUndoCommand(text)
        , m_editor(editor)
        , m_before(std::move(before))
        , m_after(std::move(after))
    {
    }
    void undo() override { m_editor->setDocument(m_before); }
    void redo() override { m_editor->setDocument(m_after); }

private:
    TeachEditor *m_editor;
    teach::TeachDocument m_before;
    teach::TeachDocument m_after;
};

TeachEditor::TeachEditor(QObject *parent)
    : QObject(parent)
{
}

void TeachEditor::setDocument(const teach::TeachDocument &document)
{
    m_document = document;
    emit documentChanged();
}

bool TeachEditor::refuse(const QString &reason)
{
    emit editRefused(reason);
    return false;
}

bool TeachEditor::apply(const teach::TeachDocument &after, const QString &text)
{
    if (const QStringList errors = teach::validateTeach(after); !errors.isEmpty())
        return refuse(tr("%1 refused: %2").arg(text, errors.join(QStringLiteral("; "))));
    if (after == m_document)
        return true;
    m_undo.push(new TeachDocumentEdit(this, m_document, after, text));
    return true;
}

QString TeachEditor::uniquePointName() const
{
    for (int i = 1;; ++i) {
        const QString name = QStringLiteral("P%1").arg(i);
        if (m_document.pointIndex(name) < 0)
            return name;
    }
}

bool TeachEditor::addPoint(teach::TeachPoint point, int row)
{
    if (point.name.isEmpty())
        point.name = uniquePointName();
    teach::TeachDocument d = m_document;
    const auto size = int(d.points.size());
    const int at = row < 0 || row > size ? size : row;
    d.points.insert(d.points.begin() + at, point);
    return apply(d, tr("Record point %1").arg(point.name));
}

bool TeachEditor::removePoint(int row)
{
    if (row < 0 || row >= int(m_document.points.size()))
        return refuse(tr("Delete refused: no point in row %1").arg(row + 1));
    const QString name = m_document.points[std::size_t(row)].name;
    for (const teach::TeachProgram &p : m_document.programs)
        for (std::size_t s = 0; s < p.steps.size(); ++s)
            if (p.steps[s].kind == teach::ProgramStep::Move && p.steps[s].point == name)
                return refuse(tr("Point %1 is used by program %2, step %3: not deleted").arg(name, p.name).arg(s + 1));
    teach::TeachDocument d = m_document;
    d.points.erase(d.points.begin() + row);
    return apply(d, tr("Delete point %1").arg(name));
}

bool TeachEditor::movePoint(int row, int delta)
{
    const int to = row + delta;
    if (row < 0 || to < 0 || row >= int(m_document.points.size()) || to >= int(m_document.points.size()))
        return false;
    teach::TeachDocument d = m_document;
    std::swap(d.points[std::size_t(row)], d.points[std::size_t(to)]);
    return apply(d, tr("Move point %1").arg(d.points[std::size_t(to)].name));
}

bool TeachEditor::setPoint(int row, const teach::TeachPoint &point)
{
    if (row < 0 || row >= int(m_document.points.size()))
        return refuse(tr("Edit refused: no point in row %1").arg(row + 1));
    teach::TeachDocument d = m_document;
    const QString old = d.points[std::size_t(row)].name;
    d.points[std::size_t(row)] = point;
    if (old != point.name)
        for (teach::TeachProgram &p : d.programs)
            for (teach::ProgramStep &s : p.steps)
                if (s.kind == teach::ProgramStep::Move && s.point == old)
                    s.point = point.name;
    return apply(d, old == point.name ? tr("Edit point %1").arg(old) : tr("Rename point %1 to %2").arg(old, point.name));
}

bool TeachEditor::addProgram(QString name)
{
    for (int i = 1; name.isEmpty(); ++i)
        if (m_document.programIndex(tr("Program %1").arg(i)) < 0)
            name = tr("Program %1").arg(i);
    teach::TeachDocument d = m_document;
    d.programs.push_back({name, {}});
    return apply(d, tr("New program %1").arg(name));
}

bool TeachEditor::validProgram(int index)
{
    if (index >= 0 && index < int(m_document.programs.size()))
        return true;
    emit editRefused(tr("Edit refused: no program %1").arg(index + 1));
    return false;
}

bool TeachEditor::removeProgram(int index)
{
    if (!validProgram(index))
        return false;
    teach::TeachDocument d = m_document;
    const QString name = d.programs[std::size_t(index)].name;
    d.programs.erase(d.programs.begin() + index);
    return apply(d, tr("Delete program %1").arg(name));
}

bool TeachEditor::renameProgram(int index, const QString &name)
{
    if (!validProgram(index))
        return false;
    teach::TeachDocument d = m_document;
    const QString old = d.programs[std::size_t(index)].name;
    d.programs[std::size_t(index)].name = name;
    return apply(d, tr("Rename program %1 to %2").arg(old, name));
}

bool TeachEditor::addStep(int program, const teach::ProgramStep &step, int row)
{
    if (!validProgram(program))
        return false;
    teach::TeachDocument d = m_document;
    auto &steps = d.programs[std::size_t(program)].steps;
    const auto size = int(steps.size());
    const int at = row < 0 || row > size ? size : row;
    steps.insert(steps.begin() + at, step);
    return apply(d, tr("Add step: %1").arg(teach::describeStep(step)));
}

bool TeachEditor::removeStep(int program, int row)
{
    if (!validProgram(program))
        return false;
    teach::TeachDocument d = m_document;
    auto &steps = d.programs[std::size_t(program)].steps;
    if (row < 0 || row >= int(steps.size()))
        return refuse(tr("Delete refused: no step %1").arg(row + 1));
    const QString text = tr("Delete step: %1").arg(teach::describeStep(steps[std::size_t(row)]));
    steps.erase(steps.begin() + row);
    return apply(d, text);
}

bool TeachEditor::moveStep(int program, int row, int delta)
{
    if (!validProgram(program))
        return false;
    teach::TeachDocument d = m_document;
    auto &steps = d.programs[std::size_t(program)].steps;
    const int to = row + delta;
    if (row < 0 || to < 0 || row >= int(steps.size()) || to >= int(steps.size()))
        return false;
    std::swap(steps[std::size_t(row)], steps[std::size_t(to)]);
    return apply(d, tr("Move step: %1").arg(teach::describeStep(steps[std::size_t(to)])));
}

bool TeachEditor::setStep(int program, int row, const teach::ProgramStep &step)
{
    if (!validProgram(program))
        return false;
    teach::TeachDocument d = m_document;
    auto &steps = d.programs[std::size_t(program)].steps;
    if (row < 0 || row >= int(steps.size()))
        return refuse(tr("Edit refused: no step %1").arg(row + 1));
    steps[std::size_t(row)] = step;
    return apply(d, tr("Edit step: %1").arg(teach::describeStep(step)));
}

} // namespace deltapick::ui
