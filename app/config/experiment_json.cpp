#include "config/experiment_json.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <optional>

#include <QJsonArray>

#include "config/gains_json.h"
#include "config/json_file.h"
#include "config/resource_paths.h"
#include "units.h"

namespace cranelab::config {
namespace {

/// Unrolled steps at most: a typo such as "repeat": 100000 is refused, not run for days.
constexpr std::size_t kMaxUnrolledSteps = 100000;
constexpr int kMaxRepeat = 1000;
constexpr int kMaxNesting = 8;

const char* const kKinds[] = {"controller", "move",     "wait", "settle", "push",
                              "payload",    "friction", "mark", "repeat"};

/// Reads the fields of one step object, every error prefixed "FILE: step N (KIND)".
class StepReader {
 public:
  StepReader(const QJsonObject& body, std::string prefix)
      : body_(body), prefix_(std::move(prefix)) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw ConfigError{prefix_ + ": " + what};
  }

  void allowOnly(const QStringList& keys) const {
    for (const QString& k : body_.keys())
      if (!keys.contains(k))
        fail("unknown field '" + k.toStdString() + "' (expected " + keys.join(", ").toStdString() +
             ")");
    if (body_.contains("comment") && !body_.value("comment").isString())
      fail("field 'comment' must be a string, not " + jsonTypeName(body_.value("comment")));
  }

  /// A number in [lo, hi] at `key`; `fallback` when absent (none: required).
  double number(const char* key, double lo, double hi, const std::string& form,
                std::optional<double> fallback = std::nullopt) const {
    const QJsonValue v = body_.value(key);
    if (v.isUndefined()) {
      if (fallback) return *fallback;
      fail(std::string("field '") + key + "' is missing (" + form + ")");
    }
    if (!v.isDouble()) fail(field(key, form, "not " + jsonTypeName(v)));
    const double x = v.toDouble();
    if (!(x >= lo && x <= hi)) fail(field(key, form, "not " + QString::number(x).toStdString()));
    return x;
  }

  std::string choice(const char* key, const QStringList& choices, const char* fallback) const {
    const QJsonValue v = body_.value(key);
    if (v.isUndefined()) return fallback;
    const std::string form = "one of " + choices.join(", ").toStdString();
    if (!v.isString() || !choices.contains(v.toString()))
      fail(field(
          key, form,
          v.isString() ? "not '" + v.toString().toStdString() + "'" : "not " + jsonTypeName(v)));
    return v.toString().toStdString();
  }

  bool boolean(const char* key, std::optional<bool> fallback) const {
    const QJsonValue v = body_.value(key);
    if (v.isUndefined() && fallback) return *fallback;
    if (!v.isBool()) fail(field(key, "true or false", "not " + jsonTypeName(v)));
    return v.toBool();
  }

  const QJsonObject& body() const { return body_; }
  const std::string& prefix() const { return prefix_; }

