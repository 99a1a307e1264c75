// The run recorder: rows reach the file within the flush interval (a crash loses at most
// ~100 ms), and the side file names the run's parameters and ends with a summary.
#include <chrono>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>
#include <QJsonArray>
#include <QTemporaryDir>

#include "config/json_file.h"
#include "recording/run_recorder.h"

namespace cranelab {
namespace {

long linesIn(const std::string& path) {
  std::ifstream in(path);
  long n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

TEST(RunRecorder, RowsReachTheDiskWithinTheFlushIntervalAndTheSideFileIsComplete) {
  QTemporaryDir dir;
  const std::string csv = dir.filePath("run.csv").toStdString();
  recording::RunRecorder rec;
  rec.begin(csv, QJsonObject{{"backend", "simulator"}});
  std::vector<TelemetrySample> batch(250);
  for (size_t i = 0; i < batch.size(); ++i) batch[i].t_s = i * 1e-3;
  rec.append(batch);
  rec.note(0.1, "parameters", QJsonObject{{"epsilon", 0.5}});
  // Read through another handle while the recorder is still open, as after a crash.
  std::this_thread::sleep_for(
      std::chrono::milliseconds(3 * recording::RunRecorder::kFlushIntervalMs));
  EXPECT_EQ(linesIn(csv), 251);  // header + every row
  rec.finish({{"end", "test"}});
  EXPECT_FALSE(rec.failed());
  const QJsonObject side = config::readJsonObject(dir.filePath("run.json").toStdString());
  EXPECT_EQ(side["backend"].toString(), "simulator");
  EXPECT_EQ(side["samples"].toDouble(), 250.0);
  EXPECT_EQ(side["end"].toString(), "test");
  ASSERT_EQ(side["events"].toArray().size(), 1);
  EXPECT_EQ(side["events"].toArray()[0].toObject()["event"].toString(), "parameters");
}

TEST(RunRecorder, AnUnwritablePathIsAnErrorAtBegin) {
  recording::RunRecorder rec;
  EXPECT_THROW(rec.begin("/nonexistent/dir/run.csv", {}), std::runtime_error);
  EXPECT_FALSE(rec.active());
}

TEST(RunRecorder, NewRecordingPathsDoNotOverwrite) {
  QTemporaryDir dir;
  const std::string a = recording::newRecordingPath(dir.path().toStdString(), "serial:/dev/pts/3");
  std::ofstream(a) << "x";
  const std::string b = recording::newRecordingPath(dir.path().toStdString(), "serial:/dev/pts/3");
  EXPECT_NE(a, b);
  EXPECT_EQ(a.find(':'), std::string::npos);  // the backend's name is made file-safe
}

}  // namespace
}  // namespace cranelab
