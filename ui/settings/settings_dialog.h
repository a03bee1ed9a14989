#pragma once
/// The settings dialog: drive buses, mechanism, drive train, controller gains, camera and the colour
/// classes (live HSV tuning). Every field is validated as it is edited by the configuration's own
/// validators (the edited configuration is round-tripped through config::configFromJson()), and the
/// problem is shown in red right under the field; OK and Apply stay disabled while anything is
/// invalid. OK / Apply save atomically with config::saveConfigFile(); a failure is shown and the
/// dialog stays open.

#include "core/config/app_config.h"
#include "core/drivebus/serial_ports.h"
#include "core/vision/detector_settings.h"

#include <QDialog>
#include <QString>

#include <memory>

class QDialogButtonBox;
class QLabel;
class QPushButton;
class QTabWidget;

namespace deltapick::ui {

class FieldErrors;
class FormPage;
class HsvTuningWidget;

class SettingsDialog : public QDialog
{
    Q_OBJECT

public:
    /// `config`: what the application runs with; `configPath`: the file OK / Apply write. `detector`:
    /// the vision thread's live settings (tuning takes effect at once); when null, the dialog tunes a
    /// private copy loaded from the configuration's colour-class file.
    SettingsDialog(const config::AppConfig &config, QString configPath,
                   std::shared_ptr<vision::DetectorSettings> detector = {}, QWidget *parent = nullptr);
    ~SettingsDialog() override;

    /// The configuration as edited, when valid (else the last valid one).
    [[nodiscard]] const config::AppConfig &editedConfig() const { return m_edited; }
    /// True when every field is valid (OK and Apply are enabled).
    [[nodiscard]] bool isValid() const { return m_valid; }
    /// The red message next to field `key` (the configuration file's name, e.g. "driveBuses[0].baud");
    /// "" when the field is fine.
    [[nodiscard]] QString fieldError(const QString &key) const;
    /// The amber advisory next to `key` (e.g. a serial port that does not exist here); "" when none.
    [[nodiscard]] QString fieldWarning(const QString &key) const;
    /// The editor of field `key` (QLineEdit or QComboBox); nullptr when no such field.
    [[nodiscard]] QWidget *fieldEditor(const QString &key) const;
    /// Problems that belong to no single field, and the last save error.
    [[nodiscard]] QString generalError() const;
    [[nodiscard]] QPushButton *okButton() const;
    [[nodiscard]] QPushButton *applyButton() const;
    [[nodiscard]] HsvTuningWidget *hsvTuning() const { return m_tuning; }
    [[nodiscard]] QTabWidget *pages() const { return m_tabs; }

public slots:
    /// Forwards the latest camera frame to the colour tuning preview.
    void setFrame(const QImage &frame);
    /// Replaces the serial ports suggested for every bus (what is typed stays).
    void refreshPorts(const QVector<drivebus::SerialPortCandidate> &ports);
    /// Validates every field, updates the messages and the buttons.
    void revalidate();
    /// Saves the edited configuration; false (reason shown) when invalid or the write failed.
    bool apply();
    void accept() override;

signals:
    /// The configuration was written to the file (OK or Apply); the caller applies it.
    void configSaved(const deltapick::config::AppConfig &config);

private:
    FormPage *addPage(const QString &title);

    QString m_path;
    config::AppConfig m_original;
    config::AppConfig m_edited;
    bool m_valid = true;
    QString m_notice; ///< a problem loading the colour classes, shown under the pages (does not block saving)
    std::shared_ptr<vision::DetectorSettings> m_detector;
    QLabel *m_general = nullptr;
    std::unique_ptr<FieldErrors> m_errors;
    QTabWidget *m_tabs = nullptr;
    QVector<FormPage *> m_pages;
    FormPage *m_busPage = nullptr;
    HsvTuningWidget *m_tuning = nullptr;
    QDialogButtonBox *m_buttons = nullptr;
};

} // namespace deltapick::ui
