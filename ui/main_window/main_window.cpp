#include "ui/main_window/main_window.h"

#include "ui/cell_view/camera_view.h"
#include "ui/cell_view/cell_control_bar.h"
#include "ui/cell_view/cell_page.h"
#include "ui/common/status_colors.h"
#include "ui/explorer/explorer_panel.h"
#include "ui/alarms/alarms_panel.h"
#include "ui/main_window/operator_pages.h"
#include "ui/plots/telemetry_plot_panel.h"
#include "ui/robot_model/robot_model.h"
#include "ui/robot_view/robot_view.h"
#include "ui/version.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QEventLoop>
#include <QImage>
#include <QImageWriter>
#include <QLabel>
#include <QLoggingCategory>
#include <QMenuBar>
#include <QMessageBox>
#include <QRegularExpression>
#include <QScrollArea>
#include <QSettings>
#include <QSplitter>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTabWidget>
#include <QTimer>
#include <QVBoxLayout>

#include <functional>

namespace deltapick::ui {

namespace {
Q_LOGGING_CATEGORY(lcMainWindow, "deltapick.ui.mainwindow", QtInfoMsg)

const QString kGeometryKey = QStringLiteral("mainWindow/geometry");

/// Runs the event loop until `done` holds (checked every 20 ms) or `timeoutMs` has passed; true if it
/// held. Sleeps between events: the device threads of the virtual rig need the CPU.
bool runEventsUntil(const std::function<bool()> &done, int timeoutMs)
{
    QEventLoop loop;
    QTimer poll;
    QTimer::singleShot(timeoutMs, &loop, &QEventLoop::quit);
    QObject::connect(&poll, &QTimer::timeout, &loop, [&] {
        if (done())
            loop.quit();
    });
    poll.start(20);
    if (!done())
        loop.exec();
    return done();
}
const QString kStateKey = QStringLiteral("mainWindow/state");
} // namespace

MainWindow::MainWindow(const StartupConfig &startup, QWidget *parent)
    : MainWindow(startup, Options{}, parent)
{
}

MainWindow::MainWindow(const StartupConfig &startup, Options options, QWidget *parent)
    : QMainWindow(parent)
    , m_startup(startup)
    , m_options(options)
{
    setObjectName(QStringLiteral("mainWindow"));
    setWindowIcon(QIcon(QStringLiteral(":/icons/deltapick.svg")));

    m_model = new RobotModel(m_startup.config.geometry, this);
    m_view = new RobotView(this);
    m_explorerPage = buildExplorerPage();

    CellPage::Options cellOptions;
    cellOptions.cell = m_options.cell;
    cellOptions.openWhenShown = m_options.openCell;
    if (!m_startup.refused && m_startup.config.devices == config::DeviceMode::Hardware) {
        headless::HardwareCellOptions hw;
        hw.config = m_startup.config;
        hw.configPath = m_startup.path;
        hw.databasePath = m_options.cell.databasePath;
        cellOptions.hardware = hw;
    }
    m_cellPage = new CellPage(cellOptions, this);

    m_operator = new OperatorPages(m_cellPage, this);

    m_pages = new QTabWidget(this);
    m_pages->setObjectName(QStringLiteral("pages"));
    m_pages->setDocumentMode(true);
    m_pages->addTab(m_cellPage, tr("Cell"));
    m_pages->addTab(m_operator->manualPage(), tr("Manual"));
    m_pages->addTab(m_operator->plots(), tr("Plots"));
    m_pages->addTab(m_operator->alarms(), tr("Alarms"));
    m_pages->addTab(m_explorerPage, tr("Kinematics explorer"));
    m_pages->setTabToolTip(1, tr("Jog the robot and teach points and programs (in manual operation)"));
    m_pages->setTabToolTip(2, tr("Joint position, set-point, following error and velocity command, live"));
    m_pages->setTabToolTip(3, tr("Alarms and events of the cell, with acknowledgement and history"));
    connect(m_operator, &OperatorPages::unacknowledgedAlarmsChanged, this, [this](int n) {
        const int index = m_pages->indexOf(m_operator->alarms());
        m_pages->setTabText(index, n > 0 ? tr("Alarms (%1)").arg(n) : tr("Alarms"));
    });
    connect(m_pages, &QTabWidget::currentChanged, this, &MainWindow::updateTitle);

    // The control bar sits outside the tabs: Stop and the e-stop are at hand on every page.
    m_controlBar = new CellControlBar(this);
    auto *central = new QWidget(this);
    auto *layout = new QVBoxLayout(central);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    layout->addWidget(m_pages, 1);
    layout->addWidget(m_controlBar);
    setCentralWidget(central);
    connectCell();
    updateTitle();

    buildMenus();

    // The configuration problem lives in a status-bar widget rather than a status message: messages
    // are wiped by every menu hover (status tips), a widget only steps aside while one is shown.
    m_configProblem = new QLabel(m_startup.summary(), this);
    m_configProblem->setObjectName(QStringLiteral("configProblemLabel"));
    m_configProblem->setToolTip(m_startup.errors.join(QLatin1Char('\n')));
    m_configProblem->setVisible(!m_startup.errors.isEmpty());
    const Severity severity = m_startup.refused ? Severity::Error : Severity::Warning;
    m_configProblem->setStyleSheet(QStringLiteral("QLabel { color: %1; }").arg(colors::severityText(severity).name()));
    statusBar()->addWidget(m_configProblem, 1);
    for (const QString &e : m_startup.errors)
        qCWarning(lcMainWindow).noquote() << (m_startup.refused ? "configuration refused:" : "configuration warning:") << e;

    m_configLabel = new QLabel(m_startup.sourceText(), this);
    m_configLabel->setObjectName(QStringLiteral("configSourceLabel"));
    if (!m_startup.path.isEmpty())
        m_configLabel->setToolTip(m_startup.path);
    statusBar()->addPermanentWidget(m_configLabel);

    connectModel();

    resize(1400, 860);
    if (m_options.rememberGeometry) {
        const QSettings settings;
        restoreGeometry(settings.value(kGeometryKey).toByteArray());
        restoreState(settings.value(kStateKey).toByteArray());
    }
}

MainWindow::~MainWindow() = default;

QWidget *MainWindow::buildExplorerPage()
{
    auto *splitter = new QSplitter(Qt::Horizontal, this);
    splitter->setObjectName(QStringLiteral("explorerPage"));
    m_explorer = new ExplorerPanel(m_model, splitter);
    auto *scroll = new QScrollArea(splitter);
    scroll->setWidget(m_explorer);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    scroll->setMinimumWidth(m_explorer->sizeHint().width() + 16);
    splitter->addWidget(m_view);
    splitter->addWidget(scroll);
    splitter->setStretchFactor(0, 1);
    splitter->setStretchFactor(1, 0);
    splitter->setCollapsible(0, false);
    return splitter;
}

void MainWindow::connectCell()
{
    connect(m_controlBar, &CellControlBar::startRequested, m_cellPage, &CellPage::start);
    connect(m_controlBar, &CellControlBar::pauseRequested, m_cellPage, &CellPage::pause);
    connect(m_controlBar, &CellControlBar::resumeRequested, m_cellPage, &CellPage::resume);
    connect(m_controlBar, &CellControlBar::stopRequested, m_cellPage, &CellPage::stop);
    connect(m_controlBar, &CellControlBar::recoverRequested, m_cellPage, &CellPage::recover);
    connect(m_controlBar, &CellControlBar::emergencyStopRequested, m_cellPage, &CellPage::emergencyStop);
    connect(m_cellPage, &CellPage::cellStateChanged, m_controlBar, &CellControlBar::setCellState);
    connect(m_cellPage, &CellPage::cellUnavailable, m_controlBar, &CellControlBar::setUnavailable);
}

std::optional<MainWindow::Page> MainWindow::pageFromName(const QString &name)
{
    if (name == QLatin1String("cell"))
        return Page::Cell;
    if (name == QLatin1String("manual"))
        return Page::Manual;
    if (name == QLatin1String("plots"))
        return Page::Plots;
    if (name == QLatin1String("alarms"))
        return Page::Alarms;
    if (name == QLatin1String("explorer"))
        return Page::Explorer;
    return std::nullopt;
}

QWidget *MainWindow::pageWidget(Page page) const
{
    switch (page) {
    case Page::Cell: return m_cellPage;
    case Page::Manual: return m_operator->manualPage();
    case Page::Plots: return m_operator->plots();
    case Page::Alarms: return m_operator->alarms();
    case Page::Explorer: return m_explorerPage;
    }
    return m_cellPage;
}

MainWindow::Page MainWindow::currentPage() const
{
    for (Page p : {Page::Cell, Page::Manual, Page::Plots, Page::Alarms, Page::Explorer})
        if (m_pages->currentWidget() == pageWidget(p))
            return p;
    return Page::Cell;
}

void MainWindow::showPage(Page page) { m_pages->setCurrentWidget(pageWidget(page)); }

void MainWindow::updateTitle()
{
    // The platform adds " — DeltaPick" (the application display name).
    const int index = m_pages->currentIndex();
    QString title = m_pages->tabText(index);
    title.remove(QRegularExpression(QStringLiteral(" \\(\\d+\\)$")));
    setWindowTitle(title);
}

void MainWindow::buildMenus()
{
    QMenu *file = menuBar()->addMenu(tr("&File"));
    QAction *settingsAction = file->addAction(tr("&Settings…"), this, [this] { openSettings(); });
    settingsAction->setShortcut(QKeySequence::Preferences);
    settingsAction->setObjectName(QStringLiteral("settingsAction"));
    QAction *calibrationAction = file->addAction(tr("&Calibration…"), this, [this] { openCalibration(); });
    calibrationAction->setObjectName(QStringLiteral("calibrationAction"));
    file->addSeparator();
    QAction *quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);
    quit->setObjectName(QStringLiteral("quitAction"));

