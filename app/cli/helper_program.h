#pragma once
// Commands that run in an executable of their own (`cranelab report` in cranelab-report),
// so that cranelab itself links none of their libraries; found as `cranelab gui` finds
// cranelab-gui (gui/gui_launcher.h): next to the running executable (a build tree), then
// in ../libexec/cranelab (installed). cranelab replaces itself with it (exec): the same
// process, signals and exit status.
#include <ostream>
#include <string>
#include <vector>

namespace cranelab::cli {

/// Where `program` is looked for, in order.
std::vector<std::string> helperProgramCandidates(const std::string& program,
                                                 const std::string& exe_dir,
                                                 const std::string& from_bindir);

/// Replaces this process with the first of `candidates` that executes, with argv[0] =
/// `argv0`. Returns only if none does: the paths tried, each "\n  PATH: REASON".
std::string execFirstOf(const std::vector<std::string>& candidates, const std::string& argv0,
                        const std::vector<std::string>& args);

/// Executes `program` with `args`. Returns only if that fails: after telling `err` which
/// paths were tried and why, with exit status 2.
int execHelperProgram(const std::string& program, const std::vector<std::string>& args,
                      std::ostream& err);

}  // namespace cranelab::cli
