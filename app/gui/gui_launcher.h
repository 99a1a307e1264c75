#pragma once
// `cranelab gui`: the operator window is its own executable, cranelab-gui, so that the
// headless commands do not load Qt Widgets, Qt Charts and OpenSceneGraph (app/CMakeLists.txt).
// cranelab replaces itself with it (exec): the same process, signals and exit status.
#include <ostream>
#include <string>
#include <vector>

namespace cranelab::gui {

/// Where cranelab-gui is looked for, in order: next to the running executable (a build
/// tree), then `exe_dir`/`from_bindir` (an installed tree: ../libexec/cranelab).
std::vector<std::string> guiExecutableCandidates(const std::string& exe_dir,
                                                 const std::string& from_bindir);

/// Executes cranelab-gui with `args` (the GUI's options, without "gui"). Returns only if
/// that fails: after telling `err` which paths were tried and why, with exit status 2.
int execGui(const std::vector<std::string>& args, std::ostream& err);

}  // namespace cranelab::gui
