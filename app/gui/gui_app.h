#pragma once
// The GUI mode of cranelab: the main window on the built-in simulator.
#include <string>
#include <vector>

namespace cranelab::gui {

/// Options: --serial PATH (connect to a device instead), --screenshot FILE.png --quit-after S
/// (for documentation and tests: run a move, save a screenshot of the window, exit).
int runGui(int argc, char** argv, const std::vector<std::string>& args);

}  // namespace cranelab::gui
