// cranelab: the single executable. With no arguments it opens the operator GUI on the
// built-in simulator; subcommands run headless (simulate, run, params).
#include <iostream>
#include <string>
#include <vector>

#include "cli/command_dispatch.h"
#include "gui/gui_app.h"

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "gui") {
    if (!args.empty()) args.erase(args.begin());
    return cranelab::gui::runGui(argc > 0 ? 1 : 0, argv, args);
  }
  return cranelab::cli::dispatch(args, std::cout, std::cerr);
}
