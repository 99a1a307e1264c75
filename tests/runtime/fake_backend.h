#pragma once
// A scripted HardwareInterface for the loop tests: constant positions, fresh
// frames until a given read, an optional read failure, a hook inside read(), and
// a record of every write. All of it runs in the loop thread; the test inspects
// the record after ControlLoop::waitUntilFinished() (the join orders it).
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "runtime/hardware_interface.h"
#include "runtime/loop_config.h"

namespace cranelab::test {

class FakeBackend final : public HardwareInterface {
 public:
  static constexpr std::uint64_t kNever = std::numeric_limits<std::uint64_t>::max();

  Vec4 position{0.2, 1.0, 0.0, 0.0};       ///< reported on every fresh frame
  std::uint64_t stale_from_read = kNever;  ///< reads with this index and later are not fresh
  std::uint64_t fresh_again_from_read = kNever;
  std::uint64_t fail_read_at = kNever;                    ///< this read returns an error
  std::function<void(std::uint64_t read_index)> on_read;  ///< called inside read()

  std::vector<Vec2> duties;  ///< one per write(), in order
  std::vector<double> write_times;
  std::vector<bool> fresh;  ///< what each read() reported
  int activations = 0;
  int deactivations = 0;
  bool active = false;

  FakeBackend() {
    duties.reserve(1 << 16);
    write_times.reserve(1 << 16);
    fresh.reserve(1 << 16);
  }

  HwResult configure() override { return HwResult::okay(); }
  HwResult activate() override {
    ++activations;
    active = true;
    return HwResult::okay();
  }
  HwResult deactivate() override {
    ++deactivations;
    active = false;
    return HwResult::okay();
  }
  HwResult cleanup() override { return HwResult::okay(); }
  HwResult read(double, double, SensorFrame* out) override {
    const std::uint64_t index = reads_++;
    if (on_read) on_read(index);
    if (index == fail_read_at) return HwResult::error("fake: serial port vanished");
    out->fresh = index < stale_from_read || index >= fresh_again_from_read;
    fresh.push_back(out->fresh);
    if (out->fresh) out->q = position;
    return HwResult::okay();
  }
  HwResult write(double t, double, const ActuatorCommand& command) override {
    duties.push_back(command.duty);
    write_times.push_back(t);
    return HwResult::okay();
  }
  std::string name() const override { return "fake"; }

 private:
  std::uint64_t reads_ = 0;
};

/// A loop that runs `steps` steps back to back (no sleeping), then ends by itself.
inline LoopConfig freeRun(std::uint64_t steps, LoopObserver* observer = nullptr) {
  LoopConfig config;
  config.timing = LoopTiming::kFreeRun;
  config.max_steps = steps;
  config.observer = observer;
  return config;
}

}  // namespace cranelab::test
