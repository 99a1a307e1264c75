#pragma once
// `cranelab params [--out FILE.json] [--check FILE.json]`: write the built-in parameter
// set (the shipped resources/params file is produced this way), or validate a file.
#include <ostream>
#include <string>
#include <vector>

namespace cranelab::cli {

int runParams(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace cranelab::cli
