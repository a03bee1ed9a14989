#include "ui/common/status_colors.h"

namespace deltapick::ui::colors {

QColor severity(Severity s)
{
    switch (s) {
    case Severity::Ok: return QColor(0x2e, 0x7d, 0x32);      // green 800
    case Severity::Warning: return QColor(0xef, 0x8f, 0x00); // amber, dark enough for white paper
    case Severity::Error: return QColor(0xd3, 0x2f, 0x2f);   // red 700
    }
    return Qt::black;
}

QColor severityBackground(Severity s)
{
    switch (s) {
    case Severity::Ok: return QColor(0xe8, 0xf5, 0xe9);
    case Severity::Warning: return QColor(0xff, 0xf3, 0xe0);
    case Severity::Error: return QColor(0xff, 0xeb, 0xee);
    }
    return Qt::white;
}

QColor severityText(Severity s)
{
    switch (s) {
    case Severity::Ok: return QColor(0x1b, 0x5e, 0x20);
    case Severity::Warning: return QColor(0x8a, 0x4b, 0x00);
    case Severity::Error: return QColor(0xb7, 0x1c, 0x1c);
    }
    return Qt::black;
}

QColor mechanism() { return QColor(0x15, 0x65, 0xc0); }
QColor forearm() { return QColor(0x5c, 0x8d, 0xd6); }
QColor platform() { return QColor(0x26, 0x32, 0x38); }
QColor base() { return QColor(0x54, 0x6e, 0x7a); }
QColor inactive() { return QColor(0xb0, 0xbe, 0xc5); }
QColor workspace() { return QColor(0x00, 0x83, 0x8f); }
QColor testCube() { return QColor(0x6a, 0x1b, 0x9a); }
QColor trajectory() { return QColor(0x00, 0x69, 0x5c); }
QColor tool() { return QColor(0x21, 0x21, 0x21); }
QColor grid() { return QColor(0xec, 0xef, 0xf1); }
QColor gridMajor() { return QColor(0xcf, 0xd8, 0xdc); }
QColor annotation() { return QColor(0x45, 0x5a, 0x64); }
QColor paneBackground() { return QColor(0xfd, 0xfd, 0xfd); }

QString statusStyleSheet(Severity s)
{
    return QStringLiteral("QLabel { background: %1; color: %2; border: 1px solid %3; border-radius: 4px; padding: 6px; }")
        .arg(severityBackground(s).name(), severityText(s).name(), severity(s).name());
}

} // namespace deltapick::ui::colors
