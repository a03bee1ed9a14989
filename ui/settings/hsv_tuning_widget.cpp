#include "ui/settings/hsv_tuning_widget.h"

#include "core/vision/detector_params_io.h"
#include "ui/common/status_colors.h"
#include "ui/settings/hsv_preview.h"

#include <QComboBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPixmap>
#include <QPushButton>
#include <QSlider>
#include <QVBoxLayout>

namespace deltapick::ui {

namespace {

int &boundOf(vision::HsvRange &r, HsvTuningWidget::Bound b)
{
    using B = HsvTuningWidget::Bound;
    switch (b) {
    case B::HueMin: return r.hueMin;
    case B::HueMax: return r.hueMax;
    case B::SatMin: return r.satMin;
    case B::SatMax: return r.satMax;
    case B::ValMin: return r.valMin;
    case B::ValMax: break;
    }
    return r.valMax;
}

} // namespace

HsvTuningWidget::HsvTuningWidget(std::shared_ptr<vision::DetectorSettings> settings, QString paramsPath, QWidget *parent)
    : QWidget(parent)
    , m_settings(std::move(settings))
    , m_path(std::move(paramsPath))
    , m_baseline(*m_settings->snapshot().params)
    , m_edited(m_baseline)
{
    buildUi();
    showClass();
}

void HsvTuningWidget::buildUi()
{
    auto *layout = new QHBoxLayout(this);
    auto *controls = new QVBoxLayout;
    m_class = new QComboBox(this);
    for (const auto &c : m_edited.classes)
        m_class->addItem(c.name);
    connect(m_class, &QComboBox::currentIndexChanged, this, [this] {
        showClass();
        updatePreview();
    });
    controls->addWidget(m_class);
    auto *grid = new QGridLayout;
    const std::array<QString, 6> names{tr("Hue min"), tr("Hue max"), tr("Saturation min"), tr("Saturation max"),
                                       tr("Value min"), tr("Value max")};
    for (std::size_t i = 0; i < 6; ++i) {
        auto *s = new QSlider(Qt::Horizontal, this);
        s->setRange(0, i < 2 ? 179 : 255);
        s->setObjectName(names[i]);
        m_sliders[i] = s;
        m_values[i] = new QLabel(this);
        m_values[i]->setMinimumWidth(fontMetrics().horizontalAdvance(QStringLiteral("0000")));
        const int row = int(i);
        grid->addWidget(new QLabel(names[i], this), row, 0);
        grid->addWidget(s, row, 1);
        grid->addWidget(m_values[i], row, 2);
        connect(s, &QSlider::valueChanged, this, &HsvTuningWidget::sliderMoved);
    }
    controls->addLayout(grid);
    m_problem = new QLabel(this);
    m_problem->setWordWrap(true);
    m_problem->setStyleSheet(QStringLiteral("color: %1;").arg(colors::severity(Severity::Error).name()));
    m_problem->setVisible(false);
    controls->addWidget(m_problem);
    auto *buttons = new QHBoxLayout;
    auto *revertButton = new QPushButton(tr("Revert"), this);
    auto *saveButton = new QPushButton(tr("Save colour classes"), this);
    connect(revertButton, &QPushButton::clicked, this, &HsvTuningWidget::revert);
    connect(saveButton, &QPushButton::clicked, this, &HsvTuningWidget::save);
    buttons->addWidget(revertButton);
    buttons->addWidget(saveButton);
    buttons->addStretch();
    controls->addLayout(buttons);
    controls->addStretch();
    layout->addLayout(controls, 1);
    m_image = new QLabel(tr("No camera frame yet"), this);
    m_image->setAlignment(Qt::AlignCenter);
    m_image->setMinimumSize(320, 240);
    layout->addWidget(m_image, 2);
}

int HsvTuningWidget::currentClass() const
{
    return m_class->currentIndex();
}

void HsvTuningWidget::setCurrentClass(int index)
{
    m_class->setCurrentIndex(index);
}

void HsvTuningWidget::showClass()
{
    const int c = currentClass();
    if (c < 0 || std::size_t(c) >= m_edited.classes.size())
        return;
    vision::HsvRange &r = m_edited.classes[std::size_t(c)].range;
    for (std::size_t i = 0; i < 6; ++i) {
        const QSignalBlocker block(m_sliders[i]);
        const int v = boundOf(r, Bound(i));
        m_sliders[i]->setValue(v);
        m_values[i]->setNum(v);
    }
}

void HsvTuningWidget::sliderMoved()
{
    const int c = currentClass();
    if (c < 0 || std::size_t(c) >= m_edited.classes.size())
        return;
    vision::HsvRange &r = m_edited.classes[std::size_t(c)].range;
    for (std::size_t i = 0; i < 6; ++i) {
        boundOf(r, Bound(i)) = m_sliders[i]->value();
        m_values[i]->setNum(m_sliders[i]->value());
    }
    publish();
    updatePreview();
}

void HsvTuningWidget::publish()
{
    const QStringList errors = m_settings->set(m_edited);
    setProblem(errors.join(QLatin1Char('\n')));
    if (errors.isEmpty())
        emit paramsPublished(m_settings->revision());
}

void HsvTuningWidget::revert()
{
    m_edited = m_baseline;
    showClass();
    publish();
    updatePreview();
}

bool HsvTuningWidget::save()
{
    const QString why = vision::saveParams(m_edited, m_path);
    setProblem(why);
    if (!why.isEmpty())
        return false;
    m_baseline = m_edited;
    emit paramsSaved(m_path);
    return true;
}

QString HsvTuningWidget::problems() const
{
    return m_problem->isHidden() ? QString() : m_problem->text();
}

void HsvTuningWidget::setProblem(const QString &text)
{
    m_problem->setText(text);
    m_problem->setVisible(!text.isEmpty());
}

void HsvTuningWidget::setFrame(const QImage &frame)
{
    m_frame = frame;
    updatePreview();
}

void HsvTuningWidget::updatePreview()
{
    const int c = currentClass();
    const cv::Mat mask = classMask(bgrFromImage(m_frame), m_edited, c);
    if (mask.empty()) {
        m_mask = {};
        m_preview = {};
        m_image->setText(tr("No camera frame yet"));
        return;
    }
    m_mask = maskToImage(mask);
    m_preview = previewImage(mask, acceptedContours(mask, m_edited), m_edited.classes[std::size_t(c)].overlayColour);
    m_image->setPixmap(QPixmap::fromImage(m_preview).scaled(m_image->size(), Qt::KeepAspectRatio, Qt::SmoothTransformation));
}

} // namespace deltapick::ui
