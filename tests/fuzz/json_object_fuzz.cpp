// libFuzzer target: config::readJsonObject (app/config/json_file.cpp), the reader
// under every JSON loader. The input is a file's content. Findings (abort with a
// message): anything thrown but config::ConfigError, a ConfigError not naming the
// file first, and readJsonObject disagreeing with QJsonDocument::fromJson on the same
// bytes (accepting what is not a JSON object, rejecting one, or returning another).
#include <QJsonDocument>
#include <QJsonObject>
#include <string>

#include "config/json_file.h"
#include "json_fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace cranelab;
  constexpr const char* kTarget = "json_object";

  const std::string& path = fuzz::writeInputFile(kTarget, data, size);
  const auto object = fuzz::guarded(kTarget, path, [&] { return config::readJsonObject(path); });

  QJsonParseError error;
  const QJsonDocument doc = QJsonDocument::fromJson(fuzz::bytesOf(data, size), &error);
  const bool is_object = error.error == QJsonParseError::NoError && doc.isObject();
  if (object.has_value() != is_object)
    fuzz::finding(kTarget, object ? "readJsonObject accepts what is not a JSON object"
                                  : "readJsonObject rejects a JSON object");
  if (object && *object != doc.object())
    fuzz::finding(kTarget, "readJsonObject returns another object than QJsonDocument::fromJson");
  return 0;
}
