// cranelab-gui: the operator window. `cranelab`, `cranelab gui ...` and `cranelab --OPTION`
// execute it with the GUI's own options (app/gui/gui_launcher.h); it is installed in libexec,
// not on the PATH.
#include <string>
#include <vector>

#include "gui/gui_app.h"

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + (argc > 0 ? 1 : 0), argv + argc);
  return cranelab::gui::runGui(argc > 0 ? 1 : 0, argv, args);
}
