#pragma once
/// Live tuning of the detector's colour classes: per class H/S/V min/max sliders, the binary mask and
/// the accepted contours of the selected class on the latest camera frame, Revert and Save.
///
/// Every slider move builds the edited parameters and publishes them through DetectorSettings::set()
/// (the vision thread picks the new revision up with its next frame). Parameters the validator refuses
/// (e.g. two classes overlapping in HSV) are not published; the reason is shown in red under the
/// sliders while the preview still shows the edited range. Revert publishes the parameters that were
/// in force when the panel opened (or were last saved); Save writes them with vision::saveParams().

#include "core/vision/detector_settings.h"

#include <QImage>
#include <QWidget>

#include <array>
#include <memory>

class QComboBox;
class QLabel;
class QSlider;

namespace deltapick::ui {

class HsvTuningWidget : public QWidget
{
    Q_OBJECT

public:
    enum class Bound { HueMin, HueMax, SatMin, SatMax, ValMin, ValMax };

    /// `settings` is shared with the vision thread (never null); `paramsPath` is where Save writes.
    HsvTuningWidget(std::shared_ptr<vision::DetectorSettings> settings, QString paramsPath, QWidget *parent = nullptr);

    void setParamsPath(const QString &path) { m_path = path; }
    [[nodiscard]] QString paramsPath() const { return m_path; }

    /// The class the sliders edit (index into DetectorParams::classes).
    [[nodiscard]] int currentClass() const;
    void setCurrentClass(int index);
    [[nodiscard]] QSlider *slider(Bound bound) const { return m_sliders[std::size_t(bound)]; }

    /// The parameters as edited (published when problems() is empty).
    [[nodiscard]] const vision::DetectorParams &editedParams() const { return m_edited; }
    /// Why the edited parameters are not published / not saved ("" when they are fine).
    [[nodiscard]] QString problems() const;
    /// The cleaned mask of the current class on the last frame (Format_Grayscale8; null before a frame).
    [[nodiscard]] QImage maskImage() const { return m_mask; }
    /// The mask with the accepted contours, as shown (null before a frame).
    [[nodiscard]] QImage preview() const { return m_preview; }

public slots:
    /// The latest camera frame (any format; the caller feeds it, e.g. from the vision thread's output).
    void setFrame(const QImage &frame);
    /// Publishes the parameters in force when the panel opened or was last saved.
    void revert();
    /// Saves the published parameters to paramsPath(); false (reason in problems()) on failure.
    bool save();

signals:
    /// A new revision of the parameters was published to the vision thread.
    void paramsPublished(quint64 revision);
    void paramsSaved(const QString &path);

private:
    void buildUi();
    void showClass();
    void sliderMoved();
    void publish();
    void updatePreview();
    void setProblem(const QString &text);

    std::shared_ptr<vision::DetectorSettings> m_settings;
    QString m_path;
    vision::DetectorParams m_baseline;
    vision::DetectorParams m_edited;
    QImage m_frame;
    QImage m_mask;
    QImage m_preview;
    QComboBox *m_class = nullptr;
    std::array<QSlider *, 6> m_sliders{};
    std::array<QLabel *, 6> m_values{};
    QLabel *m_image = nullptr;
    QLabel *m_problem = nullptr;
};

} // namespace deltapick::ui
