// Issue 8 inside the program: whole rows under a full disk, a side file never replaced by
// less, the GUI's recording banner, settings that cannot apply what the knobs cannot show,
// and the emergency stop while the window closes. Offscreen (no GL needed).
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <QApplication>
#include <QJsonArray>
#include <QLabel>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>

#include "../ui/fake_runtime_link.h"
#include "../ui/offscreen_window.h"
#include "config/gains_json.h"
#include "config/json_file.h"
#include "main_window.h"
#include "output/row_file.h"
#include "panels/recording_banner.h"
#include "recording/run_recorder.h"
#include "session/runtime_session.h"
#include "tuning/tuning_panel.h"
#include "ui_settings.h"

namespace cranelab {
namespace {

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// Runs `body` in a child process whose files cannot grow past `limit_bytes` (a full
/// disk); returns the child's exit status. SIGXFSZ is ignored: writes fail with EFBIG.
template <class Body>
int withFileSizeLimit(rlim_t limit_bytes, Body body) {
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    rlimit lim{limit_bytes, RLIM_INFINITY};
    setrlimit(RLIMIT_FSIZE, &lim);
    _exit(body());
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 100 + WTERMSIG(status);
}

std::string rowsOf(int first, int count) {
  std::string rows;
  for (int i = first; i < first + count; ++i) rows += "row " + std::to_string(i) + ",0123456789\n";
  return rows;
}

TEST(RowFile, ABatchTheDiskDoesNotTakeWholeIsCutBackToTheLastWholeRow) {
  QTemporaryDir dir;
  const std::string path = dir.filePath("rows.csv").toStdString();
  constexpr rlim_t kLimit = 1000;
  const std::string all = rowsOf(0, 120);
  // What a full disk at 1000 bytes can hold: the whole rows within it, not a byte more.
  const std::string expected = all.substr(0, all.rfind('\n', kLimit - 1) + 1);
  const auto expected_rows = std::count(expected.begin(), expected.end(), '\n');
  const int child = withFileSizeLimit(kLimit, [&] {
    output::RowFile file(path, output::RowFile::Mode::kInPlace);
    if (!file.append(rowsOf(0, 20), 20)) return 1;    // ~320 bytes: fits
    if (file.append(rowsOf(20, 100), 100)) return 2;  // crosses the limit: refused
    // The disk has room again ("full for a moment"): the file takes nothing more, so
    // no torn row and no gap can follow.
    rlimit lim{RLIM_INFINITY, RLIM_INFINITY};
    setrlimit(RLIMIT_FSIZE, &lim);
    if (file.append(rowsOf(120, 5), 5)) return 3;
    if (file.error().find("File too large") == std::string::npos) return 4;
    return file.rows() == static_cast<std::uint64_t>(expected_rows) ? 0 : 5;
  });
  ASSERT_EQ(child, 0);
  EXPECT_GT(expected_rows, 20);
  EXPECT_EQ(readAll(path), expected) << "exactly the whole rows that fitted";
}

TEST(RowFile, ViaTemporaryLeavesNothingUnderTheFinalNameOnFailure) {
  QTemporaryDir dir;
  const std::string path = dir.filePath("out.csv").toStdString();
  std::ofstream(path) << "previous\n";
  const int child = withFileSizeLimit(100, [&] {
    output::RowFile file(path, output::RowFile::Mode::kViaTemporary);
    file.append(rowsOf(0, 50), 50);
    return file.commit() ? 1 : 0;
  });
  ASSERT_EQ(child, 0);
  EXPECT_EQ(readAll(path), "previous\n");
  EXPECT_FALSE(std::filesystem::exists(path + ".partial"));
}

TEST(RowFile, ProbeNamesThePathAndTheReasonAndChangesNothing) {
  QTemporaryDir dir;
  const std::string existing = dir.filePath("keep.csv").toStdString();
  std::ofstream(existing) << "data\n";
  EXPECT_EQ(output::RowFile::probe(existing), "");
  EXPECT_EQ(readAll(existing), "data\n") << "a probe must not truncate";
  const std::string fresh = dir.filePath("new.csv").toStdString();
  EXPECT_EQ(output::RowFile::probe(fresh), "");
  EXPECT_FALSE(std::filesystem::exists(fresh)) << "a probe leaves no file behind";
  EXPECT_EQ(output::RowFile::probe(dir.path().toStdString()),
            "cannot write '" + dir.path().toStdString() + "': Is a directory");
  EXPECT_EQ(output::RowFile::probe(existing + "/x.csv"),
            "cannot write '" + existing + "/x.csv': Not a directory");
}

TelemetrySample sampleAt(int i) {
  TelemetrySample s;
  s.t_s = i * 1e-3;
  return s;
}

TEST(RunRecorder, ADiskFullDuringARunKeepsWholeRowsAndASideFileThatAgreesWithThem) {
  QTemporaryDir dir;
  const std::string csv = dir.filePath("run.csv").toStdString();
  const int child = withFileSizeLimit(60'000, [&] {
    recording::RunRecorder rec;
    rec.begin(csv, QJsonObject{{"backend", "simulator"}});
    for (int i = 0; i < 2000; ++i) rec.append(sampleAt(i));
    const bool finished = rec.finish({{"end", "test"}});
    return !finished && rec.failure().find("File too large") != std::string::npos ? 0 : 1;
  });
  ASSERT_EQ(child, 0);
  const std::string data = readAll(csv);
  ASSERT_FALSE(data.empty());
  EXPECT_EQ(data.back(), '\n') << "no torn last row";
  std::istringstream lines(data);
  long rows = -1;  // the header
  for (std::string line; std::getline(lines, line); ++rows)
    ASSERT_EQ(std::count(line.begin(), line.end(), ','), 22) << line;  // 23 columns
  const QJsonObject side = config::readJsonObject(recording::RunRecorder::sidePath(csv));
  EXPECT_EQ(side["samples"].toDouble(), rows);
  EXPECT_TRUE(side["write_failed"].toBool());
  EXPECT_GT(rows, 100) << "the rows that fitted are kept";
  EXPECT_LT(rows, 2000);
}

TEST(RunRecorder, ASideFileThatCannotBeReplacedAtTheEndKeepsTheOneOfTheStart) {
  QTemporaryDir dir;
  const std::string csv = dir.filePath("run.csv").toStdString();
  const std::string side = recording::RunRecorder::sidePath(csv);
  const int child = withFileSizeLimit(4'000, [&] {
    recording::RunRecorder rec;
    rec.begin(csv, QJsonObject{{"backend", "simulator"}});  // the start's side file: small
    for (int i = 0; i < 10; ++i) rec.append(sampleAt(i));
    for (int i = 0; i < 200; ++i) rec.note(i, "parameters", QJsonObject{{"epsilon", i}});
    const bool finished = rec.finish();  // the final side file is larger than the limit
    return !finished && rec.failure().find("side file of the start is kept") != std::string::npos
               ? 0
               : 1;
  });
  ASSERT_EQ(child, 0);
  const QJsonObject o = config::readJsonObject(side);  // valid JSON, not 0 bytes
  EXPECT_EQ(o["recording"].toString(), "in progress");
  EXPECT_EQ(o["backend"].toString(), "simulator");
  for (const auto& entry : std::filesystem::directory_iterator(dir.path().toStdString()))
    EXPECT_EQ(entry.path().string().find(".#cl-"), std::string::npos) << entry.path();
}

}  // namespace

