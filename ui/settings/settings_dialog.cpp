#include "ui/settings/settings_dialog.h"

#include "ui/common/status_colors.h"
#include "ui/settings/field_errors.h"
#include "ui/settings/form_page.h"
#include "ui/settings/hsv_tuning_widget.h"
#include "ui/settings/settings_pages.h"

#include <QDialogButtonBox>
#include <QFileInfo>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QTabWidget>
#include <QVBoxLayout>

namespace deltapick::ui {

SettingsDialog::SettingsDialog(const config::AppConfig &config, QString configPath,
                               std::shared_ptr<vision::DetectorSettings> detector, QWidget *parent)
    : QDialog(parent)
    , m_path(std::move(configPath))
    , m_original(config)
    , m_edited(config)
    , m_detector(std::move(detector))
{
    setWindowTitle(tr("Settings"));
    auto *layout = new QVBoxLayout(this);
    m_tabs = new QTabWidget(this);
    layout->addWidget(m_tabs, 1);
    m_general = new QLabel(this);
    m_general->setWordWrap(true);
    m_general->setStyleSheet(QStringLiteral("color: %1;").arg(colors::severity(Severity::Error).name()));
    m_general->setVisible(false);
    layout->addWidget(m_general);
    m_errors = std::make_unique<FieldErrors>(m_general);

    m_busPage = addPage(tr("Drive bus"));
    SettingsPages::addDriveBuses(*m_busPage, config.buses, SettingsPages::portSuggestions(drivebus::listSerialPorts()));
    SettingsPages::addGeometry(*addPage(tr("Geometry")));
    SettingsPages::addDriveTrain(*addPage(tr("Drive train")));
    SettingsPages::addGains(*addPage(tr("Gains")));
    SettingsPages::addCamera(*addPage(tr("Camera")));

    const QString paramsPath = config::resolveDetectorParamsPath(m_path, config.detectorParamsFile);
    if (!m_detector) {
        m_detector = std::make_shared<vision::DetectorSettings>();
        if (QFileInfo::exists(paramsPath)) {
            if (const QStringList problems = m_detector->load(paramsPath); !problems.isEmpty())
                m_notice = tr("Colour classes not loaded from %1: %2").arg(paramsPath, problems.join(QLatin1String("; ")));
        }
    }
    m_tuning = new HsvTuningWidget(m_detector, paramsPath, this);
    m_tabs->addTab(m_tuning, tr("Colour classes"));

    m_buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Apply | QDialogButtonBox::Cancel, this);
    layout->addWidget(m_buttons);
    connect(m_buttons, &QDialogButtonBox::accepted, this, &SettingsDialog::accept);
    connect(m_buttons, &QDialogButtonBox::rejected, this, &SettingsDialog::reject);
    connect(applyButton(), &QPushButton::clicked, this, &SettingsDialog::apply);

    for (FormPage *page : std::as_const(m_pages)) {
        page->load(config);
        connect(page, &FormPage::edited, this, &SettingsDialog::revalidate);
    }
    revalidate();
}

SettingsDialog::~SettingsDialog() = default;

FormPage *SettingsDialog::addPage(const QString &title)
{
    auto *page = new FormPage(*m_errors);
    auto *scroll = new QScrollArea(m_tabs);
    scroll->setWidgetResizable(true);
    scroll->setWidget(page);
    m_tabs->addTab(scroll, title);
    m_pages.append(page);
    return page;
}

void SettingsDialog::revalidate()
{
    m_errors->clear();
    config::AppConfig edited = m_original;
    for (FormPage *page : std::as_const(m_pages))
        page->apply(edited);
    const bool parsed = !m_errors->hasErrors();
    const config::ConfigLoadResult checked = config::configFromJson(config::configToJson(edited));
    for (const QString &message : checked.errors)
        m_errors->reportMessage(message);
    m_valid = parsed && checked.ok;
    if (m_valid) {
        m_edited = checked.config;
        m_tuning->setParamsPath(config::resolveDetectorParamsPath(m_path, m_edited.detectorParamsFile));
    }
    if (!m_notice.isEmpty())
        m_errors->report(QString(), m_notice);
    m_errors->show();
    okButton()->setEnabled(m_valid);
    applyButton()->setEnabled(m_valid);
}

bool SettingsDialog::apply()
{
    revalidate();
    if (!m_valid)
        return false;
    const QString why = config::saveConfigFile(m_path, m_edited);
    if (!why.isEmpty()) {
        m_general->setText(tr("Not saved: %1").arg(why));
        m_general->setVisible(true);
        return false;
    }
    m_original = m_edited;
    emit configSaved(m_edited);
    return true;
}

void SettingsDialog::accept()
{
    if (apply())
        QDialog::accept();
}

void SettingsDialog::setFrame(const QImage &frame)
{
    m_tuning->setFrame(frame);
}

void SettingsDialog::refreshPorts(const QVector<drivebus::SerialPortCandidate> &ports)
{
    const QStringList suggestions = SettingsPages::portSuggestions(ports);
    for (qsizetype b = 0; b < m_original.buses.size(); ++b)
        m_busPage->setSuggestions(SettingsPages::portKey(b), suggestions);
}

QString SettingsDialog::fieldError(const QString &key) const
{
    return m_errors->message(key);
}

QString SettingsDialog::fieldWarning(const QString &key) const
{
    for (const FormPage *page : m_pages) {
        if (page->editor(key))
            return page->advisory(key);
    }
    return {};
}

QWidget *SettingsDialog::fieldEditor(const QString &key) const
{
    for (const FormPage *page : m_pages) {
        if (QWidget *w = page->editor(key))
            return w;
    }
    return nullptr;
}

QString SettingsDialog::generalError() const
{
    return m_general->isHidden() ? QString() : m_general->text();
}

QPushButton *SettingsDialog::okButton() const
{
    return m_buttons->button(QDialogButtonBox::Ok);
}

QPushButton *SettingsDialog::applyButton() const
{
    return m_buttons->button(QDialogButtonBox::Apply);
}

} // namespace deltapick::ui
