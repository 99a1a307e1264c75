// What a replay gets from a file (app/recording/replay_loader.h): a recording of the loop
// round-trips the reference and its velocity; an older recording without x_ref_dot gets
// the velocity as the central difference of x_ref; a file without the reference has none
// (NaN), rather than an invented one.
#include <cmath>
#include <fstream>

#include <gtest/gtest.h>
#include <QFile>
#include <QTemporaryDir>

#include <sstream>

#include "cli/simulate_command.h"
#include "config/json_file.h"
#include "recording/replay_loader.h"
#include "recording/run_recorder.h"
#include "runtime/recorded_run_figures.h"

namespace cranelab {
namespace {

constexpr int kRows = 200;
constexpr double kDt = 1e-3;

/// A reference moving as x_d = 0.1 t^2, theta_d = sin t.
Vec2 referenceAt(double t) {
  return {0.1 * t * t, std::sin(t)};
}
Vec2 referenceVelocityAt(double t) {
  return {0.2 * t, std::cos(t)};
}

ui::ReplayRun load(const std::string& csv) {
  recording::FileRecordingSource source;
  ui::ReplayRun run;
  std::string error;
  EXPECT_TRUE(source.open(csv, &run, &error)) << error;
  return run;
}

TEST(ReplayLoader, ARecordingOfTheLoopRoundTripsTheReferenceAndItsVelocity) {
  QTemporaryDir dir;
  const std::string csv = dir.filePath("run.csv").toStdString();
  recording::RunRecorder rec;
  rec.begin(csv, QJsonObject{{"backend", "simulator"}});
  std::vector<TelemetrySample> batch(kRows);
  for (int k = 0; k < kRows; ++k) {
    batch[k].t_s = k * kDt;
    batch[k].reference = referenceAt(batch[k].t_s);
    batch[k].reference_velocity = referenceVelocityAt(batch[k].t_s);
  }
  rec.append(batch);
  ASSERT_TRUE(rec.finish());
  const ui::ReplayRun run = load(csv);
  ASSERT_EQ(run.samples.size(), std::size_t{kRows});
  for (int k = 0; k < kRows; ++k) {
    // The file holds 9 significant digits.
    EXPECT_NEAR(run.samples[k].reference_velocity[0], batch[k].reference_velocity[0], 1e-9);
    EXPECT_NEAR(run.samples[k].reference_velocity[1], batch[k].reference_velocity[1], 1e-9);
    EXPECT_NEAR(run.samples[k].reference[1], batch[k].reference[1], 1e-9);
  }
}

/// A file of the loop's columns as recorded before x_ref_dot existed.
std::string writeOlderRecording(const QTemporaryDir& dir, bool with_reference) {
  const std::string path = dir.filePath("old.csv").toStdString();
  std::ofstream csv(path);
  csv << "t,x,theta,alpha,beta,x_dot,theta_dot,alpha_dot,beta_dot,F_x,F_theta,U_x,U_theta,"
         "diag_1,diag_2,loop_period_us,fault,fresh,controller"
      << (with_reference ? ",x_ref,theta_ref\n" : "\n");
  csv.precision(12);
  for (int k = 0; k < kRows; ++k) {
    const double t = k * kDt;
    csv << t << ",0,0,0,0,0,0,0,0,0,0,0,0,0,0,1000.0,none,1,ismc";
    if (with_reference) csv << "," << referenceAt(t)[0] << "," << referenceAt(t)[1];
    csv << "\n";
  }
  return path;
}

TEST(ReplayLoader, AnOlderRecordingGetsTheVelocityAsTheCentralDifferenceOfTheReference) {
  QTemporaryDir dir;
  const ui::ReplayRun run = load(writeOlderRecording(dir, true));
  ASSERT_EQ(run.samples.size(), std::size_t{kRows});
  // Central differences of 0.1 t^2 are exact inside; of sin t within dt^2/6.
  for (int k = 1; k + 1 < kRows; ++k) {
    const Vec2 want = referenceVelocityAt(k * kDt);
    EXPECT_NEAR(run.samples[k].reference_velocity[0], want[0], 1e-9) << "row " << k;
    EXPECT_NEAR(run.samples[k].reference_velocity[1], want[1], 1e-6) << "row " << k;
  }
  // The ends: one-sided, within dt of the slope's change.
  EXPECT_NEAR(run.samples.front().reference_velocity[0], 0.0, 0.2 * kDt);
  EXPECT_NEAR(run.samples.back().reference_velocity[1], std::cos((kRows - 1) * kDt), 1e-3);
}

TEST(ReplayLoader, AFileWithoutTheReferenceHasNoReferenceVelocity) {
  QTemporaryDir dir;
  const ui::ReplayRun run = load(writeOlderRecording(dir, false));
  ASSERT_FALSE(run.samples.empty());
  EXPECT_TRUE(std::isnan(run.samples[5].reference[0]));
  EXPECT_TRUE(std::isnan(run.samples[5].reference_velocity[0]));
  EXPECT_TRUE(std::isnan(run.samples[5].reference_velocity[1]));
}

TEST(ReplayLoader, ASimulatedStepIsMeasuredAgainstTheSetPointItsSideFileNames) {
  QTemporaryDir dir;
  const std::string csv = dir.filePath("step.csv").toStdString();
  std::ostringstream out, err;
  ASSERT_EQ(cli::runSimulate({"--duration", "6", "--xd", "0.25", "--out", csv}, out, err), 0)
      << err.str();
  const QJsonObject side = config::readJsonObject(dir.filePath("step.json").toStdString());
  EXPECT_EQ(side["samples"].toDouble(), 6001.0) << "the CSV's data rows";
  EXPECT_EQ(side["backend"].toString(), "offline");
  EXPECT_EQ(side["parameters"].toObject()["xd_m"].toDouble(), 0.25);
  const ui::ReplayRun run = load(csv);
  ASSERT_EQ(run.samples.size(), 6001u);
  EXPECT_EQ(run.samples[100].reference, Vec2(0.25, 135.0 * M_PI / 180.0));
  EXPECT_EQ(run.samples[100].reference_velocity, Vec2::Zero());
  const RecordedFigures f = recordedFigures(run.samples, 0.0, 6.0);
  ASSERT_TRUE(f.valid) << f.why;
  EXPECT_GT(f.figures.move.x.rise_time_s, 0.5);
  EXPECT_LT(f.figures.move.x.rise_time_s, 5.0);
}

TEST(ReplayLoader, AMetricsFileNamedAsTheSideFileOfTheCsvIsBoth) {
  QTemporaryDir dir;
  const std::string csv = dir.filePath("a.csv").toStdString();
  const std::string json = dir.filePath("a.json").toStdString();
  std::ostringstream out, err;
  ASSERT_EQ(cli::runSimulate({"--duration", "1", "--out", csv, "--metrics", json}, out, err), 0)
      << err.str();
  const QJsonObject both = config::readJsonObject(json);
  EXPECT_EQ(both["samples"].toDouble(), 1001.0) << "the side file's keys";
  EXPECT_TRUE(both["metrics"].isObject() && both["stability"].isObject()) << "the metrics' keys";
  EXPECT_EQ(load(csv).samples[10].reference[0], 0.3) << "read as the side file";
}

}  // namespace
}  // namespace cranelab
