#include "serial_port_worker.h"

#include <poll.h>

#include <QSocketNotifier>
#include <QThread>
#include <QTimer>
#include <array>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>

#include "protocol/encoder_scale.h"
#include "protocol/printable_text.h"
#include "runtime/realtime_clock.h"

namespace cranelab {
namespace {

std::string hex32(std::uint32_t v) {
  std::array<char, 16> text{};
  std::snprintf(text.data(), text.size(), "0x%08X", v);
  return text.data();
}

std::uint64_t monotonicMicroseconds() {
  const auto now = std::chrono::steady_clock::now().time_since_epoch();
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::microseconds>(now).count());
}

/// "device 'crane-fw 2.3.1' (id 0x00000042)", the firmware text escaped.
std::string deviceText(const protocol::HelloAckFrame& ack) {
  return "device '" + protocol::printableDeviceText(ack.firmwareText()) + "' (id " +
         hex32(ack.device_id) + ")";
}

/// errno values with which a read or ioctl fails once the other end is gone: EIO
/// (pty master closed, tty hung up), ENXIO (USB device removed), ENOTTY (the tty
/// ioctls Qt runs on a hung-up pty fail with it).
bool isHangUpErrno(int e) {
  return e == EIO || e == ENXIO || e == ENOTTY;
}

/// Whether a failed write only found the OS's buffer full: errno EAGAIN/EWOULDBLOCK, or
/// Qt's text for it when errno was overwritten since.
bool isWouldBlock(int e, const QString& qt_text) {
  return e == EAGAIN || e == EWOULDBLOCK ||
         qt_text == QString::fromLocal8Bit(std::strerror(EAGAIN));
}

/// Whether poll() reports a hang-up on the port's descriptor right now.
bool pollHangUp(int fd) {
  if (fd < 0) return false;
  pollfd p{fd, POLLIN, 0};
  return ::poll(&p, 1, 0) > 0 && (p.revents & POLLHUP) != 0;
}

}  // namespace

SerialPortWorker::SerialPortWorker(std::shared_ptr<SerialLinkShared> shared,
                                   SerialBackendConfig config)
    : shared_(std::move(shared)), config_(std::move(config)) {}

SerialPortWorker::~SerialPortWorker() = default;

void SerialPortWorker::createMembers() {
  // Created here, on the port thread, so their socket notifiers and timers belong
  // to it (children of an object moved to a thread must be made on that thread).
  port_ = new QSerialPort(this);
  connect(port_, &QSerialPort::readyRead, this, &SerialPortWorker::onReadyRead);
  connect(port_, &QSerialPort::errorOccurred, this, &SerialPortWorker::onError);
  handshake_timer_ = new QTimer(this);
  connect(handshake_timer_, &QTimer::timeout, this, &SerialPortWorker::onHandshakeTimer);
  reconnect_timer_ = new QTimer(this);
  connect(reconnect_timer_, &QTimer::timeout, this, &SerialPortWorker::onReconnectTimer);
  heartbeat_timer_ = new QTimer(this);
  connect(heartbeat_timer_, &QTimer::timeout, this, &SerialPortWorker::onHeartbeatTimer);
  wakeup_notifier_ = new QSocketNotifier(shared_->wakeup.fd(), QSocketNotifier::Read, this);
  connect(wakeup_notifier_, &QSocketNotifier::activated, this, &SerialPortWorker::onWakeup);
}

void SerialPortWorker::start() {
  // On the port thread itself: QThread's priorities do not reach SCHED_FIFO on Linux.
  shared_->realtime.store(
      config_.realtime_priority > 0 && trySetRealtimePriority(config_.realtime_priority),
      std::memory_order_release);
  createMembers();
  const QString error = openPort();
  if (!error.isEmpty()) {
    shared_->setState(LinkState::kFailed,
                      "cannot open serial port " + config_.port + ": " + error.toStdString());
    return;
  }
  beginHandshake();
  heartbeat_timer_->start(config_.heartbeat_interval_ms);
}

void SerialPortWorker::shutdown() {
  if (port_ != nullptr && port_->isOpen()) {
    // The zero command of deactivate() may still be queued: the device should stop
    // now, not 50 ms later when its watchdog notices the silence.
    onWakeup();
    if (port_->bytesToWrite() > 0) port_->waitForBytesWritten(100);
    closePort();
  }
  // Deleted here, on their own thread, rather than with this object wherever it dies.
  qDeleteAll(children());
  port_ = nullptr;
  handshake_timer_ = reconnect_timer_ = heartbeat_timer_ = nullptr;
  wakeup_notifier_ = nullptr;
  QThread::currentThread()->quit();
}