namespace ui {
namespace {

/// A folder path that no process can create: its parent is a regular file (root too).
std::string uncreatableFolder(const QTemporaryDir& dir) {
  const std::string file = dir.filePath("a-file").toStdString();
  std::ofstream(file) << "x";
  return file + "/recordings";
}

TEST(RecordingBanner, AnUnwritableFolderRefusesMoveUntilTheOperatorChooses) {
  QTemporaryDir dir;
  app::SessionConfig config;
  config.recording_folder = uncreatableFolder(dir);
  app::RuntimeSession session(config);
  std::string error;
  ASSERT_TRUE(session.connect("sim", &error)) << error;
  MainWindow window(session, PresetIo{}, test::offscreenWindow());
  window.show();
  RecordingBanner* banner = window.recordingBanner();
  ASSERT_TRUE(banner->showingCannotRecord()) << "said at start-up, before any Move";
  EXPECT_TRUE(banner->message()->text().contains("Not a directory"));
  window.tuningPanel()->requestMove();
  QTest::qWait(300);
  EXPECT_EQ(session.status().state, LoopState::kIdle) << "Move refused while not recordable";
  EXPECT_TRUE(banner->isVisible());
  QTest::mouseClick(banner->withoutRecordingButton(), Qt::LeftButton);
  EXPECT_FALSE(banner->isVisible());
  EXPECT_FALSE(session.recordingEnabled());
  window.tuningPanel()->requestMove();
  QTRY_COMPARE_WITH_TIMEOUT(session.status().state, LoopState::kRunning, 1000);
  QTest::qWait(300);  // a status tick
  EXPECT_TRUE(window.statusBar()->findChildren<QLabel*>().size() > 0);
  bool labelled = false;
  for (QLabel* l : window.statusBar()->findChildren<QLabel*>())
    labelled |= l->text().contains("NOT RECORDING");
  EXPECT_TRUE(labelled) << "the status bar says the run is not recorded";
  session.disconnect();
}

TEST(RecordingBanner, AWriteFailureDuringARunStaysUntilAcknowledged) {
  test::FakeRuntimeLink link;
  MainWindow window(link, PresetIo{}, test::offscreenWindow());
  window.show();
  link.recording_failure = "cannot write '/r.csv': No space left on device; stopped after 9 rows";
  QTRY_VERIFY_WITH_TIMEOUT(window.recordingBanner()->showingFailure(), 1000);
  EXPECT_TRUE(window.recordingBanner()->message()->text().contains("No space left on device"));
  QTest::qWait(600);  // several status ticks: it stays
  EXPECT_TRUE(window.recordingBanner()->showingFailure());
  QTest::mouseClick(window.recordingBanner()->acknowledgeButton(), Qt::LeftButton);
  EXPECT_FALSE(window.recordingBanner()->isVisible());
  EXPECT_TRUE(link.recording_failure.empty()) << "acknowledged at the runtime too";
  QTest::qWait(400);
  EXPECT_FALSE(window.recordingBanner()->isVisible());
}

/// Each settings test writes its own settings file (XDG_CONFIG_HOME is a temporary folder).
class SettingsFile : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = settingsFilePath();
    std::filesystem::create_directories(std::filesystem::path(path_.toStdString()).parent_path());
    QFile::remove(path_);
  }
  void TearDown() override { QFile::remove(path_); }
  MainWindowOptions restoring() const {
    MainWindowOptions o = test::offscreenWindow();
    o.restore_settings = true;
    return o;
  }
  QString path_;
};

