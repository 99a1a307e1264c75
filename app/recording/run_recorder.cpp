#include "recording/run_recorder.h"

#include <cerrno>
#include <memory>
#include <stdexcept>

#include <sys/stat.h>
#include <unistd.h>

#include <QDateTime>
#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QRegularExpression>
#include <QStandardPaths>

#include "control/controller_registry.h"
#include "output/atomic_file.h"
#include "output/row_file.h"
#include "output/trajectory_csv.h"

namespace cranelab::recording {

std::string RunRecorder::sidePath(const std::string& csv) {
  const bool has_csv_suffix = csv.size() > 4 && csv.compare(csv.size() - 4, 4, ".csv") == 0;
  return (has_csv_suffix ? csv.substr(0, csv.size() - 4) : csv) + ".json";
}

RunRecorder::~RunRecorder() {
  finish();
}

/// What diag_1, diag_2 of the CSV are for each controller (the column `controller` says
/// which one a row is from).
QJsonObject RunRecorder::diagnosticColumns() {
  QJsonObject o;
  for (const ControllerEntry& entry : controllerRegistry()) {
    QJsonArray names;
    const auto& diagnostics = entry.info().diagnostics;
    for (std::size_t i = 0; i < 2; ++i)
      names.append(i < diagnostics.size() ? QJsonValue(diagnostics[i]) : QJsonValue("unused"));
    o[entry.info().name] = names;
  }
  return o;
}

void RunRecorder::begin(const std::string& csv_path, const QJsonObject& metadata) {
  finish();
  // Check both names (and that their folder takes new files) before anything is changed on
  // disk, so that a refused recording rarely touches an earlier one of the same name.
  for (const std::string& p : {csv_path, sidePath(csv_path)})
    if (const std::string problem = output::RowFile::probe(p); !problem.empty())
      throw std::runtime_error(problem);
  csv_path_ = csv_path;
  metadata_ = metadata;
  metadata_["csv"] = QString::fromStdString(csv_path);
  metadata_["diagnostics"] = diagnosticColumns();
  metadata_["started"] = QDateTime::currentDateTime().toString(Qt::ISODateWithMs);
  event_list_.clear();
  stop_ = false;
  failure_.clear();
  written_ = 0;
  if (const std::string problem = writeSideFile({{"recording", "in progress"}}); !problem.empty())
    throw std::runtime_error(problem);
  std::unique_ptr<output::TrajectoryCsv> csv;
  try {
    csv = std::make_unique<output::TrajectoryCsv>(csv_path,
                                                  output::TrajectoryCsv::Columns::kRealTime);
  } catch (const output::WriteError& e) {
    // The side file of this start is withdrawn: no side file without its CSV.
    ::unlink(sidePath(csv_path).c_str());
    throw std::runtime_error(e.message);
  }
  if (csv->failed()) {  // not even the header fits: refuse the run now, not 100 ms into it
    const std::string problem = csv->error();
    csv.reset();
    ::unlink(sidePath(csv_path).c_str());
    throw std::runtime_error(problem);
  }
  writer_ = std::thread([this, file = csv.release()] { writerLoop(file); });
}

void RunRecorder::writerLoop(output::TrajectoryCsv* file) {
  std::unique_ptr<output::TrajectoryCsv> csv(file);
  std::vector<TelemetrySample> batch;
  for (bool stopping = false; !stopping;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait_for(lock, std::chrono::milliseconds(kFlushIntervalMs), [this] { return stop_; });
      batch.swap(pending_);
      stopping = stop_;
      if (!failure_.empty()) {  // stopped on a write error: what comes is dropped
        batch.clear();
        continue;
      }
    }
    for (const TelemetrySample& s : batch) csv->write(s);
    const bool ok = csv->flush(true);
    batch.clear();
    std::lock_guard<std::mutex> lock(mutex_);
    written_ = csv->rowsWritten();
    if (!ok && failure_.empty())
      failure_ = csv->error() + "; recording stopped after " + std::to_string(written_) + " rows";
  }
  const bool closed = csv->close();
  std::lock_guard<std::mutex> lock(mutex_);
  written_ = csv->rowsWritten();
  if (!closed && failure_.empty())
    failure_ = csv->error() + "; recording stopped after " + std::to_string(written_) + " rows";
}

void RunRecorder::append(const std::vector<TelemetrySample>& samples) {
  if (!active() || samples.empty()) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (failure_.empty()) pending_.insert(pending_.end(), samples.begin(), samples.end());
}

void RunRecorder::append(const TelemetrySample& sample) {
  if (!active()) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (failure_.empty()) pending_.push_back(sample);
}

void RunRecorder::note(double t_s, const QString& what, const QJsonValue& detail) {
  if (!active()) return;
  QJsonObject e{{"t_s", t_s}, {"event", what}};
  if (!detail.isUndefined() && !detail.isNull()) e["detail"] = detail;
  std::lock_guard<std::mutex> lock(mutex_);
  event_list_.push_back(e);
}

void RunRecorder::noteEvent(const QJsonObject& event) {
  if (!active()) return;
  std::lock_guard<std::mutex> lock(mutex_);
  event_list_.push_back(event);
}

bool RunRecorder::finish(const QJsonObject& summary) {
  if (!active()) return failure().empty();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  writer_.join();
  QJsonObject extra = summary;
  extra["finished"] = QDateTime::currentDateTime().toString(Qt::ISODateWithMs);
  extra["samples"] = static_cast<double>(written_);  // the CSV's data rows, whole
  extra["write_failed"] = !failure_.empty();
  if (!failure_.empty()) extra["write_error"] = QString::fromStdString(failure_);
  if (const std::string problem = writeSideFile(extra); !problem.empty())
    setFailure(problem + " (the side file of the start is kept)");
  return failure().empty();
}

std::string RunRecorder::writeSideFile(const QJsonObject& extra) const {
  QJsonObject o = metadata_;
  for (auto it = extra.begin(); it != extra.end(); ++it) o[it.key()] = it.value();
  QJsonArray events;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const QJsonObject& e : event_list_) events.append(e);
  }
  o["events"] = events;
  const QByteArray bytes = QJsonDocument(o).toJson(QJsonDocument::Indented);
  try {
    output::writeFileAtomically(sidePath(csv_path_),
                                std::string_view(bytes.constData(), bytes.size()));
  } catch (const output::WriteError& e) {
    return e.message;
  }
  return {};
}

void RunRecorder::setFailure(const std::string& what) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (failure_.empty()) failure_ = what;
}

std::uint64_t RunRecorder::samplesWritten() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return written_;
}

bool RunRecorder::failed() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return !failure_.empty();
}

std::string RunRecorder::failure() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return failure_;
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
  if (folder.empty() || !dir.mkpath(".")) {
    // QDir says not why: ask the OS for the reason of the first part that fails.
    const int e = ::mkdir(folder.c_str(), 0777) == 0 ? 0 : errno;
    throw std::runtime_error(output::writeFailure(folder, e == 0 ? EACCES : e));
  }
  QString tag = QString::fromStdString(backend);
  tag.replace(QRegularExpression("[^A-Za-z0-9_.-]+"), "_");
  const QString stamp = QDateTime::currentDateTime().toString("yyyyMMdd-HHmmss");
  QString name = QString("run-%1-%2.csv").arg(stamp, tag);
  for (int n = 2; dir.exists(name); ++n)
    name = QString("run-%1-%2-%3.csv").arg(stamp).arg(n).arg(tag);
  return dir.filePath(name).toStdString();
}

}  // namespace cranelab::recording