QString SerialPortWorker::openPort() {
  port_->setPortName(QString::fromStdString(config_.port));
  port_->setBaudRate(config_.baud_rate);
  port_->setDataBits(QSerialPort::Data8);
  port_->setParity(QSerialPort::NoParity);
  port_->setStopBits(QSerialPort::OneStop);
  port_->setFlowControl(QSerialPort::NoFlowControl);
  if (!port_->open(QIODevice::ReadWrite)) {
    const QString why = port_->errorString();
    port_->clearError();
    return why;
  }
  // USB CDC devices often wait for DTR before they talk; a pty has no modem lines
  // and fails with UnsupportedOperationError, which onError() ignores.
  port_->setDataTerminalReady(true);
  port_->clearError();
  port_->clear();  // stale bytes from before the (re)open belong to no handshake
  decoder_.reset();
  return {};
}

void SerialPortWorker::beginHandshake() {
  if (!was_connected_)
    shared_->setState(LinkState::kHandshaking, "waiting for the version handshake");
  handshake_clock_.start();
  at_handshake_ = decoder_.stats();
  send(protocol::HelloFrame{});
  handshake_timer_->start(config_.hello_interval_ms);
}

void SerialPortWorker::onHandshakeTimer() {
  if (!was_connected_ && handshake_clock_.elapsed() >= config_.handshake_timeout_ms) {
    handshake_timer_->stop();
    fail(handshakeTimeoutReason());
    return;
  }
  send(protocol::HelloFrame{});
}

std::string SerialPortWorker::handshakeTimeoutReason() const {
  const protocol::DecoderStats& now = decoder_.stats();
  const std::uint64_t bytes = now.bytes - at_handshake_.bytes;
  const std::uint64_t frames = now.frames - at_handshake_.frames;
  // Not the bytes of frames of an unknown type: they are valid frames of another kind.
  const std::uint64_t invalid =
      (now.bytesOutsideFrames() - now.unknown_type_bytes) -
      (at_handshake_.bytesOutsideFrames() - at_handshake_.unknown_type_bytes);
  const std::string ms = std::to_string(config_.handshake_timeout_ms);
  if (bytes == 0) {
    return portText() + ": no answer to the version handshake within " + ms +
           " ms: no bytes received (is a CraneLab device connected?)";
  }
  const std::uint64_t unknown = now.unknown_types - at_handshake_.unknown_types;
  if (frames == 0 && unknown == 0) {
    // What a wrong baud rate, another protocol or a firmware CRC bug looks like.
    return portText() + ": no valid frame in " + ms + " ms (" + std::to_string(invalid) +
           " bytes of invalid data)";
  }
  if (frames == 0) {
    // Frames with a valid CRC, but of types this version does not know (another version).
    std::array<char, 8> type{};
    std::snprintf(type.data(), type.size(), "0x%02X", now.last_unknown_type);
    return portText() + ": no valid frame in " + ms + " ms (" + std::to_string(unknown) +
           " frames of an unknown type, the last " + type.data() + "; " + std::to_string(invalid) +
           " bytes of invalid data)";
  }
  return portText() + ": no answer to the version handshake within " + ms + " ms (" +
         std::to_string(frames) + " valid frames, none a HelloAck; " + std::to_string(invalid) +
         " bytes of invalid data)";
}

void SerialPortWorker::onReconnectTimer() {
  if (!openPort().isEmpty()) return;  // still gone: keep the "disconnected" reason
  reconnect_timer_->stop();
  beginHandshake();
}

void SerialPortWorker::onHeartbeatTimer() {
  if (shared_->state.load() != LinkState::kConnected) return;
  // The loop's own command writes count as traffic too (they raise frames_sent).
  const std::uint64_t sent = shared_->frames_sent.load(std::memory_order_relaxed);
  const bool loop_sent = sent != sent_at_heartbeat_check_;
  sent_at_heartbeat_check_ = sent;
  if (loop_sent) since_sent_.start();
  if (since_sent_.isValid() && since_sent_.elapsed() < config_.heartbeat_interval_ms) return;
  send(protocol::HeartbeatFrame{heartbeat_sequence_++, monotonicMicroseconds()});
}

