#pragma once
// Shared by the JSON loader fuzz targets (gains_json_fuzz.cpp, parameters_json_fuzz.cpp,
// json_object_fuzz.cpp):
//  - the input written to a file in /dev/shm (a RAM disk), because the loaders take a
//    path (readJsonObject reads regular files only);
//  - a guard that turns anything thrown other than config::ConfigError into a finding;
//  - a structure-aware mutator (LLVMFuzzerCustomMutator, json_fuzz_support.cpp): Qt
//    is not instrumented, so libFuzzer gets no coverage feedback from inside the JSON
//    parser and byte-level mutations mostly produce invalid JSON. Half of the time the
//    mutator parses the input and changes the document instead (a value replaced by
//    an edge case, a key removed, renamed or duplicated, numbers overflowing double).
#include <QByteArray>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <optional>
#include <string>

#include "config/json_file.h"

namespace cranelab::fuzz {

[[noreturn]] inline void finding(const char* target, const std::string& what) {
  std::fprintf(stderr, "FUZZ FINDING (%s): %s\n", target, what.c_str());
  std::abort();
}

/// The path of a regular file holding exactly `bytes` (rewritten on every call).
const std::string& writeInputFile(const char* target, const std::uint8_t* data, std::size_t size);

/// Whether this input also goes through the file loaders: every input whose hash is
/// 0 modulo $CRANELAB_FUZZ_FILE_EVERY (default 8; 1: every input). Under ASan a read
/// through readSmallRegularFile costs ~3 ms (it reserves a 16 MiB buffer, whose
/// shadow memory ASan poisons), the in-memory loaders ~0.1 ms.
bool throughFile(const std::uint8_t* data, std::size_t size);

/// Runs `load`; returns its result, or nullopt if it threw config::ConfigError whose
/// message names `where` first ("WHERE: ..."). Anything else thrown is a finding.
template <class Load>
auto guarded(const char* target, const std::string& where, Load load)
    -> std::optional<decltype(load())> {
  try {
    return load();
  } catch (const config::ConfigError& e) {
    if (e.message.rfind(where + ": ", 0) != 0)
      finding(target, "ConfigError does not start with '" + where + ": ': " + e.message);
    return std::nullopt;
  } catch (const std::exception& e) {
    finding(target, std::string("exception other than ConfigError: ") + e.what());
  } catch (...) {
    finding(target, "exception other than ConfigError (not a std::exception)");
  }
}

/// The bytes as a QByteArray without copying (valid while `data` is).
inline QByteArray bytesOf(const std::uint8_t* data, std::size_t size) {
  return QByteArray::fromRawData(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
}

}  // namespace cranelab::fuzz
