#include "gui/gui_launcher.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>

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
  const std::vector<std::string> candidates =
      guiExecutableCandidates(config::executableDirectory(), CRANELAB_GUI_FROM_BINDIR);
  std::vector<char*> argv;
  // argv[0] "cranelab": the name the window system and the messages know the program by.
  argv.push_back(const_cast<char*>("cranelab"));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::string tried;
  for (const std::string& path : candidates) {
    ::execv(path.c_str(), argv.data());  // returns only on failure
    tried += "\n  " + path + ": " + std::strerror(errno);
  }
  if (candidates.empty()) tried = "\n  (the directory of the running executable is unknown)";
  err << "cranelab: cannot start the GUI program cranelab-gui; tried:" << tried
      << "\n(is the installation complete? the headless commands work without it)\n";
  return 2;
}

}  // namespace cranelab::gui
