#pragma once
// A document's generated part: the text between a BEGIN and an END marker line, replaced
// whole and the rest kept, as `cranelab compare --out` does for docs/comparison.md.
#include <optional>
#include <string>

namespace cranelab::report {

/// `document` with everything between `begin` and `end` replaced by a blank line,
/// `content` and a blank line; nothing when a marker is missing or END comes first.
std::optional<std::string> withGeneratedPart(const std::string& document, const std::string& begin,
                                             const std::string& end, const std::string& content);

}  // namespace cranelab::report
