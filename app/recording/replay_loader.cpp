#include "recording/replay_loader.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <QJsonArray>
#include <QStringList>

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
};

Columns columnsOf(const Recording& r) {
  static const char* const kCommon[] = {"x",     "theta",     "alpha",     "beta",
                                        "x_dot", "theta_dot", "alpha_dot", "beta_dot",
                                        "F_x",   "F_theta",   "U_x",       "U_theta"};
  Columns c{numbers(r, "t"),  {}, {}, {}, numbers(r, "fresh"), r.column("controller"),
            r.column("fault")};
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
  // Without reference columns (a simulation's plain step) the reference is not known per
  // row: the plots then show no x_d (NaN), rather than an invented one.
  for (int i = 0; i < 2; ++i) {
    const auto* ref = c.reference[static_cast<std::size_t>(i)];
    s.reference[i] = ref != nullptr ? (*ref)[row] : std::nan("");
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

std::vector<std::pair<double, std::string>> marksOf(const QJsonObject& metadata) {
  std::vector<std::pair<double, std::string>> marks;
  for (const QJsonValue& v : metadata["events"].toArray()) {
    const QJsonObject e = v.toObject();
    if (e["event"] != "step_end") continue;
    const QString label = e.contains("label") ? " " + e["label"].toString() : QString();
    marks.emplace_back(e["t"].toDouble(),
                       QString("step %1 %2%3 %4")
                           .arg(e["step"].toInt())
                           .arg(e["kind"].toString(), label, e["outcome"].toString())
                           .toStdString());
  }
  return marks;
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
    run.marks = marksOf(r.metadata);
    run.align_t_s = run.samples.front().t_s;
    for (const QJsonValue& v : r.metadata["events"].toArray())
      if (v.toObject()["event"] == "experiment_start") {
        run.align_t_s = v.toObject()["t"].toDouble();
        run.aligned_at_experiment = true;
        break;
      }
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
