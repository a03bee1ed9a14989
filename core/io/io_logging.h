#pragma once
/// Logging category of the IO-board driver: QT_LOGGING_RULES="deltapick.io.debug=true".

#include <QLoggingCategory>

namespace deltapick::io {
Q_DECLARE_LOGGING_CATEGORY(lcIoBoard)
} // namespace deltapick::io
