// Comparing recorded runs (core/analysis/run_events.h, core/runtime/recorded_run_figures.h):
// the same step of one experiment file is found in every run that has it, a run without it
// says so, the window of a move ends where the next move starts, and a recording's figures
// are the offline comparison's figures of the same samples.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "analysis/run_events.h"
#include "runtime/recorded_run_figures.h"
#include "sim/closed_loop_simulation.h"

namespace cranelab {
namespace {

RunEvent step(const char* event, double t, int index, const char* kind, int repetition = 0) {
  RunEvent e;
  e.t_s = t;
  e.event = event;
  e.step = index;
  e.kind = kind;
  e.repetition = repetition;
  return e;
}

RunEvent experimentEvent(const char* event, double t) {
  RunEvent e;
  e.t_s = t;
  e.event = event;
  return e;
}

/// An experiment: a move, a repeat block (two passes) of a move and a push, all repeated
/// twice by an outer block, as the sequencer reports it.
std::vector<RunEvent> repeatedProtocol(double t0) {
  std::vector<RunEvent> e{experimentEvent("experiment_start", t0),
                          step("step_start", t0, 0, "move"), step("step_end", t0 + 5, 0, "move")};
  double t = t0 + 5;
  for (int outer = 0; outer < 2; ++outer)
    for (int pass = 0; pass < 2; ++pass) {
      e.push_back(step("step_start", t, 2, "move", pass));
      e.push_back(step("step_end", t + 4, 2, "move", pass));
      e.push_back(step("step_start", t + 4, 3, "push", pass));
      e.push_back(step("step_end", t + 4, 3, "push", pass));
      t += 10;
    }
  e.push_back(experimentEvent("experiment_end", t));
  return e;
}

TEST(RunEvents, EveryStepStartIsAnAlignmentFoundAgainInAnotherRunOfTheSameFile) {
  const std::vector<RunEvent> a = repeatedProtocol(1.0), b = repeatedProtocol(7.5);
  const std::vector<Alignment> offered = alignmentsOf(a);
  ASSERT_EQ(offered.size(), 2u + 1u + 8u);  // first rows, experiment start, 9 step starts
  EXPECT_EQ(offered[0].describe(), "the first rows");
  EXPECT_EQ(offered[1].describe(), "the experiment's start");
  EXPECT_EQ(offered[2].describe(), "step 0 (move) start");
  EXPECT_EQ(offered[5].describe(), "step 2 (move) start, pass 2");
  EXPECT_EQ(offered[7].describe(), "step 2 (move) start, pass 1, time 2") << "the outer block";
  EXPECT_EQ(offered[10].describe(), "step 3 (push) start, pass 2, time 2");
  for (const Alignment& k : offered) {
    const auto ta = alignmentTime(k, a, 0.0), tb = alignmentTime(k, b, 0.5);
    ASSERT_TRUE(ta && tb) << k.describe();
    if (k.kind != Alignment::Kind::kFirstRow) {
      EXPECT_DOUBLE_EQ(*tb - *ta, 6.5) << k.describe();
    }
  }
  EXPECT_DOUBLE_EQ(*alignmentTime(offered[7], a, 0.0), 1.0 + 5 + 20);
}

TEST(RunEvents, ARunWithoutTheEventHasNoTimeForIt) {
  const std::vector<RunEvent> a = repeatedProtocol(1.0);
  const Alignment missing = Alignment::stepStart(7, 0, 0, "wait");
  EXPECT_FALSE(alignmentTime(missing, a, 0.0));
  EXPECT_FALSE(alignmentTime(Alignment::experimentStart(), {}, 0.0))
      << "a run that is no experiment";
  EXPECT_EQ(*alignmentTime(Alignment{}, {}, 2.5), 2.5);
}

TEST(RunEvents, TheResponseToAMoveEndsWhereTheNextMoveStarts) {
  const std::vector<RunEvent> a = repeatedProtocol(1.0);
  EXPECT_DOUBLE_EQ(*nextMoveStart(a, 1.0), 6.0) << "strictly after: not the move itself";
  EXPECT_DOUBLE_EQ(*nextMoveStart(a, 6.0), 16.0) << "the push at 10 s is no move";
  EXPECT_FALSE(nextMoveStart(a, 36.0));
}

/// The paper's move offline, as a recording holds it.
std::vector<TelemetrySample> recordedPaperMove(std::vector<Sample>* offline) {
  SimulationConfig c;
  c.duration_s = 12.0;
  ClosedLoopSimulation sim(c);
  std::vector<TelemetrySample> rows;
  sim.run([&](const Sample& s) {
    offline->push_back(s);
    TelemetrySample t;
    t.t_s = s.t;
    t.q = s.x.q;
    t.qd = s.x.qd;
    t.force = s.force;
    t.duty = s.duty;
    t.reference = c.setpoint;
    t.fresh = true;
    rows.push_back(t);
  });
  return rows;
}

TEST(RecordedFigures, ARecordingsFiguresAreTheOfflineFiguresOfItsSamples) {
  std::vector<Sample> offline;
  const std::vector<TelemetrySample> rows = recordedPaperMove(&offline);
  const SimulationConfig c;
  const RecordedFigures r = recordedFigures(rows, -1.0, 1e9);
  ASSERT_TRUE(r.valid) << r.why;
  EXPECT_EQ(r.rows, rows.size());
  EXPECT_FALSE(r.held_rows);
  EXPECT_EQ(r.target, c.setpoint);
  EXPECT_EQ(r.start, actuated(c.initial.q));
  const RunFigures want = figuresOf(offline, actuated(c.initial.q), c.setpoint);
  EXPECT_EQ(r.figures.move.x.rise_time_s, want.move.x.rise_time_s);
  EXPECT_EQ(r.figures.move.theta.overshoot_percent, want.move.theta.overshoot_percent);
  EXPECT_EQ(r.figures.move.x.steady_state_error, want.move.x.steady_state_error);
  EXPECT_EQ(r.figures.move.alpha_settle_time_s, want.move.alpha_settle_time_s);
  EXPECT_EQ(r.figures.input_energy, want.input_energy);
  EXPECT_EQ(r.figures.max_swing_rad, want.max_swing_rad);
  EXPECT_GT(r.figures.move.x.rise_time_s, 1.0) << "a real move was measured";
}

TEST(RecordedFigures, AWindowStartsWhereTheCraneWasAndSaysHeldRows) {
  std::vector<Sample> offline;
  std::vector<TelemetrySample> rows = recordedPaperMove(&offline);
  rows[6000].fresh = false;
  const RecordedFigures r = recordedFigures(rows, 5.0, 8.0);
  ASSERT_TRUE(r.valid) << r.why;
  EXPECT_DOUBLE_EQ(r.from_t_s, rows[5000].t_s);
  EXPECT_DOUBLE_EQ(r.to_t_s, rows[8000].t_s);
  EXPECT_EQ(r.rows, 3001u);
  EXPECT_EQ(r.start, actuated(rows[5000].q));
  EXPECT_TRUE(r.held_rows);
}

TEST(RecordedFigures, NoReferenceOrTooFewRowsIsSaidNotInvented) {
  std::vector<Sample> offline;
  std::vector<TelemetrySample> rows = recordedPaperMove(&offline);
  EXPECT_FALSE(recordedFigures(rows, 100.0, 200.0).valid);
  EXPECT_EQ(recordedFigures(rows, 100.0, 200.0).why, "fewer than two rows in the window");
  for (TelemetrySample& s : rows) s.reference = Vec2::Constant(std::nan(""));
  const RecordedFigures r = recordedFigures(rows, 0.0, 1e9);
  EXPECT_FALSE(r.valid);
  EXPECT_NE(r.why.find("no reference"), std::string::npos) << r.why;
}

}  // namespace
}  // namespace cranelab
