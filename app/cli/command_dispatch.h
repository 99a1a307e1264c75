#pragma once
// Routes "cranelab <command> ..." to the subcommand.
#include <ostream>
#include <string>
#include <vector>

namespace cranelab::cli {

int dispatch(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace cranelab::cli
