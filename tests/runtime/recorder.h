#pragma once
// A LoopObserver that keeps every step's telemetry in a preallocated vector and
// can run a test's action at a chosen step, inside the loop thread.
#include <cstdint>
#include <functional>
#include <vector>

#include "runtime/loop_config.h"

namespace cranelab::test {

class Recorder final : public LoopObserver {
 public:
  explicit Recorder(std::size_t capacity = 1 << 16) { samples.reserve(capacity); }

  void onStep(const TelemetrySample& sample, const RuntimeParameters& active) override {
    if (samples.size() < samples.capacity()) samples.push_back(sample);
    if (on_step) on_step(sample, active);
  }

  std::vector<TelemetrySample> samples;
  std::function<void(const TelemetrySample&, const RuntimeParameters&)> on_step;
};

}  // namespace cranelab::test
