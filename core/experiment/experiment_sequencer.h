#pragma once
// Runs an experiment's steps (experiment.h) inside a loop, one call per loop step, and
// reports every step's start and end as an event. The same sequencer runs in the live
// loop (core/runtime/loop_core.h, on its thread) and hence in every runner, so the
// simulate, run and GUI runs of one file give the same sequence of events.
//
// The loop hands it an ExperimentTarget, through which the steps act: switch the
// controller, plan a move, push the payload, change the simulated crane. step() and
// abort() never allocate or block (loop thread); events go to a lock-free ring that one
// other thread drains with popEvent(), sized for all of the run's events (a smaller ring,
// for tests, drops what does not fit and counts it).
#include <atomic>
#include <cstdint>

#include "experiment/experiment.h"
#include "runtime/spsc_ring.h"

namespace cranelab {

/// What the steps act on: the loop (or a test's fake).
class ExperimentTarget {
 public:
  virtual ~ExperimentTarget() = default;
  virtual void selectController(const ControllerSettings& settings, double t_s) = 0;
  /// Plans the move from where the crane is; returns when its reference reaches the target.
  virtual double planMove(const Vec2& target, const TrajectoryConfig& trajectory, double t_s) = 0;
  /// The target of the move in command: what a settle step measures against.
  virtual Vec2 moveTarget() const = 0;
  virtual void pushPayload(Coord axis, double rate_rad_s) = 0;
  /// The simulated crane's payload (scale of the nominal mass and inertia) and friction.
  virtual void setPayloadMassScale(double scale) = 0;
  virtual void setFriction(bool on) = 0;
};

struct ExperimentEvent {
  enum class Phase : std::uint8_t { kStart, kEnd };
  /// kDone: the step did what it says; kTimeout: a settle step ran out of time;
  /// kAborted: the run stopped (fault, emergency stop, stop) while the step was running.
  enum class Outcome : std::uint8_t { kDone, kTimeout, kAborted };
  double t_s = 0.0;
  int index = -1;      ///< position in Experiment::steps; -1: the experiment as a whole
  int file_step = -1;  ///< the step's index in the file (ExperimentStep::file_step)
  int repetition = 0;
  StepKind kind = StepKind::kMark;  ///< meaningless for index -1
  Phase phase = Phase::kStart;
  Outcome outcome = Outcome::kDone;
  std::array<char, 48> label{};  ///< kMark's name
  bool wholeExperiment() const { return index < 0; }
};

const char* eventOutcomeName(ExperimentEvent::Outcome outcome);  ///< "done", "timeout", "aborted"

class ExperimentSequencer {
 public:
  /// `event_capacity` 0: room for every event the plan can make (two per step and two for
  /// the experiment), so that none is ever dropped whenever the consumer drains.
  explicit ExperimentSequencer(Experiment plan, std::size_t event_capacity = 0);
  ExperimentSequencer(const ExperimentSequencer&) = delete;
  ExperimentSequencer& operator=(const ExperimentSequencer&) = delete;

  /// Loop thread, every step while the drives are on: starts the experiment at the first
  /// call, ends the steps whose end has come and starts the next ones (as many as end at
  /// once). Does nothing once finished.
  void step(double t_s, const CraneState& x, ExperimentTarget& target);
  /// Loop thread: the run stopped before the end; the running step ends "aborted".
  void abort(double t_s);

  /// Any thread.
  bool started() const { return started_.load(std::memory_order_acquire); }
  bool finished() const { return finished_.load(std::memory_order_acquire); }
  /// Finished and every step done (not aborted, no settle timeout that aborted it).
  bool succeeded() const { return finished() && !failed_.load(std::memory_order_acquire); }
  /// The step running now (index into plan().steps), -1 before and after.
  int currentIndex() const { return current_.load(std::memory_order_acquire); }
  /// The last step started (also after the end: where an aborted run stopped), -1 before.
  int lastStartedIndex() const { return last_started_.load(std::memory_order_acquire); }
  const Experiment& plan() const { return plan_; }

  /// One thread (the consumer): the next event, false when none is waiting.
  bool popEvent(ExperimentEvent* out) { return events_.pop(out); }
  std::uint64_t eventsDropped() const { return events_.dropped(); }

 private:
  /// Starts step i at t; false if it also ended at once.
  bool begin(std::size_t i, double t_s, ExperimentTarget& target);
  /// Whether the running step has come to its end at t (and with which outcome).
  bool ended(double t_s, const CraneState& x, const ExperimentTarget& target,
             ExperimentEvent::Outcome* outcome);
  void publish(int index, ExperimentEvent::Phase phase, ExperimentEvent::Outcome outcome,
               double t_s);
  void finish(double t_s, bool failed);

  const Experiment plan_;
  SpscRing<ExperimentEvent> events_;
  std::size_t next_ = 0;             ///< the step to start after the running one
  double step_started_t_s_ = 0.0;    ///< of the running step
  double step_ends_t_s_ = 0.0;       ///< kMove: the reference's end; kWait: start + duration
  double settled_since_t_s_ = -1.0;  ///< kSettle: when every tolerance was last met anew
  std::atomic<bool> started_{false};
  std::atomic<bool> finished_{false};
  std::atomic<bool> failed_{false};
  std::atomic<int> current_{-1};
  std::atomic<int> last_started_{-1};
};

}  // namespace cranelab
