#pragma once
// `cranelab export FILE.csv --to mat [--out FILE.mat]`: a recording or a `cranelab simulate
// --out` CSV as a MATLAB file (MAT version 5, zlib-compressed, written with libmatio): one
// variable per column, the side file as the struct `metadata` (layout: docs/runtime.md,
// "Recordings in MATLAB"). The file is written as FILE.mat.partial, checked and renamed, so
// a failure leaves what was under FILE.mat before.
// Exit status: 0 written; 2 bad arguments, an unreadable input or a failed write.
#include <ostream>
#include <string>
#include <vector>

namespace cranelab::cli {

int runExport(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
std::string exportUsage();

/// MATLAB names for `names` (CSV columns, JSON keys), in order: each a valid identifier
/// (what is not A-Za-z0-9_ becomes '_'; a name not starting with a letter gets an 'x' in
/// front, a keyword too, capitalised: "end" -> "xEnd"; at most 63 characters) and
/// different from the ones before and from `reserved` (a suffix _1, _2, ...).
std::vector<std::string> matlabNames(const std::vector<std::string>& names,
                                     const std::vector<std::string>& reserved = {});

}  // namespace cranelab::cli
