#pragma once
/// DeltaPick's main window: the robot view in the centre, the kinematics explorer in a dock, a status
/// bar that reports configuration problems, Help → About. Window geometry and dock layout are kept in
/// QSettings between runs.

#include "ui/main_window/startup_config.h"

#include <QMainWindow>

class QLabel;

namespace deltapick::ui {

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
    };

    explicit MainWindow(const StartupConfig &startup, QWidget *parent = nullptr);
    MainWindow(const StartupConfig &startup, Options options, QWidget *parent = nullptr);
    ~MainWindow() override;

    [[nodiscard]] RobotModel *robotModel() const { return m_model; }
    [[nodiscard]] RobotView *robotView() const { return m_view; }
    [[nodiscard]] ExplorerPanel *explorer() const { return m_explorer; }
    [[nodiscard]] const StartupConfig &startupConfig() const { return m_startup; }
    /// The configuration problem shown in the status bar; empty when there is none.
    [[nodiscard]] QString configStatusText() const;

    /// The text of Help → About (name, version, Qt version, licence hint).
    [[nodiscard]] QString aboutText() const;
    /// Renders the window at `size` [px] into `path` (PNG) without showing it on screen; returns an
    /// empty string on success, else the reason.
    [[nodiscard]] QString saveScreenshot(const QString &path, const QSize &size = {1400, 860});

protected:
    void showEvent(QShowEvent *event) override;
    void closeEvent(QCloseEvent *event) override;

private:
    void buildMenus();
    void connectModel();
    void pushPoseToView();
    void showConfigDialog();
    void saveSettings() const;

    StartupConfig m_startup;
    Options m_options;
    RobotModel *m_model = nullptr;
    RobotView *m_view = nullptr;
    ExplorerPanel *m_explorer = nullptr;
    QLabel *m_configProblem = nullptr; ///< the configuration error or warning, if any
    QLabel *m_configLabel = nullptr;   ///< where the configuration came from
    bool m_dialogShown = false;
};

} // namespace deltapick::ui
