// The main window's dialogs: settings, calibration wizard and the language menu.
#include "ui/main_window/main_window.h"

#include "ui/calibration/calibration_wizard.h"
#include "ui/cell_view/calibration_preparation.h"
#include "ui/cell_view/camera_view.h"
#include "ui/cell_view/cell_page.h"
#include "ui/i18n/language.h"
#include "ui/settings/settings_dialog.h"

#include "core/config/app_config.h"
#include "core/rig/camera/cell_layout.h"

#include <QActionGroup>
#include <QElapsedTimer>
#include <QMenu>
#include <QMessageBox>
#include <QStatusBar>

namespace deltapick::ui {

QDialog *MainWindow::openSettings(bool exec)
{
    const QString path = m_startup.path.isEmpty() ? config::defaultConfigPath() : m_startup.path;
    std::shared_ptr<vision::DetectorSettings> detector;
    if (auto *vc = m_cellPage->assembly())
        detector = vc->detectorSettings();
    auto *dialog = new SettingsDialog(m_startup.config, path, detector, this);
    dialog->setObjectName(QStringLiteral("settingsDialog"));
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    // Live colour tuning on the open cell's camera: the frame on screen at once, then the vision
    // thread's frames, at most 5 a second (the preview runs the detector on each).
    if (const QImage shown = m_cellPage->cameraView()->image(); !shown.isNull())
        dialog->setFrame(shown);
    if (auto *vc = m_cellPage->assembly(); vc && vc->vision()) {
        auto last = std::make_shared<QElapsedTimer>();
        connect(vc->vision(), &vision::VisionWorker::resultReady, dialog,
                [dialog, last](const std::shared_ptr<const vision::VisionResult> &result) {
                    if (!result || result->image.empty() || result->image.type() != CV_8UC3 || (last->isValid() && last->elapsed() < 200))
                        return;
                    last->start();
                    const cv::Mat &m = result->image;
                    dialog->setFrame(QImage(m.data, m.cols, m.rows, int(m.step), QImage::Format_BGR888).copy());
                },
                Qt::QueuedConnection);
    }
    connect(dialog, &SettingsDialog::configSaved, this, [this, path](const config::AppConfig &saved) {
        m_startup.config = saved;
        m_startup.path = path;
        if (saved.devices == config::DeviceMode::Hardware || m_startup.config.devices == config::DeviceMode::Hardware)
            statusBar()->showMessage(tr("Settings saved to %1. Devices, drives, geometry and gains take effect when "
                                        "DeltaPick is restarted; colour changes apply to the open cell's camera at once.")
                                         .arg(path),
                                     10000);
        else
            statusBar()->showMessage(tr("Settings saved to %1. The virtual cell runs on its own simulated hardware and does "
                                        "not use them; colour changes made here apply to the open cell's camera at once.")
                                         .arg(path),
                                     10000);
    });
    if (exec)
        dialog->exec();
    else
        dialog->show();
    return dialog;
}

QDialog *MainWindow::openCalibration(bool exec)
{
    if (m_cellPage->assembly() && !m_cellPage->assembly()->isSimulated()) {
        // The wizard commissions the virtual rig's rendered camera; it cannot yet take views from a
        // real one. Say so rather than calibrate the wrong camera.
        auto *box = new QMessageBox(QMessageBox::Information, tr("Calibration"),
                                    tr("The calibration wizard works on the virtual rig's camera only. This cell runs on "
                                       "hardware; its calibration store is %1 (steps and acceptance limits: docs/vision.md).")
                                        .arg(headless::hardwareCalibrationDirectory(m_startup.config)),
                                    QMessageBox::Ok, this);
        box->setObjectName(QStringLiteral("calibrationUnavailable"));
        box->setAttribute(Qt::WA_DeleteOnClose);
        if (exec)
            box->exec();
        else
            box->show();
        return box;
    }
    headless::VirtualCellOptions options = m_options.cell;
    rig::RigCameraSettings camera = rig::defaultRigCamera();
    camera.seed = options.seed;
    auto *wizard = new CalibrationWizard(rig::virtualCellLayout(), camera, calibrationDirectoryFor(options), this);
    wizard->setObjectName(QStringLiteral("calibrationWizard"));
    wizard->setAttribute(Qt::WA_DeleteOnClose);
    connect(wizard, &CalibrationWizard::calibrationSaved, this, [this](const QString &directory) {
        // The cell reads its calibration when it opens: reopen it now if it is idle.
        const auto state = m_cellPage->cellState();
        if (m_cellPage->isOpen() && state && *state == cell::CellState::Stopped) {
            m_cellPage->closeCell();
            m_cellPage->beginOpen();
            statusBar()->showMessage(tr("Calibration saved to %1; the cell is reopened with it.").arg(directory), 10000);
        } else {
            statusBar()->showMessage(tr("Calibration saved to %1; it is used when the cell is next opened (stop it and "
                                        "restart DeltaPick).")
                                         .arg(directory),
                                     10000);
        }
    });
    if (exec)
        wizard->exec();
    else
        wizard->show();
    return wizard;
}

void MainWindow::buildLanguageMenu(QMenu *menu)
{
    menu->setObjectName(QStringLiteral("languageMenu"));
    auto *group = new QActionGroup(menu);
    const QString stored = Language::stored();
    auto add = [&](const QString &code, const QString &label) {
        QAction *a = menu->addAction(label);
        a->setCheckable(true);
        a->setChecked(code == stored);
        a->setData(code);
        group->addAction(a);
        connect(a, &QAction::triggered, this, [this, code] {
            Language::store(code);
            QMessageBox::information(this, tr("Language"),
                                     tr("The language changes when DeltaPick is started again."));
        });
    };
    add(QStringLiteral("system"), tr("Follow the system"));
    for (const QString &code : Language::available())
        add(code, Language::nativeName(code));
}

} // namespace deltapick::ui
