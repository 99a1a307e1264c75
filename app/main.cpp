// cranelab: the single executable. Subcommands: simulate (headless study), params.
// With no arguments it runs its main job on the built-in default (the paper's
// simulation study until the GUI lands).
#include <iostream>
#include <string>
#include <vector>

#include "cli/command_dispatch.h"

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  return cranelab::cli::dispatch(args, std::cout, std::cerr);
}
