#pragma once
/// The teach document being edited, with every edit undoable (QUndoStack). Edits that would make the
/// document invalid (empty or duplicate names, a Move to a missing point, a speed out of range) are
/// refused with editRefused(); renaming a point renames it in every Move.

#include "core/teach/teach_types.h"

#include <QObject>
#include <QUndoStack>

namespace deltapick::ui {

class TeachEditor : public QObject
{
    Q_OBJECT

public:
    explicit TeachEditor(QObject *parent = nullptr);

    [[nodiscard]] const teach::TeachDocument &document() const { return m_document; }
    [[nodiscard]] QUndoStack *undoStack() { return &m_undo; }

    /// Replaces the whole document as one undoable edit labelled `text`. False (and editRefused)
    /// when `after` is invalid; nothing is pushed when it equals the current document.
    bool apply(const teach::TeachDocument &after, const QString &text);

    /// Inserts `point` at `row` (−1: at the end); an empty name becomes uniquePointName().
    bool addPoint(teach::TeachPoint point, int row = -1);
    /// Refused while a program moves to the point.
    bool removePoint(int row);
    /// Moves a point up (delta −1) or down (+1) in the list.
    bool movePoint(int row, int delta);
    /// Replaces a point; a new name is carried into every Move that used the old one.
    bool setPoint(int row, const teach::TeachPoint &point);
    /// "P1", "P2", … : the first not yet used.
    [[nodiscard]] QString uniquePointName() const;

    /// Appends an empty program; an empty name becomes "Program 1", "Program 2", …
    bool addProgram(QString name = {});
    bool removeProgram(int index);
    bool renameProgram(int index, const QString &name);
    /// Inserts a step at `row` (−1: at the end) of program `program`.
    bool addStep(int program, const teach::ProgramStep &step, int row = -1);
    bool removeStep(int program, int row);
    bool moveStep(int program, int row, int delta);
    bool setStep(int program, int row, const teach::ProgramStep &step);

signals:
    /// The document changed (an edit, undo or redo).
    void documentChanged();
    /// An edit was not made, and why (translated).
    void editRefused(const QString &reason);

private:
    friend class TeachDocumentEdit;
    void setDocument(const teach::TeachDocument &document);
    bool refuse(const QString &reason);
    [[nodiscard]] bool validProgram(int index);

    teach::TeachDocument m_document;
    QUndoStack m_undo;
};

} // namespace deltapick::ui