    QMenu *view = menuBar()->addMenu(tr("&View"));
    QAction *cellPageAction = view->addAction(tr("&Cell"), this, [this] { showPage(Page::Cell); });
    cellPageAction->setShortcut(Qt::CTRL | Qt::Key_1);
    QAction *manualPageAction = view->addAction(tr("&Manual (jog and teach)"), this, [this] { showPage(Page::Manual); });
    manualPageAction->setShortcut(Qt::CTRL | Qt::Key_2);
    QAction *plotsPageAction = view->addAction(tr("&Plots"), this, [this] { showPage(Page::Plots); });
    plotsPageAction->setShortcut(Qt::CTRL | Qt::Key_3);
    QAction *alarmsPageAction = view->addAction(tr("&Alarms"), this, [this] { showPage(Page::Alarms); });
    alarmsPageAction->setShortcut(Qt::CTRL | Qt::Key_4);
    QAction *explorerPageAction = view->addAction(tr("&Kinematics explorer"), this, [this] { showPage(Page::Explorer); });
    explorerPageAction->setShortcut(Qt::CTRL | Qt::Key_5);
    view->addSeparator();
    QAction *home = view->addAction(tr("&Home pose"), this, [this] {
        showPage(Page::Explorer);
        m_explorer->setTarget(m_model->kinematics()->homePose());
    });
    home->setShortcut(Qt::CTRL | Qt::Key_H);
    view->addSeparator();
    buildLanguageMenu(view->addMenu(tr("&Language")));

