#include "recording/replay_loader.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

#include <QJsonArray>
#include <QStringList>

#include "config/gains_json.h"
#include "config/json_file.h"
#include "control/controller_registry.h"
#include "output/trajectory_csv.h"
#include "recording/recording_file.h"

namespace cranelab::recording {
namespace {

/// A numeric column's values, or nullptr when the file has no such column.
const std::vector<double>* numbers(const Recording& r, const char* name) {
  const RecordingColumn* c = r.column(name);
  return c != nullptr && !c->is_text ? &c->numbers : nullptr;
}

/// The columns every CSV of the program has, and the optional ones by either name (a
/// recording's diag_1 / a simulation's s_1; x_ref only when the reference moves).
struct Columns {
  const std::vector<double>* t;
  std::array<const std::vector<double>*, 12> state_force_duty;
  std::array<const std::vector<double>*, 2> diagnostics;
  std::array<const std::vector<double>*, 2> reference;
  const std::vector<double>* fresh;
  const RecordingColumn* controller;
  const RecordingColumn* fault;
  /// q_d' per row: the x_ref_dot, theta_ref_dot columns, or (older recordings, which have
  /// only x_ref) the central difference of x_ref; empty without x_ref.
  std::array<std::vector<double>, 2> reference_velocity;
  /// Without x_ref columns: the set-point the side file names (a simulated step's reference
  /// is its set-point), else NaN.
  Vec2 setpoint = Vec2::Constant(std::nan(""));
};

/// The side file's `parameters.xd_m, thetad_rad` (a recording's or a simulation's), or NaN.
Vec2 setpointOf(const QJsonObject& metadata) {
  const QJsonObject p = metadata["parameters"].toObject();
  if (!p["xd_m"].isDouble() || !p["thetad_rad"].isDouble()) return Vec2::Constant(std::nan(""));
  return {p["xd_m"].toDouble(), p["thetad_rad"].toDouble()};
}

/// dy/dt per row: central differences inside, one-sided at the ends (0 for a single row).
std::vector<double> centralDifference(const std::vector<double>& t, const std::vector<double>& y) {
  const std::size_t n = std::min(t.size(), y.size());
  std::vector<double> d(n, 0.0);
  for (std::size_t k = 0; n > 1 && k < n; ++k) {
    const std::size_t a = k == 0 ? 0 : k - 1, b = k + 1 == n ? k : k + 1;
    const double dt = t[b] - t[a];
    d[k] = dt > 0.0 ? (y[b] - y[a]) / dt : 0.0;
  }
  return d;
}

Columns columnsOf(const Recording& r) {
  static const char* const kCommon[] = {"x",     "theta",     "alpha",     "beta",
                                        "x_dot", "theta_dot", "alpha_dot", "beta_dot",
                                        "F_x",   "F_theta",   "U_x",       "U_theta"};
  Columns c{numbers(r, "t"),   {}, {}, {}, numbers(r, "fresh"), r.column("controller"),
            r.column("fault"), {}};
  for (std::size_t i = 0; i < c.state_force_duty.size(); ++i) {
    c.state_force_duty[i] = numbers(r, kCommon[i]);
    if (c.state_force_duty[i] == nullptr)
      throw RecordingError{"'" + r.csv_path + "': no column '" + kCommon[i] +
                           "' (not a CraneLab recording or simulation CSV)"};
  }
  if (c.t == nullptr) throw RecordingError{"'" + r.csv_path + "': no column 't'"};
  c.diagnostics = {numbers(r, "diag_1") ? numbers(r, "diag_1") : numbers(r, "s_1"),
                   numbers(r, "diag_2") ? numbers(r, "diag_2") : numbers(r, "s_2")};
  c.reference = {numbers(r, "x_ref"), numbers(r, "theta_ref")};
  c.setpoint = setpointOf(r.metadata);
  const char* const kVelocity[] = {"x_ref_dot", "theta_ref_dot"};
  for (std::size_t i = 0; i < 2; ++i) {
    if (const auto* v = numbers(r, kVelocity[i]))
      c.reference_velocity[i] = *v;
    else if (c.reference[i] != nullptr)
      c.reference_velocity[i] = centralDifference(*c.t, *c.reference[i]);
  }
  return c;
}

TelemetrySample sampleAt(const Columns& c, std::size_t row) {
  TelemetrySample s;
  s.t_s = (*c.t)[row];
  s.step = row;
  const auto v = [&](int i) { return (*c.state_force_duty[static_cast<std::size_t>(i)])[row]; };
  s.q = Vec4(v(0), v(1), v(2), v(3));
  s.qd = Vec4(v(4), v(5), v(6), v(7));
  s.force = Vec2(v(8), v(9));
  s.duty = Vec2(v(10), v(11));
  for (int i = 0; i < 2; ++i)
    if (c.diagnostics[static_cast<std::size_t>(i)] != nullptr)
      s.diagnostics[i] = (*c.diagnostics[static_cast<std::size_t>(i)])[row];
  // Without reference columns (a simulation's plain step) the reference is the set-point the
  // side file names; without that either it is not known: the plots then show no x_d (NaN),
  // rather than an invented one.
  for (int i = 0; i < 2; ++i) {
    const auto* ref = c.reference[static_cast<std::size_t>(i)];
    const auto& velocity = c.reference_velocity[static_cast<std::size_t>(i)];
    if (ref != nullptr) {
      s.reference[i] = (*ref)[row];
      s.reference_velocity[i] = row < velocity.size() ? velocity[row] : std::nan("");
    } else {
      s.reference[i] = c.setpoint[i];
      s.reference_velocity[i] = std::isnan(c.setpoint[i]) ? c.setpoint[i] : 0.0;
    }
  }
  s.setpoint = s.reference;
  s.fresh = c.fresh == nullptr || (*c.fresh)[row] != 0.0;
  if (c.controller != nullptr) s.controller = std::max(0, findController(c.controller->text(row)));
  if (c.fault != nullptr && c.fault->is_text &&
      !output::faultFromColumn(c.fault->text(row), &s.fault))
    s.fault = FaultCode::kNone;
  // Not a column: inferred (a latched fault, else driving while a duty is applied).
  if (s.fault == FaultCode::kEmergencyStop)
    s.state = LoopState::kEstopped;
  else if (s.fault != FaultCode::kNone)
    s.state = LoopState::kFault;
  else
    s.state = s.duty.isZero() ? LoopState::kIdle : LoopState::kRunning;
  return s;
}

std::string summaryOf(const Recording& r, double duration_s) {
  const QJsonObject& m = r.metadata;
  const QJsonObject p = m["parameters"].toObject();
  char line[64];
  std::snprintf(line, sizeof line, "%.1f s, %zu rows", duration_s, r.rows);
  QStringList parts;
  if (p.contains("controller")) parts << p["controller"].toString();
  if (m.contains("backend")) parts << m["backend"].toString();
  if (m.contains("started")) parts << m["started"].toString();
  parts << QString::fromUtf8(line);
  if (m.contains("experiment"))
    parts << "experiment: " + m["experiment"].toObject()["name"].toString();
  if (!r.has_side_file) parts << "no side file";
  return parts.join(", ").toStdString();
}

std::vector<RunEvent> eventsOf(const QJsonObject& metadata) {
  std::vector<RunEvent> events;
  for (const QJsonValue& v : metadata["events"].toArray()) {
    const QJsonObject e = v.toObject();
    const QString name = e["event"].toString();
    if (!name.startsWith("experiment_") && !name.startsWith("step_")) continue;
    RunEvent r;
    r.t_s = e["t"].toDouble();
    r.event = name.toStdString();
    r.step = e["step"].toInt(-1);
    r.kind = e["kind"].toString().toStdString();
    r.repetition = e["repetition"].toInt(0);
    r.label = e["label"].toString().toStdString();
    events.push_back(std::move(r));
  }
  return events;
}

/// A side file's parameter set ({"controller", "gains", ...}) as controller settings; none
/// when it names no known controller or its gains do not load (then nothing is claimed).
std::optional<ControllerSettings> settingsOf(const QJsonObject& parameters) {
  const int id = findController(parameters["controller"].toString().toStdString());
  if (id < 0 || !parameters["gains"].isObject()) return std::nullopt;
  try {
    return config::gainsFileFromJson(parameters["gains"].toObject(), static_cast<ControllerId>(id),
                                     "side file")
        .settings;
  } catch (const config::ConfigError&) {
    return std::nullopt;
  }
}

std::vector<std::pair<double, ControllerSettings>> settingsTimeline(const QJsonObject& metadata,
                                                                    double first_t_s) {
  std::vector<std::pair<double, ControllerSettings>> timeline;
  if (auto s = settingsOf(metadata["parameters"].toObject())) timeline.emplace_back(first_t_s, *s);
  for (const QJsonValue& v : metadata["events"].toArray()) {
    const QJsonObject e = v.toObject();
    if (e["event"] != "parameters") continue;
    if (auto s = settingsOf(e["detail"].toObject())) timeline.emplace_back(e["t_s"].toDouble(), *s);
  }
  std::stable_sort(timeline.begin(), timeline.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  return timeline;
}

}  // namespace

bool FileRecordingSource::open(const std::string& csv_path, ui::ReplayRun* out,
                               std::string* error) {
  try {
    const Recording r = readRecording(csv_path);
    if (r.rows == 0) throw RecordingError{"'" + csv_path + "': no rows to replay"};
    const Columns c = columnsOf(r);
    ui::ReplayRun run;
    run.path = csv_path;
    run.title = std::filesystem::path(csv_path).filename().string();
    run.samples.reserve(r.rows);
    for (std::size_t row = 0; row < r.rows; ++row) run.samples.push_back(sampleAt(c, row));
    run.summary = summaryOf(r, run.samples.back().t_s - run.samples.front().t_s);
    run.events = eventsOf(r.metadata);
    run.settings = settingsTimeline(r.metadata, run.samples.front().t_s);
    const auto experiment_start = alignmentTime(Alignment::experimentStart(), run.events, 0.0);
    run.aligned_at_experiment = experiment_start.has_value();
    run.align_t_s = experiment_start.value_or(run.samples.front().t_s);
    run.warnings = r.warnings;
    if (const RecordingColumn* names = r.column("controller"); names != nullptr && names->is_text)
      for (const std::string& name : names->labels)
        if (findController(name) < 0)
          run.warnings.push_back("unknown controller '" + name + "' (shown as " +
                                 controllerInfo(0).name + ")");
    *out = std::move(run);
    return true;
  } catch (const RecordingError& e) {
    if (error) *error = e.message;
    return false;
  }
}

}  // namespace cranelab::recording
