#include "recording/run_recorder.h"

#include <stdexcept>

#include <QDateTime>
#include <QDir>
#include <QJsonArray>
#include <QRegularExpression>
#include <QStandardPaths>

#include "config/json_file.h"
#include "output/trajectory_csv.h"

namespace cranelab::recording {
namespace {
std::string sidePath(const std::string& csv) {
  const auto dot = csv.rfind(".csv");
  return (dot == std::string::npos ? csv : csv.substr(0, dot)) + ".json";
}
}  // namespace

RunRecorder::~RunRecorder() {
  finish();
}

void RunRecorder::begin(const std::string& csv_path, const QJsonObject& metadata) {
  finish();
  auto csv =
      std::make_unique<output::TrajectoryCsv>(csv_path, output::TrajectoryCsv::Columns::kRealTime);
  csv_path_ = csv_path;
  metadata_ = metadata;
  metadata_["csv"] = QString::fromStdString(csv_path);
  metadata_["started"] = QDateTime::currentDateTime().toString(Qt::ISODateWithMs);
  event_list_.clear();
  stop_ = false;
  failed_ = false;
  written_ = 0;
  writeSideFile({});
  writer_ = std::thread([this, file = csv.release()]() mutable {
    std::unique_ptr<output::TrajectoryCsv> owned(file);
    std::vector<TelemetrySample> batch;
    for (;;) {
      bool stopping;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait_for(lock, std::chrono::milliseconds(kFlushIntervalMs), [this] { return stop_; });
        batch.swap(pending_);
        stopping = stop_;
      }
      for (const TelemetrySample& s : batch) owned->write(s);
      owned->flush(true);
      {
        std::lock_guard<std::mutex> lock(mutex_);
        written_ += batch.size();
        failed_ |= owned->failed();
      }
      batch.clear();
      if (stopping) break;
    }
    const bool ok = owned->close();
    std::lock_guard<std::mutex> lock(mutex_);
    failed_ |= !ok;
  });
}

void RunRecorder::append(const std::vector<TelemetrySample>& samples) {
  if (!active() || samples.empty()) return;
  std::lock_guard<std::mutex> lock(mutex_);
  pending_.insert(pending_.end(), samples.begin(), samples.end());
}

void RunRecorder::append(const TelemetrySample& sample) {
  if (!active()) return;
  std::lock_guard<std::mutex> lock(mutex_);
  pending_.push_back(sample);
}

void RunRecorder::note(double t_s, const QString& what, const QJsonValue& detail) {
  if (!active()) return;
  QJsonObject e{{"t_s", t_s}, {"event", what}};
  if (!detail.isUndefined() && !detail.isNull()) e["detail"] = detail;
  std::lock_guard<std::mutex> lock(mutex_);
  event_list_.push_back(e);
}

void RunRecorder::finish(const QJsonObject& summary) {
  if (!active()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  writer_.join();
  QJsonObject extra = summary;
  extra["finished"] = QDateTime::currentDateTime().toString(Qt::ISODateWithMs);
  extra["samples"] = static_cast<double>(written_);
  extra["write_failed"] = failed_;
  writeSideFile(extra);
}

void RunRecorder::writeSideFile(const QJsonObject& extra) const {
  QJsonObject o = metadata_;
  for (auto it = extra.begin(); it != extra.end(); ++it) o[it.key()] = it.value();
  QJsonArray events;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const QJsonObject& e : event_list_) events.append(e);
  }
  o["events"] = events;
  try {
    config::writeJsonObject(sidePath(csv_path_), o);
  } catch (const config::ConfigError&) {
    // The CSV is what matters; a side file that cannot be written shows as write_failed.
  }
}

std::uint64_t RunRecorder::samplesWritten() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return written_;
}

bool RunRecorder::failed() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return failed_;
}

std::string defaultRecordingFolder() {
  const QByteArray env = qgetenv("CRANELAB_RECORDINGS_DIR");
  if (!env.isEmpty()) return env.toStdString();
  return (QStandardPaths::writableLocation(QStandardPaths::GenericDataLocation) +
          "/CraneLab/recordings")
      .toStdString();
}

std::string newRecordingPath(const std::string& folder, const std::string& backend) {
  QDir dir(QString::fromStdString(folder));
  dir.mkpath(".");
  QString tag = QString::fromStdString(backend);
  tag.replace(QRegularExpression("[^A-Za-z0-9_.-]+"), "_");
  const QString stamp = QDateTime::currentDateTime().toString("yyyyMMdd-HHmmss");
  QString name = QString("run-%1-%2.csv").arg(stamp, tag);
  for (int n = 2; dir.exists(name); ++n)
    name = QString("run-%1-%2-%3.csv").arg(stamp).arg(n).arg(tag);
  return dir.filePath(name).toStdString();
}

}  // namespace cranelab::recording
