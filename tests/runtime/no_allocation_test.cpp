// The loop must not allocate once it runs. This binary replaces the global operator
// new with one that counts calls per thread; the loop thread's count must not move
// across thousands of steps that start, switch controllers, take new parameters,
// stop and restart. Sanitizer builds bring their own allocator: skipped there.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <thread>

#include "recorder.h"
#include "runtime/control_loop.h"
#include "sim/simulator_backend.h"

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define CRANELAB_COUNT_ALLOCATIONS 0
#else
#define CRANELAB_COUNT_ALLOCATIONS 1
#endif

namespace {
thread_local std::uint64_t t_allocations = 0;
}

#if CRANELAB_COUNT_ALLOCATIONS
void* operator new(std::size_t size) {
  ++t_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t size, std::align_val_t align) {
  ++t_allocations;
  const std::size_t a = static_cast<std::size_t>(align);
  if (void* p = std::aligned_alloc(a, (size + a - 1) / a * a)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
#endif

namespace cranelab {
namespace {

TEST(NoAllocation, TheLoopThreadAllocatesNothingWhileItRuns) {
  if (!CRANELAB_COUNT_ALLOCATIONS) GTEST_SKIP() << "allocation counting is off under sanitizers";
  SimulatorBackend sim(SimulatorConfig{});
  test::Recorder recorder(10000);
  ControlLoop* loop = nullptr;
  RuntimeParameters smc;
  smc.controller = defaultControllerSettings(findController("smc"));
  std::atomic<bool> switch_now{false}, written{false};
  std::uint64_t at_start = 0, at_end = 0;
  recorder.on_step = [&](const TelemetrySample& s, const RuntimeParameters&) {
    if (s.step == 100) at_start = t_allocations;  // after the first steps' warm-up
    if (s.step == 1000) {  // another thread writes new parameters; wait until it has
      switch_now.store(true);
      while (!written.load()) std::this_thread::yield();
    }
    if (s.step == 3000) loop->stop();
    if (s.step == 4000) loop->start();
    if (s.step == 4500) loop->emergencyStop();
    if (s.step == 4600) loop->reset();
    if (s.step == 5999) at_end = t_allocations;
  };
  LoopConfig config;
  config.timing = LoopTiming::kFreeRun;
  config.max_steps = 6000;
  config.observer = &recorder;
  ControlLoop control_loop(sim, config);
  loop = &control_loop;
  std::thread writer([&] {
    while (!switch_now.load()) std::this_thread::yield();
    control_loop.setParameters(smc);
    written.store(true);
  });
  control_loop.start();
  ASSERT_TRUE(control_loop.launch().ok());
  control_loop.waitUntilFinished();
  writer.join();
  const auto& s = recorder.samples;
  ASSERT_EQ(s.size(), 6000u);
  EXPECT_EQ(s[2500].controller, findController("smc"));  // the switch did happen
  EXPECT_EQ(s[3800].state, LoopState::kIdle);           // so did the stop ...
  EXPECT_EQ(s[4200].state, LoopState::kRunning);        // ... the restart ...
  EXPECT_EQ(s[4550].state, LoopState::kEstopped);       // ... and the e-stop
  EXPECT_EQ(at_end, at_start);
}

// The ghost crane (ghost_run.h) allocates its controllers and plant with the loop: switching
// it on, changing its controller, pushes and a stop and start allocate nothing in the loop.
TEST(NoAllocation, TheGhostCraneAllocatesNothingWhileItRuns) {
  if (!CRANELAB_COUNT_ALLOCATIONS) GTEST_SKIP() << "allocation counting is off under sanitizers";
  SimulatorBackend sim(SimulatorConfig{});
  test::Recorder recorder(6000);
  ControlLoop* loop = nullptr;
  std::uint64_t at_start = 0, at_end = 0;
  GhostSettings smc{true, defaultControllerSettings(findController("smc"))};
  GhostSettings lqr{true, defaultControllerSettings(findController("lqr"))};
  std::atomic<int> post{0};
  recorder.on_step = [&](const TelemetrySample& s, const RuntimeParameters&) {
    if (s.step == 100) at_start = t_allocations;
    if (s.step == 200 || s.step == 1500) {  // another thread posts the ghost; wait for it
      post.store(s.step == 200 ? 1 : 2);
      while (post.load() != 0) std::this_thread::yield();
    }
    if (s.step == 1000) loop->pushPayload(kAlpha, 0.35);
    if (s.step == 3000) loop->stop();
    if (s.step == 4000) loop->start();
    if (s.step == 5999) at_end = t_allocations;
  };
  LoopConfig config;
  config.timing = LoopTiming::kFreeRun;
  config.max_steps = 6000;
  config.observer = &recorder;
  ControlLoop control_loop(sim, config);
  loop = &control_loop;
  std::thread writer([&] {
    for (int done = 0; done < 2;) {
      const int which = post.load();
      if (which == 0) {
        std::this_thread::yield();
        continue;
      }
      EXPECT_TRUE(control_loop.setGhost(which == 1 ? smc : lqr, nullptr));
      ++done;
      post.store(0);
    }
  });
  control_loop.start();
  ASSERT_TRUE(control_loop.launch().ok());
  control_loop.waitUntilFinished();
  writer.join();
  const auto& s = recorder.samples;
  ASSERT_EQ(s.size(), 6000u);
  EXPECT_EQ(s[1000].ghost_controller, findController("smc"));  // the ghost ran ...
  EXPECT_EQ(s[2500].ghost_controller, findController("lqr"));  // ... switched ...
  EXPECT_TRUE(s[5000].ghost_on && !s[5000].ghost_stopped);     // ... and runs after a restart
  EXPECT_EQ(at_end, at_start);
}

TEST(NoAllocation, TheCounterSeesAllocations) {
  if (!CRANELAB_COUNT_ALLOCATIONS) GTEST_SKIP() << "allocation counting is off under sanitizers";
  const std::uint64_t before = t_allocations;
  void* p = ::operator new(64);  // a direct call: unlike a new-expression, never elided
  ::operator delete(p);
  EXPECT_EQ(t_allocations, before + 1);
}

}  // namespace
}  // namespace cranelab
