#include "config/gains_json.h"

#include <cmath>

#include <QJsonArray>

#include "config/json_file.h"

namespace cranelab::config {
namespace {
const char* const kKeys[] = {"lambda1", "lambda2", "lambda3", "alpha", "K"};

Vec2 pairAt(const QJsonObject& o, const char* key, const std::string& where) {
  const QJsonValue v = o.value(key);
  const std::string form = "an array of two numbers >= 0, [x, theta]";
  if (v.isUndefined()) throw ConfigError{where + ": missing field '" + key + "' (" + form + ")"};
  if (!v.isArray())
    throw ConfigError{where + ": field '" + key + "' must be " + form + ", not " + jsonTypeName(v)};
  const QJsonArray a = v.toArray();
  if (a.size() != 2 || !a[0].isDouble() || !a[1].isDouble())
    throw ConfigError{where + ": field '" + key + "' must be " + form};
  const Vec2 out(a[0].toDouble(), a[1].toDouble());
  if (!out.allFinite() || (out.array() < 0.0).any())
    throw ConfigError{where + ": field '" + key + "' must be " + form};
  return out;
}

Vec2* member(SlidingGains& g, int i) {
  Vec2* fields[] = {&g.lambda1, &g.lambda2, &g.lambda3, &g.alpha, &g.K};
  return fields[i];
}

SlidingGains readGains(const QJsonObject& o, const std::string& where) {
  SlidingGains g;
  for (int i = 0; i < 5; ++i) *member(g, i) = pairAt(o, kKeys[i], where);
  return g;
}

const QStringList kKnownKeys{"lambda1", "lambda2",    "lambda3", "alpha",
                             "K",       "controller", "epsilon", "comment"};
}  // namespace

SlidingGains gainsFromJson(const QJsonObject& o, const std::string& where) {
  return gainsFileFromJson(o, where).gains;
}

QJsonObject gainsToJson(const SlidingGains& g) {
  QJsonObject o;
  SlidingGains copy = g;
  for (int i = 0; i < 5; ++i)
    o[kKeys[i]] = QJsonArray{(*member(copy, i))[0], (*member(copy, i))[1]};
  return o;
}

GainsFile gainsFileFromJson(const QJsonObject& o, const std::string& where) {
  rejectUnknownKeys(o, kKnownKeys, where);
  GainsFile f;
  f.gains = readGains(o, where);
  if (const QJsonValue v = o.value("controller"); !v.isUndefined()) {
    ControllerType type;
    if (!v.isString() || !parseControllerType(v.toString().toStdString(), &type))
      throw ConfigError{where + ": field 'controller' must be \"smc\" or \"ismc\""};
    f.controller = type;
  }
  if (o.contains("epsilon")) {
    const double eps = requireNumber(o, "epsilon", where);
    if (eps < 0.0) throw ConfigError{where + ": field 'epsilon' must be a number >= 0"};
    f.epsilon = eps;
  }
  return f;
}

QJsonObject gainsFileToJson(const GainsFile& f) {
  QJsonObject o = gainsToJson(f.gains);
  if (f.controller) o["controller"] = QString::fromUtf8(controllerTypeName(*f.controller).data());
  if (f.epsilon) o["epsilon"] = *f.epsilon;
  return o;
}

SlidingGains loadGains(const std::string& path) {
  return loadGainsFile(path).gains;
}

void saveGains(const std::string& path, const SlidingGains& g) {
  writeJsonObject(path, gainsToJson(g));
}

GainsFile loadGainsFile(const std::string& path) {
  return gainsFileFromJson(readJsonObject(path), path);
}

void saveGainsFile(const std::string& path, const GainsFile& f) {
  writeJsonObject(path, gainsFileToJson(f));
}

}  // namespace cranelab::config
