#include "ui/teach/point_table_model.h"

#include <QBrush>
#include <QColor>

#include <cmath>
#include <numbers>

namespace deltapick::ui {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

} // namespace

PointTableModel::PointTableModel(TeachEditor *editor, QObject *parent)
    : QAbstractTableModel(parent)
    , m_editor(editor)
{
    connect(editor, &TeachEditor::documentChanged, this, [this] {
        beginResetModel();
        endResetModel();
    });
}

void PointTableModel::setReachCheck(std::function<teach::ReachCheck(const teach::TeachPoint &)> check)
{
    m_reach = std::move(check);
    if (rowCount() > 0)
        emit dataChanged(index(0, Reach), index(rowCount() - 1, Reach));
}

teach::ReachCheck PointTableModel::reach(int row) const
{
    if (row < 0 || row >= rowCount())
        return {false, tr("no point selected")};
    if (!m_reach)
        return {false, tr("no robot attached")};
    return m_reach(m_editor->document().points[std::size_t(row)]);
}

int PointTableModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : int(m_editor->document().points.size());
}

int PointTableModel::columnCount(const QModelIndex &parent) const { return parent.isValid() ? 0 : ColumnCount; }

QVariant PointTableModel::data(const QModelIndex &index, int role) const
{
    if (!index.isValid() || index.row() >= rowCount())
        return {};
    const teach::TeachPoint &p = m_editor->document().points[std::size_t(index.row())];
    const bool show = role == Qt::DisplayRole || role == Qt::EditRole;
    switch (index.column()) {
    case Name:
        return show ? QVariant(p.name) : QVariant();
    case X:
    case Y:
    case Z:
    case Phi: {
        const double v = index.column() == X ? p.pose.x * 1e3 : index.column() == Y ? p.pose.y * 1e3
                       : index.column() == Z ? p.pose.z * 1e3 : p.pose.phi * kDeg;
        if (role == Qt::DisplayRole)
            return QString::number(v, 'f', index.column() == Phi ? 2 : 1);
        if (role == Qt::EditRole)
            return v;
        if (role == Qt::TextAlignmentRole)
            return QVariant::fromValue(Qt::AlignRight | Qt::AlignVCenter);
        return {};
    }
    case Reach: {
        if (!m_reach)
            return role == Qt::DisplayRole ? QVariant(QStringLiteral("–")) : role == Qt::ToolTipRole ? QVariant(tr("no robot attached")) : QVariant();
        const teach::ReachCheck r = m_reach(p);
        if (role == Qt::DisplayRole)
            return r.ok ? QStringLiteral("✓") : QStringLiteral("✗");
        if (role == Qt::ToolTipRole)
            return r.ok ? tr("reachable") : tr("not reachable: %1").arg(r.reason);
        if (role == Qt::ForegroundRole)
            return QBrush(r.ok ? QColor(0x2e, 0x7d, 0x32) : QColor(0xc6, 0x28, 0x28));
        if (role == Qt::TextAlignmentRole)
            return QVariant::fromValue(Qt::AlignCenter);
        return {};
    }
    case Note:
        return show ? QVariant(p.note) : QVariant();
    default:
        return {};
    }
}

QVariant PointTableModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (role != Qt::DisplayRole)
        return {};
    if (orientation == Qt::Vertical)
        return section + 1;
    switch (section) {
    case Name:
        return tr("Name");
    case X:
        return tr("x [mm]");
    case Y:
        return tr("y [mm]");
    case Z:
        return tr("z [mm]");
    case Phi:
        return tr("φ [°]");
    case Reach:
        return tr("Reach");
    case Note:
        return tr("Note");
    default:
        return {};
    }
}

Qt::ItemFlags PointTableModel::flags(const QModelIndex &index) const
{
    if (!index.isValid())
        return Qt::NoItemFlags;
    Qt::ItemFlags f = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
    if (index.column() != Reach)
        f |= Qt::ItemIsEditable;
    return f;
}

bool PointTableModel::setData(const QModelIndex &index, const QVariant &value, int role)
{
    if (!index.isValid() || role != Qt::EditRole || index.row() >= rowCount())
        return false;
    teach::TeachPoint p = m_editor->document().points[std::size_t(index.row())];
    switch (index.column()) {
    case Name:
        p.name = value.toString().trimmed();
        break;
    case Note:
        p.note = value.toString();
        break;
    case X:
    case Y:
    case Z:
    case Phi: {
        bool ok = false;
        const double v = value.toString().trimmed().replace(QLatin1Char(','), QLatin1Char('.')).toDouble(&ok);
        if (!ok || !std::isfinite(v) || std::abs(v) > 1e6) {
            emit m_editor->editRefused(tr("%1 = %2: must be a number").arg(headerData(index.column(), Qt::Horizontal, Qt::DisplayRole).toString(),
                                                                            value.toString()));
            return false;
        }
        if (index.column() == X)
            p.pose.x = v * 1e-3;
        else if (index.column() == Y)
            p.pose.y = v * 1e-3;
        else if (index.column() == Z)
            p.pose.z = v * 1e-3;
        else
            p.pose.phi = v / kDeg;
        break;
    }
    default:
        return false;
    }
    return m_editor->setPoint(index.row(), p);
}

} // namespace deltapick::ui
