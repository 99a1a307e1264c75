#pragma once
// Trajectory CSV files, one row per loop step, SI units and radians:
//   t,x,theta,alpha,beta,x_dot,theta_dot,alpha_dot,beta_dot,F_x,F_theta,U_x,U_theta,s_1,s_2
// `cranelab simulate` writes these columns; recordings of the real-time loop (GUI and
// `cranelab run`) add loop_period_us,fault. Row k holds the state at t_k and what is
// applied over [t_k, t_k+1). Rows are streamed, so a run that stops early keeps them.
#include <cstdio>
#include <string>

#include "runtime/telemetry_ring.h"
#include "sim/closed_loop_simulation.h"

namespace cranelab::output {

class TrajectoryCsv {
 public:
  enum class Columns { kSimulation, kRealTime };
  /// Opens (truncates) the file and writes the header; throws std::runtime_error naming the path.
  TrajectoryCsv(const std::string& path, Columns columns = Columns::kSimulation);
  ~TrajectoryCsv();
  TrajectoryCsv(const TrajectoryCsv&) = delete;
  TrajectoryCsv& operator=(const TrajectoryCsv&) = delete;

  void write(const Sample& s);
  void write(const TelemetrySample& s);  ///< the real-time columns
  /// Hands the buffered rows to the OS (and, with sync, to the disk).
  void flush(bool sync);
  /// Flushes and closes; returns false if any write failed (disk full, ...).
  bool close();
  bool failed() const { return failed_; }

  static std::string header(Columns columns);

 private:
  void writeCommon(double t, const CraneState& x, const Vec2& force, const Vec2& duty,
                   const Vec2& s);
  std::FILE* file_ = nullptr;
  bool failed_ = false;
};

}  // namespace cranelab::output
