#include "runtime/control_loop.h"

#include <cmath>

#include "runtime/realtime_clock.h"

namespace cranelab {
namespace {
constexpr std::uint64_t kCpuTimeEverySteps = 128;  // clock_gettime(THREAD_CPUTIME) is a syscall
}

ControlLoop::ControlLoop(HardwareInterface& hw, const LoopConfig& config,
                         const RuntimeParameters& initial)
    : hw_(hw),
      config_(config),
      nominal_(makePlantModel(config.nominal_model, config.nominal_params)),
      parameters_(initial),
      core_(hw, config, initial),
      telemetry_(config.telemetry_capacity) {}

ControlLoop::~ControlLoop() {
  shutdown();
}

std::uint64_t ControlLoop::setParameters(const RuntimeParameters& parameters) {
  if (!validateRuntimeParameters(parameters).empty()) return 0;
  RuntimeParameters prepared = parameters;
  // The controller's derived data (e.g. an LQR gain) is computed here, off the loop.
  if (!prepareController(*nominal_, &prepared.controller, prepared.setpoint).empty()) return 0;
  // A ghost whose controller is prepared for a target (the LQR) follows the new set-point.
  if (const GhostSettings ghost = core_.ghostSettings(); ghost.enabled)
    postGhost(ghost, prepared.setpoint);
  return parameters_.write(prepared);
}

bool ControlLoop::setGhost(const GhostSettings& ghost, std::string* error) {
  const std::string problem = postGhost(ghost, parameters_.latest().setpoint);
  if (error != nullptr) *error = problem;
  return problem.empty();
}

std::string ControlLoop::postGhost(const GhostSettings& ghost, const Vec2& target) {
  if (!ghost.enabled && !core_.ghostAvailable()) return {};  // off is off everywhere
  if (!core_.ghostAvailable())
    return "the ghost crane runs on the simulator only, not on " + hw_.name();
  GhostSettings prepared = ghost;
  if (prepared.enabled)
    if (std::string problem = prepareController(*nominal_, &prepared.controller, target);
        !problem.empty())
      return "ghost " + problem;
  // Unchanged settings are not posted: each posting restarts the ghost at the main crane.
  if (!(prepared == core_.ghostSettings())) core_.postGhost(prepared);
  return {};
}

HwResult ControlLoop::launch() {
  std::lock_guard<std::mutex> lock(lifecycle_mutex_);
  if (worker_.joinable()) return HwResult::error("the control loop is already running");
  const std::string problem = validateRuntimeParameters(parameters_.latest());
  if (!problem.empty()) return HwResult::error("invalid parameters: " + problem);
  if (!configured_) {
    HwResult result = hw_.configure();
    if (!result.ok()) return result;
    configured_ = true;
  }
  quit_.store(false, std::memory_order_release);
  worker_running_.store(true, std::memory_order_release);
  worker_ = std::thread(&ControlLoop::run, this);
  return HwResult::okay();
}

void ControlLoop::shutdown() {
  quit_.store(true, std::memory_order_release);
  waitUntilFinished();
  std::lock_guard<std::mutex> lock(lifecycle_mutex_);
  if (configured_) hw_.cleanup();
  configured_ = false;
}

void ControlLoop::waitUntilFinished() {
  std::lock_guard<std::mutex> lock(lifecycle_mutex_);
  if (worker_.joinable()) worker_.join();
}

void ControlLoop::run() {
  loop_status_ = LoopStatus{};
  loop_status_.realtime_priority =
      config_.realtime_priority > 0 && trySetRealtimePriority(config_.realtime_priority);
  const bool paced = config_.timing == LoopTiming::kRealTime;
  const std::int64_t period_ns = std::llround(config_.period_s * 1e9);
  std::int64_t deadline_ns = monotonicNowNs();
  std::int64_t previous_wake_ns = deadline_ns;
  std::uint64_t grid_index = 0;  // which deadline this step runs on: t = index * period
  double previous_t_s = 0.0;
  std::uint64_t previous_index = 0;
  core_.begin(0.0);
  for (std::uint64_t step = 0; !quit_.load(std::memory_order_acquire); ++step) {
    if (config_.max_steps != 0 && step >= config_.max_steps) break;
    if (paced) sleepUntilNs(deadline_ns);
    const std::int64_t wake_ns = monotonicNowNs();
    const double t_s = static_cast<double>(grid_index) * config_.period_s;
    // Periods elapsed times the period: exactly T for a step on the next deadline (t_s -
    // previous_t_s differs from T in the last bits, which the simulator would integrate).
    const double dt_s = step == 0
                            ? config_.period_s
                            : static_cast<double>(grid_index - previous_index) * config_.period_s;
    const std::uint32_t commands = core_.step(t_s, dt_s, parameters_, commands_);
    loop_time_s_ = t_s;
    afterStep(step, step == 0 ? 0 : wake_ns - previous_wake_ns, commands);
    execution_histogram_.record(monotonicNowNs() - wake_ns);
    previous_t_s = t_s;
    previous_index = grid_index;
    previous_wake_ns = wake_ns;
    ++grid_index;
    if (paced) deadline_ns = skipMissedDeadlines(deadline_ns + period_ns, period_ns, &grid_index);
  }
  core_.end(previous_t_s + config_.period_s, config_.period_s);
  loop_status_.thread_cpu_s = threadCpuSeconds();
  publishStatus(loop_status_.steps, true);
  worker_running_.store(false, std::memory_order_release);
}

std::int64_t ControlLoop::skipMissedDeadlines(std::int64_t deadline_ns, std::int64_t period_ns,
                                              std::uint64_t* grid_index) {
  const std::int64_t now_ns = monotonicNowNs();
  if (now_ns < deadline_ns) return deadline_ns;
  const std::int64_t missed = (now_ns - deadline_ns) / period_ns + 1;
  ++loop_status_.overruns;
  loop_status_.skipped_periods += static_cast<std::uint64_t>(missed);
  *grid_index += static_cast<std::uint64_t>(missed);
  return deadline_ns + missed * period_ns;
}

void ControlLoop::afterStep(std::uint64_t step, std::int64_t period_ns, std::uint32_t commands) {
  if (commands & kCommandClearStatistics) {
    period_histogram_.clear();
    execution_histogram_.clear();
    loop_status_.overruns = 0;
    loop_status_.skipped_periods = 0;
  }
  if (step > 0) period_histogram_.record(period_ns);
  TelemetrySample sample = core_.sample();
  sample.step = step;
  sample.loop_period_us = static_cast<float>(static_cast<double>(period_ns) / 1000.0);
  if (config_.telemetry_decimation <= 1 || step % config_.telemetry_decimation == 0) {
    const bool wait =
        config_.free_run_waits_for_telemetry && config_.timing == LoopTiming::kFreeRun;
    if (wait)
      while (telemetry_.full() && !quit_.load(std::memory_order_acquire)) std::this_thread::yield();
    telemetry_.push(sample);
  }
  if (config_.observer != nullptr) config_.observer->onStep(sample, parameters_.current());
  if (step % kCpuTimeEverySteps == 0) loop_status_.thread_cpu_s = threadCpuSeconds();
  publishStatus(step + 1, false);
}

void ControlLoop::publishStatus(std::uint64_t steps, bool blocking) {
  loop_status_.steps = steps;
  loop_status_.t_s = loop_time_s_;
  core_.fillStatus(&loop_status_);
  std::unique_lock<std::mutex> lock(status_mutex_, std::defer_lock);
  if (blocking) {
    lock.lock();  // after the last step only: the loop is over
  } else if (!lock.try_lock()) {
    return;  // a reader holds it: publish on the next step instead
  }
  published_ = loop_status_;
}

LoopStatus ControlLoop::status() const {
  LoopStatus status;
  {
    std::lock_guard<std::mutex> lock(status_mutex_);
    status = published_;
  }
  status.period = period_histogram_.summary();
  status.execution = execution_histogram_.summary();
  status.telemetry_dropped = telemetry_.dropped();
  status.worker_running = worker_running_.load(std::memory_order_acquire);
  return status;
}

}  // namespace cranelab