 private:
  static std::string field(const char* key, const std::string& form, const std::string& got) {
    return std::string("field '") + key + "' must be " + form + ", " + got;
  }
  QJsonObject body_;
  std::string prefix_;
};

struct Context {
  const CraneParameters& params;
  std::string folder;
  std::string where;
  int next_file_step = 0;
  std::vector<ExperimentStep>* out;
};

std::string gainsPath(const std::string& name, const Context& c) {
  namespace fs = std::filesystem;
  const fs::path given(name);
  if (given.is_absolute()) return name;
  if (const fs::path near = fs::path(c.folder) / given; fs::exists(near)) return near.string();
  const std::string preset = name.size() > 5 && name.ends_with(".json") ? name : name + ".json";
  if (std::string shipped = shippedFile("gains/" + preset); !shipped.empty()) return shipped;
  return (fs::path(c.folder) / given).string();  // the error then names where it looked first
}

/// {"controller": "smc"} or {"controller": {"name", "gains", "set"}}.
ControllerSettings readController(const QJsonValue& v, const StepReader& step, const Context& c) {
  const std::string names = controllerNames();
  if (v.isString()) {
    const ControllerId id = findController(v.toString().toStdString());
    if (id < 0) step.fail("'controller' must be one of " + names);
    return defaultControllerSettings(id);
  }
  if (!v.isObject()) step.fail("'controller' must be a name or an object, not " + jsonTypeName(v));
  const StepReader r(v.toObject(), step.prefix());
  r.allowOnly({"name", "gains", "set", "comment"});
  const QJsonValue name = r.body().value("name");
  const ControllerId id = name.isString() ? findController(name.toString().toStdString()) : -1;
  if (id < 0) r.fail("field 'name' must be one of " + names);
  ControllerSettings s = defaultControllerSettings(id);
  if (const QJsonValue g = r.body().value("gains"); !g.isUndefined()) {
    if (!g.isString() || g.toString().isEmpty())
      r.fail("field 'gains' must be a gains file or a preset name, e.g. \"smc-default\"");
    GainsFile file;
    try {
      file = loadGainsFile(gainsPath(g.toString().toStdString(), c), id);
    } catch (const ConfigError& e) {
      r.fail("field 'gains': " + e.message);
    }
    if (file.settings.controller != id)
      r.fail("field 'gains': the file is for " +
             std::string(controllerInfo(file.settings.controller).name) + ", not " +
             controllerInfo(id).name);
    s = file.settings;
  }
  if (const QJsonValue set = r.body().value("set"); !set.isUndefined()) {
    if (!set.isObject()) r.fail("field 'set' must be an object of parameter values");
    QJsonObject merged = parametersToJson(s);
    const QJsonObject changes = set.toObject();
    for (auto it = changes.begin(); it != changes.end(); ++it) {
      if (!merged.contains(it.key()))
        r.fail("field 'set': '" + it.key().toStdString() + "' is not a parameter of " +
               controllerInfo(id).name);
      merged[it.key()] = it.value();
    }
    s = gainsFileFromJson(merged, id, r.prefix() + ": field 'set'").settings;
  }
  if (const std::string problem = validateParameterValues(controllerInfo(id).parameters, s.values);
      !problem.empty())
    r.fail(problem);
  return s;
}

void readMove(const StepReader& r, const Context& c, ExperimentStep* s) {
  r.allowOnly({"x_m", "theta_deg", "trajectory", "shaper", "vmax", "amax", "jmax", "comment"});
  s->target[0] = r.number("x_m", 0.0, 1.0, "metres in [0, 1]");
  s->target[1] = units::radians(r.number("theta_deg", -180, 180, "degrees in [-180, 180]"));
  TrajectoryConfig& t = s->trajectory;
  parseTrajectoryKind(r.choice("trajectory", {"step", "scurve"}, "step"), &t.kind);
  parseShaperKind(r.choice("shaper", {"none", "zv", "zvd", "ei"}, "none"), &t.shaper);
  const auto pair = [&](const char* key, Vec2* limit, const char* form) {
    const QJsonValue v = r.body().value(key);
    if (v.isUndefined()) return;
    const QJsonArray a = v.toArray();
    if (!v.isArray() || a.size() != 2 || !a[0].isDouble() || !a[1].isDouble() ||
        !(a[0].toDouble() > 0) || !(a[1].toDouble() > 0))
      r.fail(std::string("field '") + key + "' must be [" + form + "], two numbers > 0");
    *limit = Vec2(a[0].toDouble(), units::radians(a[1].toDouble()));
  };
  pair("vmax", &t.limits.max_velocity, "m/s, deg/s");
  pair("amax", &t.limits.max_acceleration, "m/s2, deg/s2");
  pair("jmax", &t.limits.max_jerk, "m/s3, deg/s3");
  t.swing = shaperModelFor(c.params);
  if (const std::string_view problem = validateTrajectoryConfig(t); !problem.empty())
    r.fail(std::string(problem));
}

void readSettle(const StepReader& r, ExperimentStep* s) {
  r.allowOnly({"x_mm", "theta_deg", "swing_deg", "hold_s", "timeout_s", "on_timeout", "comment"});
  SettleCriteria& c = s->settle;
  c.x_m = 1e-3 * r.number("x_mm", 0.01, 1000, "millimetres in [0.01, 1000]", 1e3 * c.x_m);
  c.theta_rad = units::radians(
      r.number("theta_deg", 0.001, 180, "degrees in [0.001, 180]", units::degrees(c.theta_rad)));
  c.swing_rad = units::radians(
      r.number("swing_deg", 0.001, 90, "degrees in [0.001, 90]", units::degrees(c.swing_rad)));
  c.hold_s = r.number("hold_s", 0, 600, "seconds in [0, 600]", c.hold_s);
  c.timeout_s = r.number("timeout_s", 0.001, 86400, "seconds in [0.001, 86400]", c.timeout_s);
  if (c.hold_s > c.timeout_s)
    r.fail("field 'hold_s' must not exceed 'timeout_s' (the step could never end done)");
  c.abort_on_timeout = r.choice("on_timeout", {"abort", "continue"}, "abort") == "abort";
}

void readMark(const QJsonValue& v, const StepReader& step, ExperimentStep* s) {
  const std::string name = v.toString().toStdString();
  if (!v.isString() || name.empty() || name.size() >= s->label.size())
    step.fail("'mark' must be a name of 1 to " + std::to_string(s->label.size() - 1) +
              " bytes (UTF-8; as many ASCII characters)");
  std::memcpy(s->label.data(), name.data(), name.size());
}

/// The body of a step of one kind (not repeat) into s.
void readBody(const std::string& kind, const QJsonValue& v, const StepReader& step,
              const Context& c, ExperimentStep* s) {
  if (kind == "controller") {
    s->kind = StepKind::kController;
    s->controller = readController(v, step, c);
    return;
  }
  if (kind == "mark") {
    s->kind = StepKind::kMark;
    return readMark(v, step, s);
  }
  if (!v.isObject()) step.fail("'" + kind + "' must be an object, not " + jsonTypeName(v));
  const StepReader r(v.toObject(), step.prefix());
  if (kind == "move") {
    s->kind = StepKind::kMove;
    readMove(r, c, s);
  } else if (kind == "wait") {
    s->kind = StepKind::kWait;
    r.allowOnly({"s", "comment"});
    s->duration_s = r.number("s", 0, 86400, "seconds in [0, 86400]");
  } else if (kind == "settle") {
    s->kind = StepKind::kSettle;
    readSettle(r, s);
  } else if (kind == "push") {
    s->kind = StepKind::kPush;
    r.allowOnly({"axis", "rate_deg_s", "comment"});
    s->axis = r.choice("axis", {"alpha", "beta"}, "") == "beta" ? kBeta : kAlpha;
    if (!r.body().contains("axis")) r.fail("field 'axis' is missing (alpha or beta)");
    s->rate_rad_s = units::radians(r.number("rate_deg_s", -360, 360, "deg/s in [-360, 360]"));
  } else if (kind == "payload") {
    s->kind = StepKind::kPayload;
    r.allowOnly({"mass_scale", "comment"});
    s->mass_scale = r.number("mass_scale", 0.1, 10, "a scale of the nominal mass in [0.1, 10]");
  } else {
    s->kind = StepKind::kFriction;
    r.allowOnly({"on", "comment"});
    s->friction = r.boolean("on", std::nullopt);
  }
}

void readSteps(const QJsonValue& v, Context& c, int repetition, int depth, const std::string& at);

/// One step object: exactly one kind key (and an optional "comment").
void readStep(const QJsonValue& v, Context& c, int repetition, int depth) {
  const int index = c.next_file_step++;
  const std::string bare = c.where + ": step " + std::to_string(index);
  if (!v.isObject()) throw ConfigError{bare + " must be an object, not " + jsonTypeName(v)};
  const QJsonObject o = v.toObject();
  QStringList kinds;
  for (const char* k : kKinds)
    if (o.contains(k)) kinds << k;
  const QString all = QStringList(std::begin(kKinds), std::end(kKinds)).join(", ");
  if (kinds.size() != 1)
    throw ConfigError{bare + " must have exactly one of " + all.toStdString() + " (it has " +
                      (kinds.isEmpty() ? std::string("none") : kinds.join(", ").toStdString()) +
                      ")"};
  const std::string kind = kinds.front().toStdString();
  const StepReader step(o, bare + " (" + kind + ")");
  if (kind == "repeat") {
    step.allowOnly({"repeat", "steps", "comment"});
    const double count = step.number("repeat", 1, kMaxRepeat, "a whole count in [1, 1000]");
    if (count != std::floor(count)) step.fail("field 'repeat' must be a whole count in [1, 1000]");
    const int n = static_cast<int>(count);
    if (depth >= kMaxNesting) step.fail("repeat blocks nest at most 8 deep");
    const int first_inner = c.next_file_step;
    for (int pass = 0; pass < n; ++pass) {
      c.next_file_step = first_inner;  // every pass is the same steps of the file
      readSteps(o.value("steps"), c, pass, depth + 1, step.prefix());
    }
    return;
  }
  step.allowOnly({QString::fromStdString(kind), "comment"});
  ExperimentStep s;
  s.file_step = index;
  s.repetition = repetition;
  readBody(kind, o.value(QString::fromStdString(kind)), step, c, &s);
  if (c.out->size() >= kMaxUnrolledSteps)
    step.fail("the experiment unrolls to more than 100000 steps");
  c.out->push_back(s);
}

void readSteps(const QJsonValue& v, Context& c, int repetition, int depth, const std::string& at) {
  if (!v.isArray() || v.toArray().isEmpty())
    throw ConfigError{at + ": field 'steps' must be a non-empty array of steps"};
  for (const QJsonValue& step : v.toArray()) readStep(step, c, repetition, depth);
}

}  // namespace

