#include "serial_port_worker.h"

#include <QSocketNotifier>
#include <QThread>
#include <QTimer>
#include <array>
#include <chrono>
#include <cstdio>

#include "protocol/encoder_scale.h"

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
    port_->close();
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
  send(protocol::HelloFrame{});
  handshake_timer_->start(config_.hello_interval_ms);
}

void SerialPortWorker::onHandshakeTimer() {
  if (!was_connected_ && handshake_clock_.elapsed() >= config_.handshake_timeout_ms) {
    handshake_timer_->stop();
    fail(portText() + ": no answer to the version handshake within " +
         std::to_string(config_.handshake_timeout_ms) + " ms (is a CraneLab device connected?)");
    return;
  }
  send(protocol::HelloFrame{});
}

void SerialPortWorker::onReconnectTimer() {
  if (!openPort().isEmpty()) return;  // still gone: keep the "disconnected" reason
  reconnect_timer_->stop();
  beginHandshake();
}

void SerialPortWorker::onHeartbeatTimer() {
  if (shared_->state.load() != LinkState::kConnected) return;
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
  const bool fatal = error == QSerialPort::ReadError || error == QSerialPort::ResourceError ||
                     error == QSerialPort::WriteError;
  if (!fatal || !port_->isOpen()) return;  // e.g. no DTR on a pty; repeats after close
  const std::string why = port_->errorString().toStdString();
  port_->close();
  port_->clearError();
  fail(portText() + " disconnected: " + why);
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
  if (const auto* f = std::get_if<protocol::FaultFrame>(&frame)) {
    shared_->faults_received.fetch_add(1, std::memory_order_relaxed);
    shared_->last_fault_code.store(static_cast<std::uint16_t>(f->code), std::memory_order_relaxed);
  }
}

void SerialPortWorker::onHelloAck(const protocol::HelloAckFrame& ack) {
  if (!handshake_timer_->isActive()) return;  // a late duplicate answer
  handshake_timer_->stop();
  if (ack.protocol_version != protocol::kProtocolVersion) {
    fail(portText() + ": protocol version mismatch: host speaks " +
         std::to_string(protocol::kProtocolVersion) + ", device '" +
         std::string(ack.firmwareText()) + "' (id " + hex32(ack.device_id) + ") speaks " +
         std::to_string(ack.protocol_version));
    return;
  }
  sensor_stats_.restart();  // the device restarts its sequence at every HelloAck
  was_connected_ = true;
  shared_->setState(LinkState::kConnected, {});
}

void SerialPortWorker::onSensor(const protocol::SensorDataFrame& frame) {
  if (shared_->state.load() != LinkState::kConnected) return;  // stale, from before the ack
  if (sensor_stats_.accept(frame.sequence) == protocol::SequenceVerdict::kRepeated) return;
  SensorFrame& out = shared_->sensor.back();
  const auto q = protocol::kEncoderScaleV1.toSi(frame.counts);
  out.q = Vec4(q[0], q[1], q[2], q[3]);
  out.flags = frame.flags;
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
  if (port_->isOpen()) port_->close();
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
  shared_->frames_corrupted.store(rx.corrupted, std::memory_order_relaxed);
  shared_->frames_lost.store(sensor_stats_.lost(), std::memory_order_relaxed);
  shared_->frames_repeated.store(sensor_stats_.repeated(), std::memory_order_relaxed);
}

}  // namespace cranelab
