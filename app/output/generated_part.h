#pragma once
// A document's generated part: the text between a BEGIN and an END marker line, replaced
// whole and the rest kept, as `cranelab compare --out` (docs/comparison.md) and `cranelab report
// --tables` (docs/reproduction.md) do.
#include <optional>
#include <string>

namespace cranelab::output {

/// `document` with everything between `begin` and `end` replaced by a blank line,
/// `content` and a blank line; nothing when a marker is missing or END comes first.
std::optional<std::string> withGeneratedPart(const std::string& document, const std::string& begin,
                                             const std::string& end, const std::string& content);

}  // namespace cranelab::output
