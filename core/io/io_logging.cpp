#include "core/io/io_logging.h"

namespace deltapick::io {
Q_LOGGING_CATEGORY(lcIoBoard, "deltapick.io", QtInfoMsg)
} // namespace deltapick::io
