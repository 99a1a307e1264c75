#pragma once
// The real-time control loop: one worker thread running LoopCore::step
// (read -> estimate -> control -> safety -> write) every period.
//
// Timing (LoopTiming::kRealTime): an absolute schedule on CLOCK_MONOTONIC,
// deadline_k = start + k period, slept to with clock_nanosleep(TIMER_ABSTIME) and
// never re-based on the wake-up time, so jitter does not accumulate. A step that
// ends after the next deadline is an overrun: it is counted and the missed
// deadlines are skipped (the next step runs on the next future deadline, its loop
// time jumps by the skipped periods). kFreeRun runs the steps back to back for
// batch work with the simulator; loop time still advances by period_s per step.
//
// Threads: launch(), shutdown(), waitUntilFinished() from one controlling thread;
// the commands, setParameters(), parameters() and status() from any thread, none of
// which ever blocks the loop (atomic command word, RealtimeExchange, try_lock-ed
// status publication). telemetry() has exactly one consumer thread.
//
// Typical use:
//   SimulatorBackend sim(sim_config);
//   ControlLoop loop(sim, loop_config, parameters);
//   loop.launch();   // configure(): sensors live, drives off (state idle)
//   loop.start();    // activate(): drives on, controller in command
//   ... loop.status(), loop.telemetry().pop(&sample), loop.setParameters(p) ...
//   loop.stop();     // ramp to zero, deactivate (state idle)
//   loop.shutdown(); // end the worker, cleanup()
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "runtime/duration_histogram.h"
#include "runtime/hardware_interface.h"
#include "runtime/loop_config.h"
#include "runtime/loop_core.h"
#include "runtime/loop_status.h"
#include "runtime/parameter_exchange.h"
#include "runtime/telemetry_ring.h"

namespace cranelab {

class ControlLoop {
 public:
  /// The backend must outlive the loop. Nothing runs until launch().
  ControlLoop(HardwareInterface& hw, const LoopConfig& config,
              const RuntimeParameters& initial = {});
  ~ControlLoop();  ///< shutdown()
  ControlLoop(const ControlLoop&) = delete;
  ControlLoop& operator=(const ControlLoop&) = delete;

  /// configure()s the backend (once) and starts the worker; the drives stay off.
  /// Fails without starting when the initial parameters are invalid.
  HwResult launch();
  /// Ends the worker (drives off at once, no ramp: call stop() first for a gentle
  /// stop) and cleanup()s the backend. Idempotent.
  void shutdown();
  /// Blocks until the worker has ended by itself (LoopConfig::max_steps) or by shutdown().
  void waitUntilFinished();

  // Commands: any thread, never block; taken by the loop within one step. Posted
  // before launch() they are taken by the first step.
  void start() { post(kCommandStart); }  ///< idle -> running (activates the drives)
  void stop() { post(kCommandStop); }    ///< running -> stopping -> idle
  /// idle/fault/estopped -> idle: clears the latch, resets integral and estimator.
  /// Ignored while running or stopping.
  void reset() { post(kCommandReset); }
  void emergencyStop() { post(kCommandEmergencyStop); }  ///< zero duty this step, latched
  /// Any thread, while the drives are off: the experiment the next run executes (nullptr:
  /// none). The loop may still hold the previous one for a step: the caller keeps both
  /// alive until the loop is gone (LoopConfig::experiment says how the loop runs it).
  void setExperiment(ExperimentSequencer* experiment) { core_.setExperiment(experiment); }
  void clearStatistics() { post(kCommandClearStatistics); }

  /// Any thread: a new parameter set, applied whole at the start of a coming step.
  /// Returns its version (see LoopStatus::parameter_version), or 0 when the set is
  /// refused by validateRuntimeParameters() or prepareController() (nothing changes then).
  std::uint64_t setParameters(const RuntimeParameters& parameters);
  /// Any thread: the ghost crane's settings (ghost_run.h) from a coming step, its controller
  /// prepared here for the newest set-point. False, with the reason, on a backend that is not
  /// a simulation or for settings its controller refuses (nothing changes then).
  bool setGhost(const GhostSettings& ghost, std::string* error);
  GhostSettings ghost() const { return core_.ghostSettings(); }
  /// Any thread: a push on the simulated payload's swing (and the ghost's) at the next step.
  void pushPayload(Coord axis, double delta_rad_per_s) {
    core_.requestSwingImpulse(axis, delta_rad_per_s);
  }
  /// Any thread: the newest parameter set written.
  RuntimeParameters parameters() const { return parameters_.latest(); }
  /// Any thread: a snapshot of the state, fault and statistics.
  LoopStatus status() const;
  /// The single consumer's end of the telemetry ring.
  TelemetryRing& telemetry() { return telemetry_; }
  const LoopConfig& config() const { return config_; }

 private:
  void post(std::uint32_t command) { commands_.fetch_or(command, std::memory_order_acq_rel); }
  /// Prepares the ghost's controller for `target` and posts it; empty, or why not.
  std::string postGhost(const GhostSettings& ghost, const Vec2& target);
  void run();
  void afterStep(std::uint64_t step, std::int64_t period_ns, std::uint32_t commands);
  void publishStatus(std::uint64_t step, bool blocking);
  std::int64_t skipMissedDeadlines(std::int64_t deadline_ns, std::int64_t period_ns,
                                   std::uint64_t* grid_index);

  HardwareInterface& hw_;
  const LoopConfig config_;
  const std::unique_ptr<PlantModel> nominal_;  ///< for preparing parameter sets, off the loop
  ParameterExchange parameters_;
  std::atomic<std::uint32_t> commands_{0};
  LoopCore core_;  ///< touched only by the worker while it runs
  TelemetryRing telemetry_;
  DurationHistogram period_histogram_;
  DurationHistogram execution_histogram_;

  // Loop-thread bookkeeping, copied into the published status.
  LoopStatus loop_status_;
  double loop_time_s_ = 0.0;

  mutable std::mutex status_mutex_;  ///< the loop only try_locks it
  LoopStatus published_;
  std::atomic<bool> worker_running_{false};
  std::atomic<bool> quit_{false};

  std::mutex lifecycle_mutex_;  ///< launch / shutdown / wait, never the loop
  std::thread worker_;
  bool configured_ = false;
};

}  // namespace cranelab
