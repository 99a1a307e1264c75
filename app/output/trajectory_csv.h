#pragma once
// The trajectory CSV of `cranelab simulate`: a header row, then one row per step,
//   t,x,theta,alpha,beta,x_dot,theta_dot,alpha_dot,beta_dot,F_x,F_theta,U_x,U_theta,s_1,s_2
// in SI units and radians; row k holds the state at t_k and the force applied over
// [t_k, t_k+1). Rows are streamed, so a run that stops early keeps what it produced.
#include <cstdio>
#include <string>

#include "sim/closed_loop_simulation.h"

namespace cranelab::output {

class TrajectoryCsv {
 public:
  /// Opens (truncates) the file; throws std::runtime_error naming the path on failure.
  explicit TrajectoryCsv(const std::string& path);
  ~TrajectoryCsv();
  TrajectoryCsv(const TrajectoryCsv&) = delete;
  TrajectoryCsv& operator=(const TrajectoryCsv&) = delete;

  void write(const Sample& s);
  /// Flushes and closes; returns false if any write failed (disk full, ...).
  bool close();

  static const char* header();

 private:
  std::FILE* file_ = nullptr;
  bool failed_ = false;
};

}  // namespace cranelab::output
