#pragma once
// Files the program replaces whole (metrics, parameter sets, presets, a recording's side
// file): written to a temporary in the same folder, synced, then renamed over the target,
// so a reader sees the old content or the new one, never a part. A failure (full disk,
// unwritable folder) leaves the previous file as it was and names the path and the OS reason.
#include <string>
#include <string_view>

namespace cranelab::output {

struct WriteError {
  std::string message;  ///< "cannot write 'PATH': REASON"
};

/// Replaces `path` by `bytes`: temporary, write, fsync, rename, fsync of the folder.
/// Throws WriteError; on failure the temporary is removed and `path` is untouched.
void writeFileAtomically(const std::string& path, std::string_view bytes);

/// "cannot write 'PATH': <strerror(errnum)>"
std::string writeFailure(const std::string& path, int errnum);

}  // namespace cranelab::output