TEST_F(SettingsFile, AValueOutsideAKnobsRangeFallsBackToTheDefaultAndIsReported) {
  {
    QSettings s;
    s.setValue("tuning/controller", "ismc");
    s.setValue("gains/ismc/lambda1", QStringList{"1e+308", "0.6"});
    s.setValue("tuning/epsilon", "nan");
  }
  test::FakeRuntimeLink link;
  const ControllerSettings shipped = defaultControllerSettings(findController("ismc"));
  const ParameterSchema schema = controllerInfo(shipped.controller).parameters;
  const auto lambda1 = static_cast<std::size_t>(parameterOffset(schema, "lambda1"));
  const auto epsilon = static_cast<std::size_t>(parameterOffset(schema, "epsilon"));
  {
    MainWindow window(link, PresetIo{}, restoring());
    EXPECT_EQ(link.last.controller.controller, shipped.controller);
    EXPECT_EQ(link.last.controller.values[lambda1], shipped.values[lambda1])
        << "1e308 is not applied";
    EXPECT_EQ(link.last.controller.values[lambda1 + 1], shipped.values[lambda1 + 1]);
    EXPECT_EQ(link.last.controller.values[epsilon], 2.0);
    const QString problems = window.settingsProblems().join("\n");
    EXPECT_TRUE(problems.contains("gains/ismc/lambda1")) << problems.toStdString();
    EXPECT_TRUE(problems.contains("tuning/epsilon")) << problems.toStdString();
    EXPECT_TRUE(window.statusBar()->currentMessage().contains("lambda1"));
    window.close();
  }
  QSettings s;
  EXPECT_EQ(s.value("gains/ismc/lambda1").toStringList().value(0).toDouble(),
            shipped.values[lambda1])
      << "the bad value is not saved back";
  EXPECT_EQ(s.value("gains/ismc/epsilon").toDouble(), 2.0);
}

TEST_F(SettingsFile, AHugeSettingsFileIsNeitherReadNorSavedOver) {
  { std::ofstream(path_.toStdString()) << "[tuning]\nepsilon=0.5\n"; }
  std::filesystem::resize_file(path_.toStdString(), 100 * 1024 * 1024);  // sparse: 100 MB
  test::FakeRuntimeLink link;
  {
    MainWindow window(link, PresetIo{}, restoring());
    EXPECT_TRUE(window.settingsProblems().join(" ").contains("too large"));
    window.close();
  }
  EXPECT_EQ(std::filesystem::file_size(path_.toStdString()), 100u * 1024 * 1024)
      << "left as it was";
}

TEST(MainWindowClose, TheEmergencyStopWorksWhileTheWindowCloses) {
  QTemporaryDir dir;
  app::SessionConfig config;
  config.recording_folder = dir.path().toStdString();
  app::RuntimeSession session(config);
  std::string error;
  ASSERT_TRUE(session.connect("sim", &error)) << error;
  MainWindow window(session, PresetIo{}, test::offscreenWindow());
  window.show();
  QApplication::setActiveWindow(&window);
  window.tuningPanel()->requestMove();
  QTRY_COMPARE_WITH_TIMEOUT(session.status().state, LoopState::kRunning, 1000);
  QTest::qWait(500);
  window.close();
  EXPECT_TRUE(window.isVisible()) << "the close waits for the stop ramp";
  QTRY_COMPARE_WITH_TIMEOUT(session.status().state, LoopState::kStopping, 1000);
  QTest::keyClick(QApplication::focusWidget() ? QApplication::focusWidget() : &window,
                  Qt::Key_Escape);
  // The loop takes the command at its next step (a loaded machine may take longer).
  QTRY_COMPARE_WITH_TIMEOUT(session.status().state, LoopState::kEstopped, 1000);
  QTRY_VERIFY_WITH_TIMEOUT(!window.isVisible(), 3000);
  EXPECT_FALSE(session.connected());
}

}  // namespace
}  // namespace ui
}  // namespace cranelab

int main(int argc, char** argv) {
  const QTemporaryDir config_home;  // settings tests never touch the user's settings
  qputenv("XDG_CONFIG_HOME", config_home.path().toUtf8());
  qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  QApplication::setOrganizationName("CraneLabIntegrityTest");
  QApplication::setApplicationName("CraneLabIntegrityTest");
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
