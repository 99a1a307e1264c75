#include "output/generated_part.h"

namespace cranelab::output {

std::optional<std::string> withGeneratedPart(const std::string& document, const std::string& begin,
                                             const std::string& end, const std::string& content) {
  const auto b = document.find(begin);
  if (b == std::string::npos) return std::nullopt;
  const auto after_begin = b + begin.size();
  const auto e = document.find(end, after_begin);
  if (e == std::string::npos) return std::nullopt;
  return document.substr(0, after_begin) + "\n\n" + content + "\n" + document.substr(e);
}

}  // namespace cranelab::output
