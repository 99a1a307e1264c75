#include "gui/gui_launcher.h"

#include "cli/helper_program.h"
#include "config/resource_paths.h"

#ifndef CRANELAB_GUI_FROM_BINDIR
#define CRANELAB_GUI_FROM_BINDIR "../libexec/cranelab"
#endif

namespace cranelab::gui {

std::vector<std::string> guiExecutableCandidates(const std::string& exe_dir,
                                                 const std::string& from_bindir) {
  if (exe_dir.empty()) return {};
  return {exe_dir + "/cranelab-gui", exe_dir + "/" + from_bindir + "/cranelab-gui"};
}

int execGui(const std::vector<std::string>& args, std::ostream& err) {
  // argv[0] "cranelab": the name the window system and the messages know the program by.
  const std::string tried = cli::execFirstOf(
      guiExecutableCandidates(config::executableDirectory(), CRANELAB_GUI_FROM_BINDIR), "cranelab",
      args);
  err << "cranelab: cannot start the GUI program cranelab-gui; tried:" << tried
      << "\n(is the installation complete? the headless commands work without it)\n";
  return 2;
}

}  // namespace cranelab::gui
