#pragma once
// The port thread's object: owns the QSerialPort and everything that touches it
// (the pattern of QGroundControl's SerialLink worker). It lives on its own QThread;
// SerialBackend reaches it only through queued invocations (start, shutdown) and
// the lock-free structures of SerialLinkShared. It decodes the byte stream,
// publishes sensor frames, sends queued commands, runs the version handshake, and
// after a read/resource error closes the port at once (Qt repeats such errors in
// a tight loop while the port stays open) and tries to reopen it periodically.
#include <QElapsedTimer>
#include <QObject>
#include <QSerialPort>
#include <memory>

#include "protocol/frames.h"
#include "protocol/link_statistics.h"
#include "protocol/stream_decoder.h"
#include "serial_backend_config.h"
#include "serial_link_shared.h"

class QSocketNotifier;
class QTimer;

namespace cranelab {

class SerialPortWorker : public QObject {
  Q_OBJECT

 public:
  SerialPortWorker(std::shared_ptr<SerialLinkShared> shared, SerialBackendConfig config);
  ~SerialPortWorker() override;

 public slots:
  /// Opens the port and starts the handshake; a failure here is final (kFailed).
  void start();
  /// Closes the port and ends the port thread's event loop.
  void shutdown();

 private:
  void createMembers();
  QString openPort();
  void beginHandshake();
  void onHandshakeTimer();
  void onReconnectTimer();
  void onHeartbeatTimer();
  void onReadyRead();
  void onError(QSerialPort::SerialPortError error);
  void onWakeup();
  void handleFrame(const protocol::Frame& frame);
  void onHelloAck(const protocol::HelloAckFrame& ack);
  void onFault(const protocol::FaultFrame& fault);
  void onSensor(const protocol::SensorDataFrame& frame);
  void send(const protocol::Frame& frame);
  /// The link failed: before it was ever up (configure fails) or after (reconnect).
  void fail(const std::string& reason);
  std::string portText() const;
  /// The handshake gave up: says whether nothing, only invalid data, or only other
  /// frames arrived.
  std::string handshakeTimeoutReason() const;
  /// The reason of a fatal port error; "device closed (hang-up)" when the other end
  /// went away (pty master closed, USB device unplugged).
  std::string portErrorReason(QSerialPort::SerialPortError error, int errno_value) const;
  void publishCounters();
  /// Closes the port, after taking the loop's direct writes away from it.
  void closePort();

  std::shared_ptr<SerialLinkShared> shared_;
  SerialBackendConfig config_;
  QSerialPort* port_ = nullptr;  // children of this object, created on the port thread
  QTimer* handshake_timer_ = nullptr;
  QTimer* reconnect_timer_ = nullptr;
  QTimer* heartbeat_timer_ = nullptr;
  QSocketNotifier* wakeup_notifier_ = nullptr;
  protocol::StreamDecoder decoder_;
  protocol::LinkStatistics sensor_stats_;
  bool was_connected_ = false;  ///< once up, failures lead to reconnecting
  /// The decoder's statistics at the start of the handshake and at the last accepted
  /// sensor frame: what arrived since is their difference with the current ones.
  protocol::DecoderStats at_handshake_;
  protocol::DecoderStats at_sensor_;
  QElapsedTimer handshake_clock_;
  QElapsedTimer since_sent_;
  std::uint32_t heartbeat_sequence_ = 0;
  std::uint64_t sent_at_heartbeat_check_ = 0;  ///< frames_sent at the last heartbeat tick
};

}  // namespace cranelab
