#pragma once
// How the control loop runs: period, pacing, nominal model, estimator, telemetry.
// Fixed for the lifetime of a ControlLoop; what may change during a run is in
// RuntimeParameters (parameter_exchange.h).
#include <cstddef>
#include <cstdint>

#include "dynamics/crane_parameters.h"
#include "dynamics/plant_model.h"
#include "runtime/parameter_exchange.h"
#include "runtime/state_estimator.h"
#include "runtime/telemetry_ring.h"
#include "runtime/velocity_source.h"

namespace cranelab {
class ExperimentSequencer;
}

namespace cranelab {

enum class LoopTiming {
  kRealTime,  ///< one step per period on an absolute monotonic schedule
  kFreeRun    ///< steps back to back, no sleeping; loop time still advances by period_s
};

/// Sees every step from inside the loop thread (tests, recorders). It must obey the
/// loop's rules: no blocking, no allocation, no logging.
class LoopObserver {
 public:
  virtual ~LoopObserver() = default;
  virtual void onStep(const TelemetrySample& sample, const RuntimeParameters& active) = 0;
};

struct LoopConfig {
  double period_s = 0.001;
  LoopTiming timing = LoopTiming::kRealTime;
  /// The worker ends by itself after this many steps (0 = run until shutdown()).
  std::uint64_t max_steps = 0;
  /// stop(): the controller's duty is scaled from 1 to 0 over this time, then the drives go off.
  double stop_ramp_s = 0.5;
  /// A controller switch while driving: the force left over after the incoming
  /// controller's bumpless start is ramped out over this time (0 = a step).
  double switch_transfer_s = 0.2;
  /// The controller's nominal model (never with friction: paper, Section 4.1).
  ModelKind nominal_model = ModelKind::kPaper;
  CraneParameters nominal_params;
  EstimatorConfig estimator;
  /// Ideal sensing: when set, its velocities replace the estimator's (not owned).
  const VelocitySource* velocity_source = nullptr;
  std::size_t telemetry_capacity = 1u << 14;  ///< rounded up to a power of two
  std::uint32_t telemetry_decimation = 1;     ///< push every N-th step
  /// Free-run only: when the telemetry ring is full, wait for the consumer instead of
  /// dropping the sample (batch runs that record every step). Needs a consumer that
  /// drains the ring; ignored in real time, where the loop never waits.
  bool free_run_waits_for_telemetry = false;
  /// SCHED_FIFO priority for the loop thread (1..99); 0 keeps the default scheduler.
  int realtime_priority = 0;
  LoopObserver* observer = nullptr;  ///< not owned; called every step
  /// An experiment the loop runs while its drives are on (not owned; outlives the loop).
  /// It starts at the first controlling step, acts through the loop (controller, moves,
  /// and on a simulated backend pushes and payload/friction changes) and is aborted when
  /// the drives stop before its end (stop, fault, emergency stop). At its end the loop
  /// stops as on stop(): the duty ramps to zero, then the drives go off.
  ExperimentSequencer* experiment = nullptr;
  /// The drives start at the first position, as if start() had been posted before launch
  /// (batch runs on the simulator: no idle steps before the run), and only that once.
  bool start_at_launch = false;
};

}  // namespace cranelab
