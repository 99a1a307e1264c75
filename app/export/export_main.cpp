// cranelab-export: `cranelab export` (cli/export_command.h), which cranelab executes. Its own
// executable because libmatio brings HDF5, curl and GnuTLS with it: linked into cranelab,
// their loading was most of every command's start-up (callgrind: 22 M of the 25 M
// instructions of `cranelab simulate --duration 0.001` were the dynamic loader's).
#include <cerrno>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "cli/export_command.h"

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  const int status = cranelab::cli::runExport(args, std::cout, std::cerr);
  std::cout.flush();
  if (!std::cout) {
    std::cerr << "cranelab export: cannot write to standard output: " << std::strerror(errno)
              << "\n";
    return status != 0 ? status : 2;
  }
  return status;
}
