#pragma once
// Records a run: the telemetry CSV (real-time columns) and a JSON side file with the
// parameters, gains, backend and software version. Samples are handed over from the
// draining thread; a writer thread of its own writes them about every 100 ms (its wait,
// then the write and fdatasync), so a crash or a power loss loses about the last 100 ms.
//
// What a recording guarantees (docs/runtime.md, "Recordings"):
// - the CSV holds whole rows only: a write the disk does not take whole is cut back to the
//   last whole row, and the recording stops there with failure() set (said once);
// - the side file is replaced atomically (temporary, fsync, rename), never by less than it
//   had: while the run goes on it says "recording": "in progress"; at the end it gets
//   "samples" (always the CSV's data rows), "end" and "write_failed". If that last write
//   fails, the side file of the start stays.
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <QJsonObject>

#include "runtime/telemetry_ring.h"

namespace cranelab::output {
class TrajectoryCsv;
}

namespace cranelab::recording {

class RunRecorder {
 public:
  RunRecorder() = default;
  ~RunRecorder();  ///< finish()
  RunRecorder(const RunRecorder&) = delete;
  RunRecorder& operator=(const RunRecorder&) = delete;

  /// Starts recording to `csv_path` (side file: same name, .json). Throws std::runtime_error
  /// "cannot write 'PATH': REASON" and leaves existing files as they were.
  void begin(const std::string& csv_path, const QJsonObject& metadata);
  /// Any one thread: queues samples for the writer; never blocks on the disk.
  void append(const std::vector<TelemetrySample>& samples);
  void append(const TelemetrySample& sample);
  /// Adds an entry to the side file's "events" (e.g. a parameter change), with loop time.
  void note(double t_s, const QString& what, const QJsonValue& detail = {});
  /// Adds an entry to "events" as it is (an experiment's step events).
  void noteEvent(const QJsonObject& event);
  /// Writes what is queued, closes, completes the side file. Idempotent. False if the
  /// recording failed at any point (failure() says why).
  bool finish(const QJsonObject& summary = {});

  bool active() const { return writer_.joinable(); }
  const std::string& csvPath() const { return csv_path_; }
  std::uint64_t samplesWritten() const;
  bool failed() const;
  /// Empty, or the first write failure: "cannot write 'PATH': REASON; recording stopped
  /// after N rows" (the CSV ends at its last whole row).
  std::string failure() const;

  static constexpr int kFlushIntervalMs = 100;

  /// The side file of a recording: the CSV's name with .json for a trailing .csv (else
  /// .json appended).
  static std::string sidePath(const std::string& csv_path);

 private:
  static QJsonObject diagnosticColumns();
  void writerLoop(output::TrajectoryCsv* csv);
  /// Atomically replaces the side file; returns the error message, or empty.
  std::string writeSideFile(const QJsonObject& extra) const;
  void setFailure(const std::string& what);

  std::string csv_path_;
  QJsonObject metadata_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::vector<TelemetrySample> pending_;
  std::vector<QJsonObject> event_list_;
  bool stop_ = false;
  std::string failure_;
  std::uint64_t written_ = 0;
  std::thread writer_;
};

/// The folder where the GUI records runs: $CRANELAB_RECORDINGS_DIR if set, else
/// <QStandardPaths::GenericDataLocation>/CraneLab/recordings (~/.local/share/CraneLab/recordings).
std::string defaultRecordingFolder();
/// A fresh file name in `folder`: run-YYYYMMDD-HHMMSS[-N]-BACKEND.csv. Creates the folder;
/// throws std::runtime_error "cannot write 'FOLDER': REASON" if it cannot be created.
std::string newRecordingPath(const std::string& folder, const std::string& backend);

}  // namespace cranelab::recording
