#include "cli/command_dispatch.h"

#include "cli/compare_command.h"
#include "cli/helper_program.h"
#include "cli/params_command.h"
#include "cli/run_command.h"
#include "cli/simulate_command.h"

#ifndef CRANELAB_VERSION
#define CRANELAB_VERSION "unknown"
#endif

namespace cranelab::cli {
namespace {
void printHelp(std::ostream& out) {
  out << "CraneLab " << CRANELAB_VERSION
      << ": robust sliding-mode control of a laboratory tower crane\n"
      << "usage: cranelab [command] [options]\n"
      << "  gui        the operator GUI on the built-in simulator (the default)\n"
      << "  simulate   headless closed-loop simulation (the paper's study by default)\n"
      << "  run        the real-time loop, headless, on the simulator or a serial device\n"
      << "  params     write the built-in crane parameter set as JSON\n"
      << "  compare    the controller comparison of docs/comparison.md\n"
      << "  export     a recording or simulation CSV as a MATLAB file (--to mat)\n"
      << "  report     the paper's Section 4.1 study: report.html, figures (SVG, PNG), claims\n"
      << "  --version  print the version\n"
      << "With no command, cranelab opens the GUI.\n"
      << "'cranelab COMMAND --help' lists a command's options.\n";
}
}  // namespace

int dispatch(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  if (args.empty()) return runSimulate({}, out, err);  // main() opens the GUI before this
  const std::string& command = args[0];
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (command == "simulate") return runSimulate(rest, out, err);
  if (command == "params") return runParams(rest, out, err);
  if (command == "run") return runRealTime(rest, out, err);
  if (command == "compare") return runCompare(rest, out, err);
  if (command == "export") return execHelperProgram("cranelab-export", rest, err);  // libmatio
  if (command == "report") return execHelperProgram("cranelab-report", rest, err);  // Qt GUI
  if (command == "--help" || command == "-h" || command == "help") {
    printHelp(out);
    return 0;
  }
  if (command == "--version") {
    out << "cranelab " << CRANELAB_VERSION << "\n";
    return 0;
  }
  err << "cranelab: unknown command '" << command
      << "' (expected gui, simulate, run, params, compare, export, report, --help or --version)\n";
  return 2;
}

}  // namespace cranelab::cli
