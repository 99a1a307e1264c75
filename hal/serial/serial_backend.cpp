#include "serial_backend.h"

#include <QThread>
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <mutex>
#include <thread>

#include <unistd.h>

#include "protocol/encoder_scale.h"
#include "protocol/frames.h"
#include "runtime/realtime_clock.h"
#include "serial_port_worker.h"

namespace cranelab {

SerialBackend::SerialBackend(SerialBackendConfig config)
    : config_(std::move(config)),
      name_("serial:" + config_.port),
      shared_(std::make_shared<SerialLinkShared>()) {}

SerialBackend::~SerialBackend() {
  cleanup();
}

HwResult SerialBackend::configure() {
  if (configured_) return HwResult::error("configure() called twice; call cleanup() first");
  if (!shared_->wakeup.valid()) return HwResult::error("cannot create an eventfd for " + name_);
  thread_ = std::make_unique<QThread>();
  thread_->setObjectName("serial-port");
  worker_ = new SerialPortWorker(shared_, config_);
  worker_->moveToThread(thread_.get());
  // The worker dies on its own thread once its event loop has ended.
  QObject::connect(thread_.get(), &QThread::finished, worker_, &QObject::deleteLater);
  shared_->setState(LinkState::kHandshaking, "starting");
  thread_->start(QThread::TimeCriticalPriority);
  QMetaObject::invokeMethod(worker_, &SerialPortWorker::start, Qt::QueuedConnection);
  const HwResult result = waitForHandshake();
  if (!result.ok()) {
    stopPortThread();
    return result;
  }
  configured_ = true;
  link_up_ = false;
  command_write_gaps_.clear();  // this session's stream only
  last_direct_write_ns_ = 0;
  return HwResult::okay();
}

HwResult SerialBackend::waitForHandshake() {
  using namespace std::chrono;
  // The worker decides about the handshake itself; this bound only covers a port
  // thread that does not get to run at all.
  const auto deadline = steady_clock::now() + milliseconds(config_.handshake_timeout_ms + 2000);
  while (steady_clock::now() < deadline) {
    const LinkState state = linkState();
    if (state == LinkState::kConnected) return HwResult::okay();
    if (state == LinkState::kFailed) return HwResult::error(linkReason());
    std::this_thread::sleep_for(milliseconds(1));
  }
  return HwResult::error("serial port " + config_.port + ": the port thread did not respond");
}

HwResult SerialBackend::activate() {
  if (!configured_) return HwResult::error("activate() before configure() on " + name_);
  if (linkState() != LinkState::kConnected) return linkError();
  active_ = true;
  // Only a Fault frame that arrives from now on stops this run (read()).
  faults_at_activate_ = shared_->faults_received.load(std::memory_order_acquire);
  return HwResult::okay();
}

HwResult SerialBackend::deactivate() {
  if (active_) queueCommand(ActuatorCommand{});
  active_ = false;
  return HwResult::okay();
}

HwResult SerialBackend::cleanup() {
  deactivate();
  stopPortThread();
  configured_ = false;
  return HwResult::okay();
}

void SerialBackend::stopPortThread() {
  if (!thread_) return;
  QMetaObject::invokeMethod(worker_, &SerialPortWorker::shutdown, Qt::QueuedConnection);
  if (!thread_->wait(QDeadlineTimer(config_.shutdown_timeout_ms))) {
    thread_->quit();
    if (!thread_->wait(QDeadlineTimer(config_.shutdown_timeout_ms))) {
      // Never terminate(): a thread killed inside I/O can leave the port locked.
      // Leak the thread (and with it the worker) instead; shared_ stays valid.
      qWarning("SerialBackend: the port thread of %s did not stop", config_.port.c_str());
      (void)thread_.release();
      worker_ = nullptr;
      return;
    }
  }
  thread_.reset();
  worker_ = nullptr;  // deleted by deleteLater when the thread finished
  // Nothing of this session may leak into the next configure(): no stale sensor
  // frame reported as fresh, no old command sent. Safe: the port thread has ended.
  QueuedCommand stale;
  while (shared_->commands.pop(&stale)) {
  }
  shared_->sensor.take();
  shared_->state.store(LinkState::kIdle, std::memory_order_release);
}

HwResult SerialBackend::read(double, double dt, SensorFrame* out) {
  if (!configured_) return HwResult::error("read() before configure() on " + name_);
  if (linkState() != LinkState::kConnected) {
    link_up_ = false;
    return linkError();
  }
  // A Fault frame while the drives are on stops the run with the device's code
  // (docs/serial-protocol.md 4.6); with them off the device's state is already safe.
  if (active_ && shared_->faults_received.load(std::memory_order_acquire) != faults_at_activate_)
    return deviceFaultError();
  const bool fresh = shared_->sensor.take();
  *out = shared_->sensor.front();
  out->fresh = fresh;
  if (dt > 0.0) period_s_ = std::min(period_s_, dt);
  if (fresh || !link_up_) {
    // After configure() or a reconnect, the silence is counted from this read().
    silence_s_ = 0.0;
    link_up_ = true;
    return HwResult::okay();
  }
  // Silence is counted in reads of at most one period each: when the whole host stalls
  // (the port thread too), the frames wait in the OS and are not lost.
  silence_s_ += std::min(dt, period_s_);
  // The margin keeps 100 sums of 1 ms from reading as "more than 100 ms" by rounding.
  if (config_.stale_timeout_s > 0 && silence_s_ > config_.stale_timeout_s + 1e-9)
    return staleError(silence_s_);
  return HwResult::okay();
}

HwResult SerialBackend::write(double, double, const ActuatorCommand& command) {
  if (!configured_) return HwResult::error("write() before configure() on " + name_);
  if (linkState() != LinkState::kConnected) return linkError();
  // Drives off (configured, not active): the loop still writes every step, and zero
  // duties keep the device's 50 ms watchdog fed, so its flag is clear at start().
  queueCommand(active_ ? command : ActuatorCommand{});
  return HwResult::okay();
}

void SerialBackend::queueCommand(const ActuatorCommand& command) {
  const QueuedCommand queued{command_sequence_++, protocol::dutyToWire(command.duty[0]),
                             protocol::dutyToWire(command.duty[1])};
  if (writeDirectly(queued)) return;
  last_direct_write_ns_ = 0;  // the port thread's write is not timed: the series restarts
  // A full ring means the port thread has not run for 64 ms: the command is
  // dropped (counted by the ring) and the device's watchdog takes over.
  if (shared_->commands.push(queued)) shared_->wakeup.signal();
}

bool SerialBackend::writeDirectly(const QueuedCommand& c) {
  std::unique_lock<std::mutex> lock(shared_->direct_write_mutex, std::try_to_lock);
  if (!lock.owns_lock() || shared_->direct_fd < 0) return false;
  protocol::WireBuffer wire{};
  const std::size_t n =
      protocol::encodeFrame(protocol::CommandFrame{c.sequence, {c.duty_x, c.duty_theta}}, wire);
  const std::int64_t now_ns = monotonicNowNs();
  const ssize_t written = ::write(shared_->direct_fd, wire.data(), n);
  if (written == static_cast<ssize_t>(n)) {
    recordWriteGap(now_ns);
    shared_->frames_sent.fetch_add(1, std::memory_order_relaxed);
    shared_->commands_written_by_loop.fetch_add(1, std::memory_order_relaxed);
    return true;
  }
  if (written >= 0 || errno == EAGAIN || errno == EWOULDBLOCK) {
    // The OS's buffer is full: a device that does not read. The command is dropped (a part
    // written is a corrupted frame the device's decoder discards) and its watchdog takes
    // over, as with a full backlog on the port thread.
    shared_->writes_would_block.fetch_add(1, std::memory_order_relaxed);
    shared_->commands_dropped.fetch_add(1, std::memory_order_relaxed);
    return true;
  }
  return false;  // an error: the port thread's write meets it too, and handles it
}

void SerialBackend::recordWriteGap(std::int64_t now_ns) {
  if (last_direct_write_ns_ != 0) command_write_gaps_.record(now_ns - last_direct_write_ns_);
  last_direct_write_ns_ = now_ns;
}

Vec4 SerialBackend::encoderResolution() const {
  const std::array<double, 4> c = protocol::kEncoderScaleV1.countSize();
  return {c[0], c[1], c[2], c[3]};
}

LinkCounters SerialBackend::counters() const {
  LinkCounters c;
  c.frames_received = shared_->frames_received.load(std::memory_order_relaxed);
  c.frames_lost = shared_->frames_lost.load(std::memory_order_relaxed);
  c.frames_repeated = shared_->frames_repeated.load(std::memory_order_relaxed);
  c.frames_corrupted = shared_->frames_corrupted.load(std::memory_order_relaxed);
  c.frames_resynced = shared_->frames_resynced.load(std::memory_order_relaxed);
  c.frames_sent = shared_->frames_sent.load(std::memory_order_relaxed);
  return c;
}

std::string SerialBackend::linkReason() const {
  std::lock_guard<std::mutex> lock(shared_->reason_mutex);
  return shared_->reason;
}

std::uint64_t SerialBackend::commandsWrittenByLoop() const {
  return shared_->commands_written_by_loop.load(std::memory_order_relaxed);
}

std::uint64_t SerialBackend::commandsDropped() const {
  return shared_->commands.dropped() + shared_->commands_dropped.load(std::memory_order_relaxed);
}

std::uint64_t SerialBackend::sequenceResyncs() const {
  return shared_->frames_resynced.load(std::memory_order_relaxed);
}

bool SerialBackend::portThreadRealtime() const {
  return shared_->realtime.load(std::memory_order_acquire);
}

std::uint64_t SerialBackend::faultsReceived() const {
  return shared_->faults_received.load(std::memory_order_relaxed);
}

std::uint16_t SerialBackend::lastFaultCode() const {
  return static_cast<std::uint16_t>(shared_->last_fault.load(std::memory_order_relaxed) >> 32);
}

std::uint32_t SerialBackend::lastFaultDetail() const {
  return static_cast<std::uint32_t>(shared_->last_fault.load(std::memory_order_relaxed));
}

std::uint64_t SerialBackend::unknownFrameTypes() const {
  return shared_->frames_unknown_type.load(std::memory_order_relaxed);
}

HwResult SerialBackend::deviceFaultError() const {
  const std::uint16_t code = lastFaultCode();
  const char* name = protocol::faultCodeName(static_cast<protocol::FaultCode>(code));
  return HwResult::error("serial port " + config_.port + ": device fault " +
                         (name != nullptr ? name : "of an unknown code") + " (code " +
                         std::to_string(code) + ", detail " + std::to_string(lastFaultDetail()) +
                         ")");
}

HwResult SerialBackend::linkError() const {
  std::unique_lock<std::mutex> lock(shared_->reason_mutex, std::try_to_lock);
  // A link that has just come up has the device as its text: not an error reason.
  if (lock.owns_lock() && !shared_->reason.empty() && shared_->reason.rfind("connected: ", 0) != 0)
    return HwResult::error(shared_->reason);
  return HwResult::error("serial port " + config_.port + " is not connected");
}

HwResult SerialBackend::staleError(double silence_s) const {
  const std::string ms = std::to_string(static_cast<int>(silence_s * 1000));
  const std::uint64_t invalid = shared_->invalid_bytes_since_sensor.load(std::memory_order_relaxed);
  const std::uint64_t others = shared_->frames_since_sensor.load(std::memory_order_relaxed);
  const std::string port = "serial port " + config_.port + ": ";
  if (invalid == 0 && others == 0)
    return HwResult::error(port + "no sensor frame for " + ms +
                           " ms (the device stopped answering)");
  // Bytes keep coming but do not decode: a firmware CRC bug, a wrong baud rate, noise.
  if (others == 0)
    return HwResult::error(port + "no valid frame in " + ms + " ms (" + std::to_string(invalid) +
                           " bytes of invalid data)");
  return HwResult::error(port + "no sensor frame for " + ms + " ms (" + std::to_string(invalid) +
                         " bytes of invalid data, " + std::to_string(others) + " other frames)");
}

}  // namespace cranelab
