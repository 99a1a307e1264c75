#include "output/trajectory_csv.h"

#include <iterator>
#include <stdexcept>

#include <unistd.h>

#include "runtime/fault.h"

namespace cranelab::output {
namespace {
/// A stable, comma-free name for the fault column.
const char* faultColumn(FaultCode code) {
  static const char* const kNames[] = {"none",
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
  const auto i = static_cast<std::size_t>(code);
  return i < std::size(kNames) ? kNames[i] : "other";
}
}  // namespace

std::string TrajectoryCsv::header(Columns columns) {
  std::string h =
      "t,x,theta,alpha,beta,x_dot,theta_dot,alpha_dot,beta_dot,F_x,F_theta,U_x,U_theta,s_1,s_2";
  if (columns == Columns::kRealTime) h += ",loop_period_us,fault";
  return h;
}

TrajectoryCsv::TrajectoryCsv(const std::string& path, Columns columns)
    : file_(std::fopen(path.c_str(), "w")) {
  if (!file_) throw std::runtime_error("cannot write '" + path + "'");
  failed_ = std::fprintf(file_, "%s\n", header(columns).c_str()) < 0;
}

TrajectoryCsv::~TrajectoryCsv() {
  close();
}

void TrajectoryCsv::writeCommon(double t, const CraneState& x, const Vec2& f, const Vec2& u,
                                const Vec2& s) {
  const int n = std::fprintf(
      file_, "%.6f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g", t,
      x.q[0], x.q[1], x.q[2], x.q[3], x.qd[0], x.qd[1], x.qd[2], x.qd[3], f[0], f[1], u[0], u[1],
      s[0], s[1]);
  failed_ |= n < 0;
}

void TrajectoryCsv::write(const Sample& s) {
  writeCommon(s.t, s.x, s.force, s.duty, s.surface);
  failed_ |= std::fputc('\n', file_) == EOF;
}

void TrajectoryCsv::write(const TelemetrySample& s) {
  writeCommon(s.t_s, CraneState{s.q, s.qd}, s.force, s.duty, s.surface);
  // The fault column holds a stable code name, so a recording reads without the source.
  failed_ |= std::fprintf(file_, ",%.1f,%s\n", s.loop_period_us, faultColumn(s.fault)) < 0;
}

void TrajectoryCsv::flush(bool sync) {
  if (!file_) return;
  failed_ |= std::fflush(file_) != 0;
  if (sync) ::fdatasync(fileno(file_));
}

bool TrajectoryCsv::close() {
  if (!file_) return !failed_;
  failed_ |= std::fclose(file_) != 0;
  file_ = nullptr;
  return !failed_;
}

}  // namespace cranelab::output
