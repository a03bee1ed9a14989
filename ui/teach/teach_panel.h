#pragma once
/// The teach panel: the taught points (record from the measured pose, edit, delete, reorder, go to
/// with a preview of distance and reach), every edit undoable (Undo / Redo, Ctrl+Z / Ctrl+Shift+Z),
/// saving and loading the teach file, and the program editor with Run / Step / Stop. Go to and Run
/// need the attached cell in manual operation.

#include "core/kinematics/delta_kinematics.h"
#include "core/kinematics/workspace.h"
#include "core/teach/teach_types.h"

#include <QPointer>
#include <QWidget>

#include <optional>

class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QTableView;
class QToolButton;

namespace deltapick::cell {
class CellController;
}
namespace deltapick::teach {
class CellProgramHost;
class ProgramRunner;
} // namespace deltapick::teach

namespace deltapick::ui {

class PointTableModel;
class ProgramPanel;
class TeachEditor;

class TeachPanel : public QWidget
{
    Q_OBJECT

public:
    explicit TeachPanel(QWidget *parent = nullptr);
    ~TeachPanel() override;

    /// Connects the panel to a cell (not owned) and the robot's kinematics and workspace (copied) for
    /// the reach column and the go-to preview. Replaces an earlier attachment.
    void attach(cell::CellController *cell, const kinematics::DeltaKinematics &kinematics,
                const kinematics::WorkspaceEnvelope &envelope);
    /// Stops a running program and disconnects from the cell (the points stay).
    void detach();
    [[nodiscard]] bool attached() const;

    [[nodiscard]] TeachEditor *editor() const { return m_editor; }
    [[nodiscard]] const teach::TeachDocument &document() const;
    [[nodiscard]] teach::ProgramRunner *runner() const { return m_runner; }
    [[nodiscard]] ProgramPanel *programPanel() const { return m_programs; }
    [[nodiscard]] PointTableModel *pointModel() const { return m_model; }
    /// The selected point's row, −1 if none.
    [[nodiscard]] int selectedPoint() const;
    void selectPoint(int row);
    /// The go-to preview and the status line as shown.
    [[nodiscard]] QString previewText() const;
    [[nodiscard]] QString statusText() const;

    /// Writes the document atomically to `path`: "" or the reason (also shown).
    QString saveTo(const QString &path);
    /// Reads `path` and replaces the document (one undoable edit): "" or the reasons (also shown).
    QString loadFrom(const QString &path);

public slots:
    /// The robot's measured tool pose [m, rad] (from the main window's telemetry): Record uses it.
    void setMeasured(const deltapick::kinematics::Pose &pose);
    void recordPoint();
    void deleteSelected();
    void goToSelected();

signals:
    /// A go-to move ended: reached, or why not.
    void goToFinished(bool reached, const QString &message);

private:
    void updateButtons();
    void updatePreview();
    void showStatus(const QString &text, bool error);
    void onCellState();
    void moveSelected(int delta);
    void saveWithDialog();
    void loadWithDialog();

    TeachEditor *m_editor;
    PointTableModel *m_model;
    ProgramPanel *m_programs = nullptr;
    QPointer<cell::CellController> m_cell;
    std::optional<kinematics::DeltaKinematics> m_kin;
    kinematics::WorkspaceEnvelope m_envelope;
    teach::CellProgramHost *m_host = nullptr;
    teach::ProgramRunner *m_runner = nullptr;
    std::optional<kinematics::Pose> m_measured;
    QString m_goToPoint; ///< the point a go-to move is heading for (empty: none under way)
    QString m_path;      ///< last file saved or loaded

    QTableView *m_table = nullptr;
    QPushButton *m_record = nullptr, *m_delete = nullptr, *m_up = nullptr, *m_down = nullptr, *m_goTo = nullptr;
    QPushButton *m_save = nullptr, *m_load = nullptr;
    QToolButton *m_undo = nullptr, *m_redo = nullptr;
    QDoubleSpinBox *m_speed = nullptr;
    QLabel *m_preview = nullptr;
    QLabel *m_status = nullptr;
};

} // namespace deltapick::ui
