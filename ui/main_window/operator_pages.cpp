#include "ui/main_window/operator_pages.h"

#include "ui/alarms/alarms_panel.h"
#include "ui/cell_view/cell_page.h"
#include "ui/jog/jog_panel.h"
#include "ui/plots/telemetry_plot_panel.h"
#include "ui/teach/teach_panel.h"

#include "core/cell/cell_controller.h"
#include "core/headless/virtual_cell.h"
#include "core/kinematics/workspace.h"

#include <QScrollArea>
#include <QSplitter>

namespace deltapick::ui {

OperatorPages::OperatorPages(CellPage *cellPage, QWidget *pageParent) : QObject(pageParent), m_cellPage(cellPage)
{
    auto *splitter = new QSplitter(Qt::Horizontal, pageParent);
    splitter->setObjectName(QStringLiteral("manualPage"));
    m_jog = new JogPanel(splitter);
    auto *jogScroll = new QScrollArea(splitter);
    jogScroll->setWidget(m_jog);
    jogScroll->setWidgetResizable(true);
    jogScroll->setFrameShape(QFrame::NoFrame);
    m_teach = new TeachPanel(splitter);
    // Both in scroll areas: the window must still fit a 1280 × 800 shop-floor screen.
    auto *teachScroll = new QScrollArea(splitter);
    teachScroll->setWidget(m_teach);
    teachScroll->setWidgetResizable(true);
    teachScroll->setFrameShape(QFrame::NoFrame);
    splitter->addWidget(jogScroll);
    splitter->addWidget(teachScroll);
    splitter->setSizes({m_jog->sizeHint().width() + 24, 900});
    splitter->setStretchFactor(0, 2);
    splitter->setStretchFactor(1, 3);
    m_manualPage = splitter;

    m_plots = new TelemetryPlotPanel(pageParent);
    m_plots->setObjectName(QStringLiteral("plotsPage"));
    m_alarms = new AlarmsPanel(pageParent);
    m_alarms->setObjectName(QStringLiteral("alarmsPage"));
    connect(m_alarms, &AlarmsPanel::unacknowledgedChanged, this, &OperatorPages::unacknowledgedAlarmsChanged);

    connect(cellPage, &CellPage::cellOpened, this, &OperatorPages::attach);
    connect(cellPage, &CellPage::cellClosing, this, [this] { detach(tr("the cell is closed")); });
    connect(cellPage, &CellPage::cellUnavailable, this, [this](const QString &why) {
        if (!m_cellPage->isOpen())
            detach(why);
    });
    connect(cellPage, &CellPage::robotMeasured, m_jog, &JogPanel::setMeasured);
    connect(cellPage, &CellPage::robotMeasured, m_teach,
            [this](const kinematics::Pose &pose, const kinematics::JointVector &) { m_teach->setMeasured(pose); });
    if (cellPage->assembly())
        attach(cellPage->assembly());
}

void OperatorPages::attach(headless::CellAssembly *cell)
{
    if (!cell || !cell->cell())
        return;
    const kinematics::DeltaKinematics kin(cell->motionConfig().geometry);
    // The envelope with the default spec: the one the motion controller and the planner use.
    const kinematics::WorkspaceEnvelope envelope = kinematics::WorkspaceEnvelope::compute(kin);
    m_jog->attach(cell->cell(), kin, cell->motionConfig().limiterConfig(), envelope);
    m_teach->attach(cell->cell(), kin, envelope);
    m_plots->setSource(cell->motion() ? cell->motion()->telemetry() : nullptr);
    m_alarms->setDatabase(cell->database(), cell->runId());
    connect(cell->cell(), &cell::CellController::alarm, m_alarms, &AlarmsPanel::addAlarm, Qt::UniqueConnection);
}

void OperatorPages::detach(const QString &why)
{
    m_jog->detach(why);
    m_teach->detach();
    m_plots->setSource(nullptr);
    m_alarms->setDatabase(nullptr, 0);
}

} // namespace deltapick::ui