    QMenu *cellMenu = menuBar()->addMenu(tr("C&ell"));
    cellMenu->addAction(tr("&Start"), m_cellPage, &CellPage::start);
    cellMenu->addAction(tr("&Pause"), m_cellPage, &CellPage::pause);
    cellMenu->addAction(tr("&Resume"), m_cellPage, &CellPage::resume);
    cellMenu->addAction(tr("S&top"), m_cellPage, &CellPage::stop);
    cellMenu->addAction(tr("Re&cover"), m_cellPage, &CellPage::recover);
    cellMenu->addSeparator();
    cellMenu->addAction(m_controlBar->emergencyStopAction()); // Esc, F12

    QMenu *help = menuBar()->addMenu(tr("&Help"));
    QAction *about = help->addAction(tr("&About DeltaPick"), this,
                                     [this] { QMessageBox::about(this, tr("About DeltaPick"), aboutText()); });
    about->setObjectName(QStringLiteral("aboutAction"));
    help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
}

void MainWindow::connectModel()
{
    connect(m_model, &RobotModel::kinematicsChanged, this, [this] {
        m_view->setKinematics(m_model->kinematics(), m_model->envelope(), m_model->testCube(), m_model->bounds());
    });
    connect(m_model, &RobotModel::targetChanged, this, &MainWindow::pushPoseToView);
    m_view->setKinematics(m_model->kinematics(), m_model->envelope(), m_model->testCube(), m_model->bounds());
    pushPoseToView();
}

