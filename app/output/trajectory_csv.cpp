#include "output/trajectory_csv.h"

#include <algorithm>
#include <cstdio>
#include <iterator>

#include "control/controller_registry.h"
#include "output/number_text.h"
#include "runtime/fault.h"

namespace cranelab::output {
namespace {
/// The fault column's names, by FaultCode (stable: recordings are read by them).
const char* const kFaultColumnNames[] = {"none",
                                         "emergency_stop",
                                         "sensor_timeout",
                                         "backend_read_error",
                                         "backend_write_error",
                                         "backend_activate_error",
                                         "backend_deactivate_error",
                                         "device_fault",
                                         "device_watchdog",
                                         "limit_switch",
                                         "swing_limit",
                                         "non_finite_measurement",
                                         "non_finite_command",
                                         "control_law_error"};
}  // namespace

const char* faultColumn(FaultCode code) {
  const auto i = static_cast<std::size_t>(code);
  return i < std::size(kFaultColumnNames) ? kFaultColumnNames[i] : "other";
}

bool faultFromColumn(std::string_view name, FaultCode* out) {
  for (std::size_t i = 0; i < std::size(kFaultColumnNames); ++i)
    if (name == kFaultColumnNames[i]) {
      *out = static_cast<FaultCode>(i);
      return true;
    }
  return false;
}

namespace {
const char* const kCommonHeader =
    "t,x,theta,alpha,beta,x_dot,theta_dot,alpha_dot,beta_dot,F_x,F_theta,U_x,U_theta";
const char* const kSlidingSignals[] = {"s_1", "s_2"};
}  // namespace

std::string TrajectoryCsv::header(Columns columns) {
  if (columns == Columns::kSimulation) return header(SimulationColumns{kSlidingSignals, false});
  return std::string(kCommonHeader) +
         ",diag_1,diag_2,loop_period_us,fault,fresh,controller,x_ref,theta_ref,x_ref_dot,theta_ref_"
         "dot";
}

std::string TrajectoryCsv::header(const SimulationColumns& columns) {
  std::string h = kCommonHeader;
  for (const char* name : columns.diagnostics) h += std::string(",") + name;
  if (columns.reference) h += ",x_ref,theta_ref,x_ref_dot,theta_ref_dot";
  return h;
}

namespace {
/// Rows are handed to the file in batches of about this many bytes (a few hundred rows).
constexpr std::size_t kBatchBytes = 64 * 1024;
}  // namespace

TrajectoryCsv::TrajectoryCsv(const std::string& path, Columns columns, RowFile::Mode mode)
    : file_(path, mode) {
  start(header(columns));
}

TrajectoryCsv::TrajectoryCsv(const std::string& path, const SimulationColumns& columns,
                             RowFile::Mode mode)
    : file_(path, mode),
      diagnostic_columns_(static_cast<int>(columns.diagnostics.size())),
      reference_columns_(columns.reference) {
  start(header(columns));
}

void TrajectoryCsv::start(const std::string& header) {
  buffer_.reserve(kBatchBytes + 512);
  buffer_ = header;
  endRow();
  flush(false);  // the header is on disk at once: even an empty recording says what it is
}

TrajectoryCsv::~TrajectoryCsv() {
  if (!closed_) file_.abandon();
}

void TrajectoryCsv::appendCommon(double t, const CraneState& x, const Vec2& f, const Vec2& u) {
  // "%.6f" and twelve ",%.9g" (number_text.h: the same text as snprintf gave).
  const double values[] = {x.q[0],  x.q[1],  x.q[2], x.q[3], x.qd[0], x.qd[1],
                           x.qd[2], x.qd[3], f[0],   f[1],   u[0],    u[1]};
  char row[kFixed6Chars + std::size(values) * (1 + kG9Chars)];
  char* end = writeFixed6(row, t);
  for (const double v : values) {
    *end++ = ',';
    end = writeG9(end, v);
  }
  buffer_.append(row, static_cast<std::size_t>(end - row));
}

void TrajectoryCsv::appendValues(const double* values, int count) {
  for (int i = 0; i < count; ++i) {
    char cell[1 + kG9Chars] = {','};
    buffer_.append(cell, static_cast<std::size_t>(writeG9(cell + 1, values[i]) - cell));
  }
}

void TrajectoryCsv::endRow() {
  buffer_ += '\n';
  ++buffered_rows_;
  if (buffer_.size() >= kBatchBytes) flush(false);
}

void TrajectoryCsv::write(const Sample& s) {
  appendCommon(s.t, s.x, s.force, s.duty);
  appendValues(s.diagnostics.data(), std::min(diagnostic_columns_, kMaxDiagnostics));
  if (reference_columns_) {
    appendValues(s.reference.position.data(), 2);
    appendValues(s.reference.velocity.data(), 2);
  }
  endRow();
}

void TrajectoryCsv::write(const TelemetrySample& s) {
  appendCommon(s.t_s, CraneState{s.q, s.qd}, s.force, s.duty);
  appendValues(s.diagnostics.data(), 2);
  // The fault column holds a stable code name, so a recording reads without the source.
  char tail[192];
  const int n = std::snprintf(tail, sizeof tail, ",%.1f,%s,%d,%s,%.9g,%.9g,%.9g,%.9g",
                              s.loop_period_us, faultColumn(s.fault), s.fresh ? 1 : 0,
                              controllerInfo(s.controller).name, s.reference[0], s.reference[1],
                              s.reference_velocity[0], s.reference_velocity[1]);
  buffer_.append(tail, static_cast<std::size_t>(std::clamp(n, 0, int(sizeof tail) - 1)));
  endRow();
}

bool TrajectoryCsv::flush(bool sync) {
  const bool ok = buffer_.empty() || file_.append(buffer_, buffered_rows_);
  buffer_.clear();  // a failed batch is dropped whole: the file keeps only whole rows
  buffered_rows_ = 0;
  return (sync ? file_.sync() : true) && ok;
}

bool TrajectoryCsv::close() {
  if (closed_) return !failed();
  flush(false);
  closed_ = true;
  return file_.commit();
}

}  // namespace cranelab::output
