#pragma once
/// The program editor of the teach panel: the list of programs, the steps of the selected one (add,
/// remove, reorder steps of the four kinds; edit their values) and Run / Step / Stop through a
/// ProgramRunner, with the step under way highlighted.

#include "core/teach/program_runner.h"
#include "ui/teach/step_table_model.h"
#include "ui/teach/teach_editor.h"

#include <QWidget>

class QComboBox;
class QLabel;
class QListWidget;
class QPushButton;
class QTableView;

namespace deltapick::ui {

class ProgramPanel : public QWidget
{
    Q_OBJECT

public:
    explicit ProgramPanel(TeachEditor *editor, QWidget *parent = nullptr);

    /// The runner Run / Step / Stop drive (nullptr: none, the buttons are disabled). Not owned.
    void setRunner(teach::ProgramRunner *runner);
    /// Whether the robot accepts programs now (the cell in manual operation), and why not.
    void setRunAllowed(bool allowed, const QString &why);

    /// The program shown (index into the document's programs, −1: none).
    [[nodiscard]] int selectedProgram() const;
    void selectProgram(int index);
    [[nodiscard]] int selectedStep() const;
    [[nodiscard]] StepTableModel *stepModel() const { return m_steps; }
    [[nodiscard]] QString statusText() const;

public slots:
    void runSelected();
    void stepSelected();
    void stopProgram();

private:
    void rebuildList();
    void updateButtons();
    void addStep();
    void showStatus(const QString &text, bool error);

    TeachEditor *m_editor;
    teach::ProgramRunner *m_runner = nullptr; ///< owned by the teach panel, cleared before it goes
    StepTableModel *m_steps;
    bool m_runAllowed = false;
    QString m_notAllowedWhy;
    bool m_rebuilding = false;

    QListWidget *m_list = nullptr;
    QTableView *m_table = nullptr;
    QComboBox *m_kind = nullptr;
    QPushButton *m_newProgram = nullptr, *m_deleteProgram = nullptr;
    QPushButton *m_add = nullptr, *m_remove = nullptr, *m_up = nullptr, *m_down = nullptr;
    QPushButton *m_run = nullptr, *m_step = nullptr, *m_stop = nullptr;
    QLabel *m_status = nullptr;
};

} // namespace deltapick::ui