Experiment experimentFromJson(const QJsonObject& o, const CraneParameters& params,
                              const std::string& folder, const std::string& where) {
  rejectUnknownKeys(o, {"format", "version", "name", "description", "steps", "comment"}, where);
  for (const char* text : {"name", "description", "comment"})
    if (o.contains(text) && !o.value(text).isString())
      throw ConfigError{where + ": field '" + text + "' must be a string, not " +
                        jsonTypeName(o.value(text))};
  if (o.value("format").toString() != "cranelab-experiment")
    throw ConfigError{where + ": field 'format' must be \"cranelab-experiment\""};
  const QJsonValue version = o.value("version");
  if (!version.isDouble() || version.toDouble() != kExperimentFormatVersion)
    throw ConfigError{where + ": field 'version' must be 1 (this CraneLab reads version 1)"};
  Experiment e;
  e.version = kExperimentFormatVersion;
  e.name = o.value("name").toString().toStdString();
  Context c{params, folder, where, 0, &e.steps};
  readSteps(o.value("steps"), c, 0, 0, where);
  return e;
}

std::string resolveExperimentPath(const std::string& given) {
  if (given.find('/') != std::string::npos || std::filesystem::exists(given)) return given;
  const std::string file = given.ends_with(".json") ? given : given + ".json";
  const std::string shipped = shippedFile("experiments/" + file);
  return shipped.empty() ? given : shipped;
}

std::string shippedExperimentNames() {
  namespace fs = std::filesystem;
  std::vector<std::string> names;
  const std::string folder = shippedFile("experiments");
  std::error_code ec;
  if (!folder.empty())
    for (const fs::directory_entry& e : fs::directory_iterator(folder, ec))
      if (e.path().extension() == ".json" && e.path().stem() != "experiment.schema")
        names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  std::string text;
  for (const std::string& n : names) text += (text.empty() ? "" : ", ") + n;
  return text.empty() ? "none found" : text;
}

Experiment loadExperiment(const std::string& path, const CraneParameters& params) {
  if (!std::filesystem::exists(path))
    throw ConfigError{"'" + path + "' is neither a file nor a shipped experiment (shipped: " +
                      shippedExperimentNames() + ")"};
  const QJsonObject o = readJsonObject(path);
  Experiment e =
      experimentFromJson(o, params, std::filesystem::path(path).parent_path().string(), path);
  e.path = path;
  return e;
}

}  // namespace cranelab::config
