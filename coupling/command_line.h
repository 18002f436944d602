// The `floatsph` command line (CLI11): subcommands run, check and benchmark,
// every value checked before anything runs. Bad usage exits 2 with a message
// naming the option; --help prints the options and exits 0.
#pragma once

namespace floatsph {

// Parses argv and runs the chosen subcommand; returns the exit code.
int run_command_line(int argc, char** argv);

}  // namespace floatsph
