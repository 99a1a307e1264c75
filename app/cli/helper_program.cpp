#include "cli/helper_program.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "config/resource_paths.h"

#ifndef CRANELAB_LIBEXEC_FROM_BINDIR
#define CRANELAB_LIBEXEC_FROM_BINDIR "../libexec/cranelab"
#endif

namespace cranelab::cli {

std::vector<std::string> helperProgramCandidates(const std::string& program,
                                                 const std::string& exe_dir,
                                                 const std::string& from_bindir) {
  if (exe_dir.empty()) return {};
  return {exe_dir + "/" + program, exe_dir + "/" + from_bindir + "/" + program};
}

std::string execFirstOf(const std::vector<std::string>& candidates, const std::string& argv0,
                        const std::vector<std::string>& args) {
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(argv0.c_str()));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::string tried;
  for (const std::string& path : candidates) {
    ::execv(path.c_str(), argv.data());  // returns only on failure
    tried += "\n  " + path + ": " + std::strerror(errno);
  }
  if (candidates.empty()) tried = "\n  (the directory of the running executable is unknown)";
  return tried;
}

int execHelperProgram(const std::string& program, const std::vector<std::string>& args,
                      std::ostream& err) {
  const std::string tried = execFirstOf(
      helperProgramCandidates(program, config::executableDirectory(), CRANELAB_LIBEXEC_FROM_BINDIR),
      program, args);
  err << "cranelab: cannot start the program " << program << "; tried:" << tried
      << "\n(is the installation complete?)\n";
  return 2;
}

}  // namespace cranelab::cli
