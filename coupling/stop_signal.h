// SIGINT and SIGTERM as a request to stop: the handler only records the
// signal; the run loop checks stop_signal() between steps, writes a
// checkpoint and its outputs, and exits with 128 + the signal number.
#pragma once

namespace floatsph {

// Installs the handlers (the command line does, once). A second signal of
// the same kind ends the process at once, as without them.
void install_stop_handlers();

// The signal received since the handlers were installed, or 0.
int stop_signal();

}  // namespace floatsph
