#pragma once
/// DeltaPick's main window, pages in tabs: "Cell", the live cell at a glance (cell_view/cell_page.h, the
/// page it opens on); "Manual", jog and teach (main_window/operator_pages.h); "Plots", the control loop's
/// telemetry; "Alarms", from the production database; and "Kinematics explorer", the robot view with the
/// explorer panel beside it. File → Settings… and Calibration… open their dialogs, View → Language
/// chooses English or Persian (on the next start).
/// Under both, always visible, the cell control bar: Start / Pause / Resume / Stop / Recover, the cell
/// state and the E-STOP button, also on the keys Esc and F12. A status bar reports configuration
/// problems; Help → About. Window geometry is kept in QSettings between runs.

#include "ui/main_window/startup_config.h"

#include "core/headless/virtual_cell.h"

#include <QMainWindow>

#include <optional>

class QDialog;
class QLabel;
class QMenu;
class QSplitter;
class QTabWidget;

namespace deltapick::ui {

class CellControlBar;
class CellPage;
class OperatorPages;
class ExplorerPanel;
class RobotModel;
class RobotView;

class MainWindow : public QMainWindow
{
    Q_OBJECT

public:
    struct Options
    {
        /// Show the critical "configuration ignored" dialog once at startup. Never in Qt's test mode
        /// (QStandardPaths::isTestModeEnabled()), whatever this says.
        bool startupDialogs = true;
        /// Restore and save the window geometry (off for reproducible screenshots).
        bool rememberGeometry = true;
        /// Open the virtual cell the first time the Cell page is shown (off: only through
        /// cellPage()->openCell()).
        bool openCell = true;
        /// The virtual cell the Cell page runs while no hardware is configured.
        headless::VirtualCellOptions cell;
    };

    enum class Page { Cell, Manual, Plots, Alarms, Explorer };
    /// The page for a --page value ("cell", "manual", "plots", "alarms", "explorer").
    [[nodiscard]] static std::optional<Page> pageFromName(const QString &name);

    explicit MainWindow(const StartupConfig &startup, QWidget *parent = nullptr);
    MainWindow(const StartupConfig &startup, Options options, QWidget *parent = nullptr);
    ~MainWindow() override;

    [[nodiscard]] RobotModel *robotModel() const { return m_model; }
    [[nodiscard]] RobotView *robotView() const { return m_view; }
    [[nodiscard]] ExplorerPanel *explorer() const { return m_explorer; }
    [[nodiscard]] CellPage *cellPage() const { return m_cellPage; }
    [[nodiscard]] CellControlBar *controlBar() const { return m_controlBar; }
    [[nodiscard]] OperatorPages *operatorPages() const { return m_operator; }
    /// Opens the settings dialog on the configuration the window started with (modal; `exec` false:
    /// returned open, for tests). Returns the dialog.
    QDialog *openSettings(bool exec = true);
    /// Opens the calibration wizard for the virtual cell's camera (modal unless `exec` is false).
    QDialog *openCalibration(bool exec = true);
    [[nodiscard]] Page currentPage() const;
    void showPage(Page page);
    [[nodiscard]] const StartupConfig &startupConfig() const { return m_startup; }
    /// The configuration problem shown in the status bar; empty when there is none.
    [[nodiscard]] QString configStatusText() const;

    /// The text of Help → About (name, version, Qt version, licence hint).
    [[nodiscard]] QString aboutText() const;
    /// Renders the window at `size` [px] into `path` (PNG) without showing it on screen; returns an
    /// empty string on success, else the reason.
    [[nodiscard]] QString saveScreenshot(const QString &path, const QSize &size = {1400, 860});
    /// Renders the Cell page on the running virtual cell: opens it, presses Start, waits until the
    /// cell is running and then `runSeconds` [s] more (parts on the belt, picks), renders like
    /// saveScreenshot() and closes the cell. Empty on success, else the reason (the cell could not be
    /// opened or did not reach running within 30 s).
    [[nodiscard]] QString saveCellScreenshot(const QString &path, double runSeconds = 10.0, const QSize &size = {1400, 860});

protected:
    void showEvent(QShowEvent *event) override;
    void closeEvent(QCloseEvent *event) override;

private:
    [[nodiscard]] QWidget *buildExplorerPage();
    void buildMenus();
    void buildLanguageMenu(QMenu *menu);
    [[nodiscard]] QWidget *pageWidget(Page page) const;
    void connectCell();
    void updateTitle();
    void connectModel();
    void pushPoseToView();
    void showConfigDialog();
    void saveSettings() const;

    StartupConfig m_startup;
    Options m_options;
    RobotModel *m_model = nullptr;
    RobotView *m_view = nullptr;
    ExplorerPanel *m_explorer = nullptr;
    QTabWidget *m_pages = nullptr;
    CellPage *m_cellPage = nullptr;
    QWidget *m_explorerPage = nullptr;
    OperatorPages *m_operator = nullptr;
    CellControlBar *m_controlBar = nullptr;
    QLabel *m_configProblem = nullptr; ///< the configuration error or warning, if any
    QLabel *m_configLabel = nullptr;   ///< where the configuration came from
    bool m_dialogShown = false;
};

} // namespace deltapick::ui