void SerialPortWorker::onReadyRead() {
  std::array<std::uint8_t, 4096> buffer{};
  while (port_->isOpen() && port_->bytesAvailable() > 0) {
    const qint64 n = port_->read(reinterpret_cast<char*>(buffer.data()), buffer.size());
    if (n <= 0) break;
    std::span<const std::uint8_t> input(buffer.data(), static_cast<std::size_t>(n));
    protocol::Frame frame;
    while (decoder_.next(input, &frame)) handleFrame(frame);
  }
  publishCounters();
}

void SerialPortWorker::onError(QSerialPort::SerialPortError error) {
  const int errno_value = errno;  // of the failed call that raised the error, if any
  // Qt reports a write's EAGAIN as a ResourceError (its errno mapping), or a WriteError.
  const bool write_side = error == QSerialPort::WriteError || error == QSerialPort::ResourceError;
  if (write_side && isWouldBlock(errno_value, port_->errorString())) {
    // The OS's buffer is full (a device that does not read, a slow emulated UART): not a
    // lost link. The bytes stay in Qt's buffer and the next send() flushes them; beyond
    // max_write_backlog_bytes new commands are dropped (docs/serial-protocol.md 7.2).
    port_->clearError();
    shared_->writes_would_block.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  const bool fatal = error == QSerialPort::ReadError || error == QSerialPort::ResourceError ||
                     error == QSerialPort::WriteError;
  if (!fatal || !port_->isOpen()) return;  // e.g. no DTR on a pty; repeats after close
  const std::string why = portErrorReason(error, errno_value);
  closePort();
  port_->clearError();
  fail(why);
}

std::string SerialPortWorker::portErrorReason(QSerialPort::SerialPortError error,
                                              int errno_value) const {
  // When the other end goes away, Qt's text is whatever errno its last call left:
  // typically "Inappropriate ioctl for device" (ENOTTY) or "Input/output error" (EIO),
  // which tells a user nothing. The descriptor's POLLHUP is the direct evidence.
  const QString text = port_->errorString();
  const bool read_side = error == QSerialPort::ReadError || error == QSerialPort::ResourceError;
  bool hung_up = pollHangUp(static_cast<int>(port_->handle()));
  if (read_side) {
    hung_up = hung_up || isHangUpErrno(errno_value);
    for (const int e : {EIO, ENXIO, ENOTTY})
      hung_up = hung_up || text == QString::fromLocal8Bit(std::strerror(e));
  }
  if (hung_up) return portText() + ": device closed (hang-up)";
  return portText() + " disconnected: " + text.toStdString();
}

void SerialPortWorker::onWakeup() {
  shared_->wakeup.clear();  // first: commands queued from now on signal again
  QueuedCommand c;
  while (shared_->commands.pop(&c)) {
    if (shared_->state.load() == LinkState::kConnected)
      send(protocol::CommandFrame{c.sequence, {c.duty_x, c.duty_theta}});
  }
}

void SerialPortWorker::handleFrame(const protocol::Frame& frame) {
  if (const auto* s = std::get_if<protocol::SensorDataFrame>(&frame)) return onSensor(*s);
  if (const auto* a = std::get_if<protocol::HelloAckFrame>(&frame)) return onHelloAck(*a);
  if (const auto* f = std::get_if<protocol::FaultFrame>(&frame)) return onFault(*f);
  // Other valid frames a host does not expect (a Hello, a Command or a Heartbeat from the
  // device) are counted as received and otherwise ignored (docs/serial-protocol.md 8).
}

void SerialPortWorker::onFault(const protocol::FaultFrame& fault) {
  // SerialBackend::read() turns a fault that arrives while the drives are on into an
  // error naming the code, which stops the run (docs/serial-protocol.md 4.6).
  const std::uint64_t packed = static_cast<std::uint64_t>(fault.code) << 32 | fault.detail;
  shared_->last_fault.store(packed, std::memory_order_relaxed);
  shared_->faults_received.fetch_add(1, std::memory_order_release);
}

void SerialPortWorker::onHelloAck(const protocol::HelloAckFrame& ack) {
  // A HelloAck while linked (a late duplicate, or one the device sent unasked) is ignored,
  // whatever version it carries: only the answer to a Hello of this handshake counts.
  if (!handshake_timer_->isActive()) return;
  handshake_timer_->stop();
  if (ack.protocol_version != protocol::kProtocolVersion) {
    fail(portText() + ": protocol version mismatch: host speaks " +
         std::to_string(protocol::kProtocolVersion) + ", " + deviceText(ack) + " speaks " +
         std::to_string(ack.protocol_version));
    return;
  }
  sensor_stats_.restart();  // the device restarts its sequence at every HelloAck
  was_connected_ = true;
  at_sensor_ = decoder_.stats();  // silence and invalid data count from the handshake
  shared_->setState(LinkState::kConnected, "connected: " + deviceText(ack));
  std::lock_guard<std::mutex> lock(shared_->direct_write_mutex);
  shared_->direct_fd = static_cast<int>(port_->handle());
}

void SerialPortWorker::closePort() {
  {
    // First: the loop must not write to the descriptor once it is closed (and reused).
    std::lock_guard<std::mutex> lock(shared_->direct_write_mutex);
    shared_->direct_fd = -1;
  }
  port_->close();
}

void SerialPortWorker::onSensor(const protocol::SensorDataFrame& frame) {
  if (shared_->state.load() != LinkState::kConnected) return;  // stale, from before the ack
  if (sensor_stats_.accept(frame.sequence) == protocol::SequenceVerdict::kRepeated) return;
  at_sensor_ = decoder_.stats();  // exact: the decoder stopped right after this frame
  SensorFrame& out = shared_->sensor.back();
  const auto q = protocol::kEncoderScaleV1.toSi(frame.counts);
  out.q = Vec4(q[0], q[1], q[2], q[3]);
  static_assert(protocol::kDefinedSensorFlags == (kLimitXMin | kLimitXMax | kLimitThetaMin |
                                                  kLimitThetaMax | kDeviceFault | kDeviceWatchdog),
                "protocol v1's sensor flags are core's SensorFlag bits");
  out.flags = frame.flags & protocol::kDefinedSensorFlags;  // reserved bits are ignored
  out.device_time_us = frame.device_time_us;
  out.sequence = frame.sequence;
  out.fresh = true;
  shared_->sensor.publish();
}

void SerialPortWorker::send(const protocol::Frame& frame) {
  if (!port_->isOpen()) return;
  // Bounded backlog: if the device does not drain the port, drop new frames
  // rather than let stale commands pile up behind it.
  if (static_cast<std::size_t>(port_->bytesToWrite()) > config_.max_write_backlog_bytes) {
    shared_->commands_dropped.fetch_add(1, std::memory_order_relaxed);
    port_->flush();  // and retry the backlog: after an EAGAIN nothing else would (onError)
    return;
  }
  protocol::WireBuffer wire{};
  const std::size_t n = protocol::encodeFrame(frame, wire);
  port_->write(reinterpret_cast<const char*>(wire.data()), static_cast<qint64>(n));
  port_->flush();  // non-blocking: hands the bytes to the OS now, not next event-loop pass
  shared_->frames_sent.fetch_add(1, std::memory_order_relaxed);
  since_sent_.start();
}

std::string SerialPortWorker::portText() const {
  return "serial port " + config_.port;
}

void SerialPortWorker::fail(const std::string& reason) {
  if (port_->isOpen()) closePort();
  decoder_.reset();
  if (!was_connected_) {
    shared_->setState(LinkState::kFailed, reason);
    return;
  }
  shared_->setState(LinkState::kLost, reason);
  if (!reconnect_timer_->isActive()) reconnect_timer_->start(config_.reconnect_interval_ms);
}

void SerialPortWorker::publishCounters() {
  const auto& rx = decoder_.stats();
  shared_->frames_received.store(rx.frames, std::memory_order_relaxed);
  shared_->frames_corrupted.store(rx.corruptedFrames(), std::memory_order_relaxed);
  shared_->frames_unknown_type.store(rx.unknown_types, std::memory_order_relaxed);
  shared_->frames_lost.store(sensor_stats_.lost(), std::memory_order_relaxed);
  shared_->frames_repeated.store(sensor_stats_.repeated(), std::memory_order_relaxed);
  shared_->frames_resynced.store(sensor_stats_.resyncs(), std::memory_order_relaxed);
  // Rejected frames, and a frame already too long to be one; not the few bytes of a
  // frame still arriving (a device that stops mid-frame has stopped answering).
  const std::uint64_t pending = decoder_.pendingBytes();
  shared_->invalid_bytes_since_sensor.store(
      rx.invalid_bytes - at_sensor_.invalid_bytes +
          (pending > protocol::kMaxEncodedFrame ? pending : 0),
      std::memory_order_relaxed);
  // Other frames: valid ones and those of an unknown type (valid CRC).
  shared_->frames_since_sensor.store(
      rx.frames + rx.unknown_types - at_sensor_.frames - at_sensor_.unknown_types,
      std::memory_order_relaxed);
}

}  // namespace cranelab
