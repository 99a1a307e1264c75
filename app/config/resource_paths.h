#pragma once
// Where the shipped data files (resources/: parameter sets, gain presets, experiments) are
// found at run time, relative to the running executable, so that a build tree and an
// installed tree both work:
//   build tree:  build/app/cranelab      -> build/share/cranelab   (copied there by the build)
//   installed:   /usr/bin/cranelab       -> /usr/share/cranelab
// $CRANELAB_DATA_DIR, when set to an existing directory, comes first.
#include <string>
#include <vector>

namespace cranelab::config {

/// The directory of the running executable: QCoreApplication::applicationDirPath() when a
/// QCoreApplication exists, else the directory of /proc/self/exe; empty if neither is known.
std::string executableDirectory();

/// The candidate data directories in the order they are tried: `env_value` (if not empty),
/// `exe_dir`/../share/cranelab, `exe_dir`/../../share/cranelab.
std::vector<std::string> dataDirectoryCandidates(const std::string& env_value,
                                                 const std::string& exe_dir);

/// The first of dataDirectoryCandidates() that exists as a directory, canonical (no "..");
/// empty if none does.
std::string findDataDirectory(const std::string& env_value, const std::string& exe_dir);

/// findDataDirectory($CRANELAB_DATA_DIR, executableDirectory()).
std::string shippedDataDirectory();

/// shippedDataDirectory()/`relative` (e.g. "params/inteco-tower-crane.json") if that exists,
/// else an empty string.
std::string shippedFile(const std::string& relative);

}  // namespace cranelab::config
