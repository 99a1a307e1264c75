// Speed of the core's hot paths (Google Benchmark). Figures go into README.md.
//   ./build/tests/bench/core_bench
#include <benchmark/benchmark.h>

#include "control/stability.h"
#include "sim/closed_loop_simulation.h"

namespace cranelab {
namespace {

// The GUI calls the analysis on every knob change: it must take well under 1 ms.
void BM_StabilityAnalysisIsmc(benchmark::State& state) {
  const auto model = makePlantModel(ModelKind::kPaper, CraneParameters{});
  const SlidingGains g = defaultGains(ControllerType::kIsmc);
  for (auto _ : state)
    benchmark::DoNotOptimize(analyseStability(*model, g, ControllerType::kIsmc, 0.3));
}
BENCHMARK(BM_StabilityAnalysisIsmc);

// One control-law evaluation: done once per 1 ms loop period.
void BM_ControlLaw(benchmark::State& state) {
  const auto model = makePlantModel(static_cast<ModelKind>(state.range(0)), CraneParameters{});
  const SlidingModeController ctl(*model, ControllerConfig{});
  CraneState x;
  x.q << 0.1, 0.5, 0.05, -0.03;
  x.qd << 0.1, 0.2, 0.1, -0.1;
  for (auto _ : state) benchmark::DoNotOptimize(ctl.compute(x, Vec2(0.3, 2.35), {}));
}
BENCHMARK(BM_ControlLaw)->Arg(0)->Arg(1)->ArgName("lagrange");

// The whole 30 s study (30 000 RK4 steps with the controller).
void BM_PaperStudy30s(benchmark::State& state) {
  for (auto _ : state) {
    ClosedLoopSimulation sim{SimulationConfig{}};
    benchmark::DoNotOptimize(sim.run(nullptr));
  }
}
BENCHMARK(BM_PaperStudy30s)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace cranelab

BENCHMARK_MAIN();
