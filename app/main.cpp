// cranelab: the command. With no arguments it opens the operator GUI on the built-in
// simulator (by executing cranelab-gui, app/gui/gui_launcher.h); subcommands run headless
// (simulate, run, params, compare).
#include <cerrno>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "cli/command_dispatch.h"
#include "gui/gui_launcher.h"

namespace {
/// The GUI is the default command: `cranelab --no-3d` means `cranelab gui --no-3d`. Only
/// the top-level --help/-h/--version are not GUI options.
bool isGuiCommand(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "gui") return true;
  const std::string& first = args[0];
  return first.rfind("-", 0) == 0 && first != "--help" && first != "-h" && first != "--version";
}
}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (isGuiCommand(args)) {
    if (!args.empty() && args[0] == "gui") args.erase(args.begin());
    return cranelab::gui::execGui(args, std::cerr);
  }
  const int status = cranelab::cli::dispatch(args, std::cout, std::cerr);
  // `cranelab params > /dev/full`: a lost stdout is a failed write like any other.
  std::cout.flush();
  if (!std::cout) {
    std::cerr << "cranelab: cannot write to standard output: " << std::strerror(errno) << "\n";
    return status != 0 ? status : 2;
  }
  return status;
}
