#pragma once
// Records a run: the telemetry CSV (real-time columns) and a JSON side file with the
// parameters, gains, backend and software version. Samples are handed over from the
// draining thread; a writer thread of its own writes them and flushes at least every
// 100 ms (fflush + fdatasync), so a crash or a pulled cable loses at most the last
// 100 ms. The side file is written first and rewritten, atomically, at the end.
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <QJsonObject>

#include "runtime/telemetry_ring.h"

namespace cranelab::recording {

class RunRecorder {
 public:
  RunRecorder() = default;
  ~RunRecorder();  ///< finish()
  RunRecorder(const RunRecorder&) = delete;
  RunRecorder& operator=(const RunRecorder&) = delete;

  /// Starts recording to `csv_path` (side file: same name, .json). Throws std::runtime_error.
  void begin(const std::string& csv_path, const QJsonObject& metadata);
  /// Any one thread: queues samples for the writer; never blocks on the disk.
  void append(const std::vector<TelemetrySample>& samples);
  void append(const TelemetrySample& sample);
  /// Adds an entry to the side file's "events" (e.g. a parameter change), with loop time.
  void note(double t_s, const QString& what, const QJsonValue& detail = {});
  /// Writes what is queued, closes, completes the side file. Idempotent.
  void finish(const QJsonObject& summary = {});

  bool active() const { return writer_.joinable(); }
  const std::string& csvPath() const { return csv_path_; }
  std::uint64_t samplesWritten() const;
  bool failed() const;

  static constexpr int kFlushIntervalMs = 100;

 private:
  void writerLoop();
  void writeSideFile(const QJsonObject& extra) const;

  std::string csv_path_;
  QJsonObject metadata_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::vector<TelemetrySample> pending_;
  std::vector<QJsonObject> event_list_;
  bool stop_ = false;
  bool failed_ = false;
  std::uint64_t written_ = 0;
  std::thread writer_;
};

/// The folder where the GUI records runs: $CRANELAB_RECORDINGS_DIR if set, else
/// <QStandardPaths::GenericDataLocation>/CraneLab/recordings (~/.local/share/CraneLab/recordings).
std::string defaultRecordingFolder();
/// A fresh file name in `folder`: run-YYYYMMDD-HHMMSS[-N]-BACKEND.csv.
std::string newRecordingPath(const std::string& folder, const std::string& backend);

}  // namespace cranelab::recording
