#include "ui/main_window/main_window.h"

#include "ui/common/status_colors.h"
#include "ui/explorer/explorer_panel.h"
#include "ui/robot_model/robot_model.h"
#include "ui/robot_view/robot_view.h"
#include "ui/version.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QImage>
#include <QImageWriter>
#include <QLabel>
#include <QLoggingCategory>
#include <QMenuBar>
#include <QMessageBox>
#include <QScrollArea>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTimer>

namespace deltapick::ui {

namespace {
Q_LOGGING_CATEGORY(lcMainWindow, "deltapick.ui.mainwindow", QtInfoMsg)

const QString kGeometryKey = QStringLiteral("mainWindow/geometry");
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
    setWindowTitle(tr("Kinematics explorer")); // the platform adds " — DeltaPick" (application display name)
    setWindowIcon(QIcon(QStringLiteral(":/icons/deltapick.svg")));

    m_model = new RobotModel(m_startup.config.geometry, this);
    m_view = new RobotView(this);
    setCentralWidget(m_view);

    auto *dock = new QDockWidget(tr("Kinematics explorer"), this);
    dock->setObjectName(QStringLiteral("explorerDock"));
    dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable | QDockWidget::DockWidgetClosable);
    m_explorer = new ExplorerPanel(m_model, dock);
    auto *scroll = new QScrollArea(dock);
    scroll->setWidget(m_explorer);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    scroll->setMinimumWidth(m_explorer->sizeHint().width() + 16);
    dock->setWidget(scroll);
    addDockWidget(Qt::RightDockWidgetArea, dock);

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

void MainWindow::buildMenus()
{
    QMenu *file = menuBar()->addMenu(tr("&File"));
    QAction *quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);
    quit->setObjectName(QStringLiteral("quitAction"));

    QMenu *view = menuBar()->addMenu(tr("&View"));
    if (auto *dock = findChild<QDockWidget *>(QStringLiteral("explorerDock")))
        view->addAction(dock->toggleViewAction());
    QAction *home = view->addAction(tr("&Home pose"), this, [this] { m_explorer->setTarget(m_model->kinematics()->homePose()); });
    home->setShortcut(Qt::CTRL | Qt::Key_H);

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
              "<p>This window is the kinematics explorer: set a target pose and see the joint angles, "
              "the mechanism and the workspace computed live.</p>"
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
