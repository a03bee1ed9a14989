#include "core/io/io_board.h"

namespace deltapick::io {

IoBoard::~IoBoard() = default;

} // namespace deltapick::io