void MainWindow::pushPoseToView()
{
    RobotPoseState s;
    s.pose = m_model->target();
    s.joints = m_model->ik().joints;
    s.ok = m_model->ik().ok();
    s.message = m_model->assessment().text;
    s.severity = m_model->assessment().severity;
    s.faultArm = m_model->assessment().arm;
    m_view->setPoseState(s);
}

QString MainWindow::configStatusText() const
{
    return m_configProblem->isVisibleTo(this) ? m_configProblem->text() : QString();
}

QString MainWindow::aboutText() const
{
    return tr("<h3>DeltaPick %1</h3>"
              "<p>Operator application for camera-guided 4-DOF delta picking robots.</p>"
              "<p>The Cell page shows the live cell (on the simulated virtual rig while no hardware is "
              "configured): camera, devices, robot, conveyor and production. The Kinematics explorer page "
              "sets a target pose and shows the joint angles, the mechanism and the workspace computed "
              "live.</p>"
              "<p>Built with Qt %2 (running on Qt %3).</p>")
        .arg(QString::fromLatin1(kVersion), QString::fromLatin1(QT_VERSION_STR), QString::fromLatin1(qVersion()));
}

QString MainWindow::saveScreenshot(const QString &path, const QSize &size)
{
    setAttribute(Qt::WA_DontShowOnScreen, true);
    resize(size);
    show();
    QCoreApplication::processEvents();
    const QImage image = grab().toImage();
    if (image.isNull())
        return tr("the window could not be rendered");
    QImageWriter writer(path, "png");
    if (!writer.write(image))
        return tr("cannot write %1: %2").arg(path, writer.errorString());
    qCInfo(lcMainWindow).noquote() << "screenshot written to" << path;
    return {};
}

QString MainWindow::saveCellScreenshot(const QString &path, double runSeconds, const QSize &size)
{
    showPage(Page::Cell);
    setAttribute(Qt::WA_DontShowOnScreen, true);
    resize(size);
    show();
    QCoreApplication::processEvents();
    if (!m_cellPage->openCell())
        return tr("the virtual cell could not be opened: %1").arg(m_cellPage->openError());
    m_cellPage->start();
    if (!runEventsUntil([this] { return m_cellPage->cellState() == cell::CellState::Running; }, 30000)) {
        const QString why = m_controlBar->stateText();
        m_cellPage->closeCell();
        return tr("the cell did not reach running within 30 s (%1)").arg(why);
    }
    runEventsUntil([] { return false; }, int(runSeconds * 1e3));
    const QString error = saveScreenshot(path, size);
    m_cellPage->closeCell();
    return error;
}

void MainWindow::showEvent(QShowEvent *event)
{
    QMainWindow::showEvent(event);
    const bool allowed = m_options.startupDialogs && !QStandardPaths::isTestModeEnabled()
                      && !testAttribute(Qt::WA_DontShowOnScreen);
    if (m_startup.refused && !m_dialogShown && allowed) {
        m_dialogShown = true;
        // After the window is on screen, so the dialog has a parent to centre on.
        QTimer::singleShot(0, this, &MainWindow::showConfigDialog);
    }
}

void MainWindow::showConfigDialog()
{
    const QString where = m_startup.path.isEmpty() ? tr("The configuration") : m_startup.path;
    QMessageBox box(QMessageBox::Critical, tr("Configuration ignored"),
                    tr("%1 could not be used. DeltaPick runs with the documented defaults until it is fixed.")
                        .arg(where),
                    QMessageBox::Ok, this);
    box.setInformativeText(m_startup.errors.join(QLatin1Char('\n')));
    box.exec();
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    saveSettings();
    m_cellPage->closeCell();
    QMainWindow::closeEvent(event);
}

void MainWindow::saveSettings() const
{
    if (!m_options.rememberGeometry)
        return;
    QSettings settings;
    settings.setValue(kGeometryKey, saveGeometry());
    settings.setValue(kStateKey, saveState());
}

} // namespace deltapick::ui
