// floatsph command line: run, check and benchmark (coupling/command_line.h).
#include "coupling/command_line.h"

int main(int argc, char** argv) {
  return floatsph::run_command_line(argc, argv);
}
