#pragma once
// The events of a recorded run (an experiment's step starts and ends, from the side file)
// and where runs are lined up for a comparison: at their first rows, at the experiment's
// start, or at the start of one step of the experiment (a move, a push, a mark, ...). The
// same step of one experiment file in two runs is the same (step, repetition, occurrence):
// step is its index in the file, repetition its pass of the innermost repeat block and
// occurrence how many times that pair had started before (outer repeat blocks).
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace cranelab {

struct RunEvent {
  double t_s = 0.0;
  std::string event;  ///< experiment_start, experiment_end, step_start, step_end
  int step = -1;      ///< the step's index in the experiment file; -1 for experiment events
  std::string kind;   ///< the step's kind: move, wait, settle, push, ...
  int repetition = 0;
  std::string label;  ///< a mark's label
};

struct Alignment {
  enum class Kind { kFirstRow, kExperimentStart, kStepStart };
  Kind kind = Kind::kFirstRow;
  int step = -1;  ///< kStepStart: the step, its repetition and occurrence
  int repetition = 0;
  int occurrence = 0;
  std::string step_kind;  ///< for the description only
  std::string label;

  static Alignment experimentStart() { return atKind(Kind::kExperimentStart); }
  static Alignment stepStart(int step, int repetition, int occurrence, std::string step_kind,
                             std::string label = {});

  /// "the first rows", "the experiment's start", "step 3 (move) start, pass 2" (its
  /// repeat block's second pass), "..., pass 1, time 2" (an outer block's second time).
  std::string describe() const;
  static Alignment atKind(Kind k) {
    Alignment a;
    a.kind = k;
    return a;
  }
  bool operator==(const Alignment& o) const {
    return kind == o.kind && step == o.step && repetition == o.repetition &&
           occurrence == o.occurrence;
  }
};

/// The alignments a run offers, in time order: its first rows, the experiment's start when
/// it has one, then every step start.
std::vector<Alignment> alignmentsOf(std::span<const RunEvent> events);

/// When `a` happened in a run whose first row is at `first_row_t_s`; none when the run does
/// not have that event.
std::optional<double> alignmentTime(const Alignment& a, std::span<const RunEvent> events,
                                    double first_row_t_s);

/// The start of the first move step strictly after `t_s`: where the response to the move
/// in progress at t_s ends. None when no move follows.
std::optional<double> nextMoveStart(std::span<const RunEvent> events, double t_s);

}  // namespace cranelab
