#include "config/resource_paths.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

#include <QCoreApplication>

namespace cranelab::config {
namespace fs = std::filesystem;

std::string executableDirectory() {
  if (QCoreApplication::instance() != nullptr) {
    const QString dir = QCoreApplication::applicationDirPath();
    if (!dir.isEmpty()) return dir.toStdString();
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  return exe.parent_path().string();
}

std::vector<std::string> dataDirectoryCandidates(const std::string& env_value,
                                                 const std::string& exe_dir) {
  std::vector<std::string> out;
  if (!env_value.empty()) out.push_back(env_value);
  if (!exe_dir.empty()) {
    const fs::path exe(exe_dir);
    out.push_back((exe / ".." / "share" / "cranelab").string());
    out.push_back((exe / ".." / ".." / "share" / "cranelab").string());
  }
  return out;
}

std::string findDataDirectory(const std::string& env_value, const std::string& exe_dir) {
  for (const std::string& candidate : dataDirectoryCandidates(env_value, exe_dir)) {
    std::error_code ec;
    if (!fs::is_directory(candidate, ec)) continue;
    const fs::path canonical = fs::canonical(candidate, ec);
    return ec ? candidate : canonical.string();
  }
  return {};
}

std::string shippedDataDirectory() {
  const char* env = std::getenv("CRANELAB_DATA_DIR");
  return findDataDirectory(env != nullptr ? env : "", executableDirectory());
}

std::string shippedFile(const std::string& relative) {
  const std::string dir = shippedDataDirectory();
  if (dir.empty()) return {};
  const fs::path file = fs::path(dir) / relative;
  std::error_code ec;
  return fs::exists(file, ec) ? file.string() : std::string{};
}

}  // namespace cranelab::config
