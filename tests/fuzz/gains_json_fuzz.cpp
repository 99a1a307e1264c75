// libFuzzer target: gain files (app/config/gains_json.cpp). The input is a file's
// content, loaded in memory (gainsFromJson) and, for a share of the inputs
// (json_fuzz_support.h), also from a file (loadGains). Findings (abort with a
// message): anything thrown but config::ConfigError, a ConfigError not naming the
// file first, loadGains(file) and gainsFromJson disagreeing, a loaded gain that is not finite or
// not >= 0 (validateGains), and gains that do not survive gainsToJson -> gainsFromJson, in memory
// and through JSON text (what saveGains writes).
#include <QJsonDocument>
#include <string>

#include "config/gains_json.h"
#include "control/gains.h"
#include "json_fuzz_support.h"

namespace {

constexpr const char* kTarget = "gains_json";

using cranelab::SlidingGains;

bool same(const SlidingGains& a, const SlidingGains& b) {
  return a.lambda1 == b.lambda1 && a.lambda2 == b.lambda2 && a.lambda3 == b.lambda3 &&
         a.alpha == b.alpha && a.K == b.K;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace cranelab;
  using fuzz::finding;
  using fuzz::guarded;

  // The in-memory entry point (what the GUI's presets use): the bytes parsed here.
  QJsonParseError error;
  const QJsonDocument doc = QJsonDocument::fromJson(fuzz::bytesOf(data, size), &error);
  std::optional<SlidingGains> in_memory;
  if (error.error == QJsonParseError::NoError && doc.isObject())
    in_memory =
        guarded(kTarget, "memory", [&] { return config::gainsFromJson(doc.object(), "memory"); });

  // loadGains(path), the command line's --gains: the same verdict, the same gains.
  if (fuzz::throughFile(data, size)) {
    const std::string& path = fuzz::writeInputFile(kTarget, data, size);
    const auto from_file = guarded(kTarget, path, [&] { return config::loadGains(path); });
    if (from_file.has_value() != in_memory.has_value())
      finding(kTarget, from_file ? "loadGains accepts what gainsFromJson rejects"
                                 : "loadGains rejects what gainsFromJson accepts");
    if (from_file && !same(*from_file, *in_memory))
      finding(kTarget, "loadGains and gainsFromJson load different gains");
  }
  if (!in_memory) return 0;
  const SlidingGains& g = *in_memory;
  if (const char* problem = validateGains(g); problem != nullptr && *problem != '\0')
    finding(kTarget, std::string("loaded gains fail validateGains: ") + problem);

  const auto again = guarded(kTarget, "round trip", [&] {
    return config::gainsFromJson(config::gainsToJson(g), "round trip");
  });
  if (!again || !same(*again, g))
    finding(kTarget, "gainsToJson -> gainsFromJson changes the gains");
  const QByteArray text = QJsonDocument(config::gainsToJson(g)).toJson();
  const QJsonDocument reparsed = QJsonDocument::fromJson(text, &error);
  if (error.error != QJsonParseError::NoError || !reparsed.isObject())
    finding(kTarget, "the JSON text of loaded gains does not parse: " + text.toStdString());
  const auto saved =
      guarded(kTarget, "saved", [&] { return config::gainsFromJson(reparsed.object(), "saved"); });
  if (!saved || !same(*saved, g))
    finding(kTarget, "gains change through their JSON text (save, load): " + text.toStdString());
  return 0;
}
