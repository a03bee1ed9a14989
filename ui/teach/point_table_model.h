#pragma once
/// The taught points as a table: name, x, y, z [mm], φ [°], reachable (✓/✗, the reason as tooltip),
/// note. Every cell but "reachable" is editable; edits go through the TeachEditor (undoable) and
/// are checked there (a coordinate must be a finite number, a name unique and not empty).

#include "core/teach/reach_check.h"
#include "ui/teach/teach_editor.h"

#include <QAbstractTableModel>

#include <functional>

namespace deltapick::ui {

class PointTableModel : public QAbstractTableModel
{
    Q_OBJECT

public:
    enum Column { Name, X, Y, Z, Phi, Reach, Note, ColumnCount };

    explicit PointTableModel(TeachEditor *editor, QObject *parent = nullptr);

    /// How reach is judged; empty: no robot attached (the column shows "–").
    void setReachCheck(std::function<teach::ReachCheck(const teach::TeachPoint &)> check);
    [[nodiscard]] bool hasReachCheck() const { return bool(m_reach); }
    /// The reach of the point in `row` (not ok with a reason when no robot is attached).
    [[nodiscard]] teach::ReachCheck reach(int row) const;

    [[nodiscard]] int rowCount(const QModelIndex &parent = {}) const override;
    [[nodiscard]] int columnCount(const QModelIndex &parent = {}) const override;
    [[nodiscard]] QVariant data(const QModelIndex &index, int role) const override;
    [[nodiscard]] QVariant headerData(int section, Qt::Orientation orientation, int role) const override;
    [[nodiscard]] Qt::ItemFlags flags(const QModelIndex &index) const override;
    bool setData(const QModelIndex &index, const QVariant &value, int role) override;

private:
    TeachEditor *m_editor;
    std::function<teach::ReachCheck(const teach::TeachPoint &)> m_reach;
};

} // namespace deltapick::ui
