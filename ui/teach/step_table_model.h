#pragma once
/// The steps of one program as a table: kind, target or value, speed. Editable: a Move's point and
/// speed [%], a Vacuum's state (check box), a Wait's seconds, a Conveyor's speed [m/s]. The step a
/// running program executes is highlighted.

#include "ui/teach/teach_editor.h"

#include <QAbstractTableModel>

namespace deltapick::ui {

class StepTableModel : public QAbstractTableModel
{
    Q_OBJECT

public:
    enum Column { Kind, Value, Speed, ColumnCount };

    explicit StepTableModel(TeachEditor *editor, QObject *parent = nullptr);

    /// Shows program `index` of the document (−1: none).
    void setProgram(int index);
    [[nodiscard]] int program() const { return m_program; }
    /// Highlights step `row` of the program named `program` (−1: none).
    void setCurrent(const QString &program, int row);
    [[nodiscard]] int currentRow() const;
    /// Translated name of a step kind.
    [[nodiscard]] static QString kindText(teach::ProgramStep::Kind kind);

    [[nodiscard]] int rowCount(const QModelIndex &parent = {}) const override;
    [[nodiscard]] int columnCount(const QModelIndex &parent = {}) const override;
    [[nodiscard]] QVariant data(const QModelIndex &index, int role) const override;
    [[nodiscard]] QVariant headerData(int section, Qt::Orientation orientation, int role) const override;
    [[nodiscard]] Qt::ItemFlags flags(const QModelIndex &index) const override;
    bool setData(const QModelIndex &index, const QVariant &value, int role) override;

private:
    [[nodiscard]] const teach::TeachProgram *shown() const;

    TeachEditor *m_editor;
    int m_program = -1;
    QString m_currentProgram;
    int m_currentRow = -1;
};

} // namespace deltapick::ui
