// SIGINT and SIGTERM as a stop request the engine polls at safe points.
#pragma once

namespace ninety::cli {

void install_stop_signals();
bool stop_requested();

}  // namespace ninety::cli
