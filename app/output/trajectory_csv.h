#pragma once
// Trajectory CSV files, one row per loop step, SI units and radians:
//   t,x,theta,alpha,beta,x_dot,theta_dot,alpha_dot,beta_dot,F_x,F_theta,U_x,U_theta
// then, from `cranelab simulate`, the controller's diagnostic signals by name (SMC and
// ISMC: s_1,s_2; none for `none`), and x_ref,theta_ref,x_ref_dot,theta_ref_dot (q_d(t) and
// q_d'(t)) when the reference moves (an S-curve or a shaper; a step's reference is the
// set-point). Recordings of
// the real-time loop (GUI and `cranelab run`), where the controller may change during
// the run, have two diagnostic columns diag_1,diag_2 (what they are for each
// controller is in the side file) and then loop_period_us,fault,fresh,controller,
// x_ref,theta_ref,x_ref_dot,theta_ref_dot (fresh: 1 measured, 0 held after a lost link; see
// TelemetrySample::fresh; controller: its name). Row k holds the state at t_k and what is
// applied over [t_k, t_k+1). Rows are formatted into a buffer and handed to a RowFile in
// whole lines, so the file holds whole rows only, even when the disk fills up.
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "output/row_file.h"
#include "runtime/telemetry_ring.h"
#include "sim/closed_loop_simulation.h"

namespace cranelab::output {

/// The recording's `fault` column: a stable, comma-free name per FaultCode ("none",
/// "emergency_stop", ...; "other" beyond the list), and back (false for an unknown name).
const char* faultColumn(FaultCode code);
bool faultFromColumn(std::string_view name, FaultCode* out);

/// The columns of a simulation's file after U_theta.
struct SimulationColumns {
  std::span<const char* const> diagnostics;  ///< the controller's signal names
  bool reference = false;                    ///< x_ref,theta_ref,x_ref_dot,theta_ref_dot
};

class TrajectoryCsv {
 public:
  enum class Columns { kSimulation, kRealTime };
  /// Creates the file and writes the header; throws WriteError naming the path and reason.
  /// kSimulation without a SimulationColumns: an SMC/ISMC run (s_1,s_2, no reference).
  TrajectoryCsv(const std::string& path, Columns columns = Columns::kSimulation,
                RowFile::Mode mode = RowFile::Mode::kInPlace);
  TrajectoryCsv(const std::string& path, const SimulationColumns& columns,
                RowFile::Mode mode = RowFile::Mode::kInPlace);
  ~TrajectoryCsv();  ///< abandons an uncommitted kViaTemporary file
  TrajectoryCsv(const TrajectoryCsv&) = delete;
  TrajectoryCsv& operator=(const TrajectoryCsv&) = delete;

  void write(const Sample& s);
  void write(const TelemetrySample& s);  ///< the real-time columns
  /// Hands the buffered rows to the OS (and, with sync, to the disk). False once failed.
  bool flush(bool sync);
  /// Flushes, syncs and closes (renaming a kViaTemporary file); false if anything failed.
  bool close();
  bool failed() const { return file_.failed(); }
  /// "cannot write 'PATH': REASON" once failed.
  const std::string& error() const { return file_.error(); }
  /// Data rows on disk, whole (the header not counted).
  std::uint64_t rowsWritten() const { return file_.rows() > 0 ? file_.rows() - 1 : 0; }

  static std::string header(Columns columns);
  static std::string header(const SimulationColumns& columns);

 private:
  void start(const std::string& header);
  void appendCommon(double t, const CraneState& x, const Vec2& force, const Vec2& duty);
  void appendValues(const double* values, int count);
  void endRow();
  RowFile file_;
  std::string buffer_;
  std::uint64_t buffered_rows_ = 0;
  int diagnostic_columns_ = 2;
  bool reference_columns_ = false;
  bool closed_ = false;
};

}  // namespace cranelab::output
