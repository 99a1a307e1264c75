// The reader of recordings and simulation CSVs (app/recording/recording_file.h): what it
// reads, and that bad input is an error naming the file, the line and the column with the
// expected form, never a crash. Also the MATLAB names `cranelab export` gives columns.
#include <fstream>
#include <random>

#include <gtest/gtest.h>
#include <QJsonArray>
#include <QTemporaryDir>

#include "cli/export_command.h"
#include "recording/recording_file.h"

namespace cranelab {
namespace {

using recording::readRecording;
using recording::Recording;
using recording::RecordingError;

class RecordingFileTest : public ::testing::Test {
 protected:
  std::string path(const std::string& name) const {
    return dir_.filePath(name.c_str()).toStdString();
  }
  std::string write(const std::string& name, const std::string& bytes) const {
    const std::string p = path(name);
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  }
  /// The message of the RecordingError that reading `csv` throws ("" if none).
  static std::string errorOf(const std::string& csv) {
    try {
      readRecording(csv);
    } catch (const RecordingError& e) {
      return e.message;
    }
    return "";
  }

 private:
  QTemporaryDir dir_;
};

const char* const kRecordingHeader =
    "t,x,theta,alpha,beta,x_dot,theta_dot,alpha_dot,beta_dot,F_x,F_theta,U_x,U_theta,diag_1,"
    "diag_2,loop_period_us,fault,fresh,controller,x_ref,theta_ref\n";

std::string recordingRow(double t, const char* fault, const char* controller) {
  return std::to_string(t) + ",0.1,0.2,0,0,0,0,0,0,1.5,-2,0.1,-0.2,0.01,0.02,1000.5," + fault +
         ",1," + controller + ",0.3,2.35619449\n";
}

TEST_F(RecordingFileTest, ReadsARecordingWithItsTextColumnsAndSideFile) {
  const std::string csv =
      write("run.csv", std::string(kRecordingHeader) + recordingRow(0, "none", "ismc") +
                           recordingRow(0.001, "none", "ismc") +
                           recordingRow(0.002, "emergency_stop", "smc"));
  write("run.json", R"({"backend": "simulator", "samples": 3,
                        "parameters": {"controller": "ismc", "xd_m": 0.3},
                        "events": [{"t_s": 0.5, "event": "parameters"}]})");
  const Recording r = readRecording(csv);
  EXPECT_EQ(r.rows, 3u);
  ASSERT_EQ(r.columns.size(), 21u);
  EXPECT_TRUE(r.has_side_file);
  EXPECT_TRUE(r.warnings.empty());
  EXPECT_EQ(r.metadata["backend"].toString(), "simulator");
  EXPECT_EQ(r.metadata["parameters"].toObject()["xd_m"].toDouble(), 0.3);
  const recording::RecordingColumn* fault = r.column("fault");
  ASSERT_NE(fault, nullptr);
  EXPECT_TRUE(fault->is_text);
  EXPECT_EQ(fault->rows(), 3u);
  EXPECT_EQ(fault->text(0), "none");
  EXPECT_EQ(fault->text(2), "emergency_stop");
  EXPECT_EQ(fault->labels.size(), 2u);  // each distinct text kept once
  EXPECT_EQ(r.column("controller")->text(2), "smc");
  const recording::RecordingColumn* t = r.column("t");
  ASSERT_NE(t, nullptr);
  EXPECT_FALSE(t->is_text);
  EXPECT_EQ(t->numbers, (std::vector<double>{0, 0.001, 0.002}));
  EXPECT_EQ(r.column("theta_ref")->numbers[1], 2.35619449);
  EXPECT_EQ(r.column("F_theta")->numbers[0], -2.0);
  EXPECT_EQ(r.column("nonexistent"), nullptr);
}

TEST_F(RecordingFileTest, ASimulationCsvWithoutSideFileHasEmptyMetadata) {
  const std::string csv = write("sim.csv", "t,x,s_1\n0.000000,0,nan\n0.001000,1e-3,-inf\n");
  const Recording r = readRecording(csv);
  EXPECT_FALSE(r.has_side_file);
  EXPECT_TRUE(r.metadata.isEmpty());
  EXPECT_EQ(r.side_path, path("sim.json"));
  EXPECT_EQ(r.rows, 2u);
  EXPECT_TRUE(std::isnan(r.column("s_1")->numbers[0]));
  EXPECT_EQ(r.column("s_1")->numbers[1], -INFINITY);
}

TEST_F(RecordingFileTest, AHeaderOnlyFileHasNoRows) {
  const Recording r = readRecording(write("empty_run.csv", "t,x,fault\n"));
  EXPECT_EQ(r.rows, 0u);
  EXPECT_EQ(r.columns.size(), 3u);
}

TEST_F(RecordingFileTest, ALastLineWithoutNewlineIsARow) {
  const Recording r = readRecording(write("a.csv", "t,x\n0,1\n0.001,2"));
  EXPECT_EQ(r.rows, 2u);
  EXPECT_EQ(r.column("x")->numbers.back(), 2.0);
  EXPECT_TRUE(r.warnings.empty());
}

TEST_F(RecordingFileTest, ATornLastLineOfARecordingInProgressIsDropped) {
  const std::string csv = write("live.csv", "t,x\n0,1\n0.001,2\n0.002,3.1");  // "3.14159" cut
  write("live.json", R"({"recording": "in progress"})");
  const Recording r = readRecording(csv);
  EXPECT_EQ(r.rows, 2u);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("'" + csv + "' line 4 has no newline"), std::string::npos)
      << r.warnings[0];
}

TEST_F(RecordingFileTest, CrLfSpacesAroundCellsAndBlankLinesAtTheEndAreTolerated) {
  const Recording r = readRecording(write("crlf.csv", "t, x ,fault\r\n0, +1.5 ,none\r\n\r\n\n"));
  EXPECT_EQ(r.rows, 1u);
  EXPECT_EQ(r.column("x")->numbers[0], 1.5);
  EXPECT_EQ(r.column("fault")->text(0), "none");
}

TEST_F(RecordingFileTest, TheSideFileSayingOtherwiseIsAWarning) {
  const std::string csv = write("short.csv", "t\n0\n");
  write("short.json", R"({"samples": 5})");
  const Recording r = readRecording(csv);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("says 5 samples"), std::string::npos) << r.warnings[0];
}

TEST_F(RecordingFileTest, ABadNumberNamesTheFileTheLineAndTheColumn) {
  std::string text = "t,x,theta\n";
  for (int i = 0; i < 15; ++i) text += "0,0,0\n";
  text += "0,0,abc\n";  // line 17
  const std::string csv = write("x.csv", text);
  EXPECT_EQ(errorOf(csv), "'" + csv + "' line 17, column 'theta': expected a number, got 'abc'");
}

TEST_F(RecordingFileTest, BadInputIsAnErrorNamingTheLineAndTheExpectedForm) {
  const struct {
    const char* name;
    std::string bytes;
    std::string expected;  // a part of the message, after "'PATH'"
  } cases[] = {
      {"empty.csv", "", " is empty: expected a header line of column names"},
      {"blank.csv", "\n\n", " line 1 is empty: expected a header line of column names"},
      {"numbers.csv", "0,1,2\n3,4,5\n",
       " line 1: expected a header line of column names, got numbers ('0,1,2')"},
      {"noname.csv", "t,,x\n", " line 1, column 2: expected a column name, got an empty cell"},
      {"twice.csv", "t,x,x\n",
       " line 1, column 3: expected a column name of its own, got 'x' again (as column 2)"},
      {"binary.csv",
       std::string("\x7f"
                   "ELF\x02\x01\x01\0\0\0",
                   10),
       " line 1: expected a header line of column names, got binary data"},
      {"ragged.csv", "t,x,y\n0,1,2\n0,1\n",
       " line 3: expected 3 cells (one per column of the header), got 2"},
      {"long.csv", "t,x\n0,1,2,3\n",
       " line 2: expected 2 cells (one per column of the header), got 4"},
      {"torn.csv", "t,x,y\n0,1,2\n0,1",
       " line 3: expected 3 cells (one per column of the header), got 2"},
      {"emptycell.csv", "t,x\n0,\n", " line 2, column 'x': expected a number, got ''"},
      {"gap.csv", "t,x\n0,1\n\n0,2\n", " line 3: expected 2 cells, got an empty line"},
      {"unit.csv", "t,x\n0,0.3m\n", " line 2, column 'x': expected a number, got '0.3m'"},
      {"huge.csv", "t,x\n0,1e999\n", " line 2, column 'x': expected a number, got '1e999'"},
      {"comma.csv", "t,x\n0,\"1,5\"\n", " line 2: expected 2 cells"},
  };
  for (const auto& c : cases) {
    const std::string csv = write(c.name, c.bytes);
    const std::string message = errorOf(csv);
    EXPECT_EQ(message.rfind("'" + csv + "'", 0), 0u) << c.name << ": " << message;
    EXPECT_NE(message.find(c.expected), std::string::npos) << c.name << ": " << message;
  }
}

TEST_F(RecordingFileTest, AFileThatCannotBeReadIsNamedWithTheReason) {
  EXPECT_EQ(errorOf(path("missing.csv")),
            "cannot read '" + path("missing.csv") + "': No such file or directory");
  EXPECT_EQ(errorOf(path("")), "cannot read '" + path("") + "': is a folder, not a file");
  EXPECT_NE(errorOf("/dev/null").find("not a regular file"), std::string::npos);
  EXPECT_NE(errorOf("").find("empty file name"), std::string::npos);
}

TEST_F(RecordingFileTest, ALineLongerThanOneMebibyteIsRefused) {
  const std::string csv = write("noline.csv", "t,x\n" + std::string(3 << 20, '7'));
  EXPECT_NE(errorOf(csv).find("line 2: longer than 1 MiB"), std::string::npos) << errorOf(csv);
}

TEST_F(RecordingFileTest, ABadSideFileIsAnErrorNamingIt) {
  const std::string csv = write("run.csv", "t\n0\n");
  write("run.json", R"({"backend": )");
  EXPECT_NE(errorOf(csv).find("side file '" + path("run.json") + "': not valid JSON"),
            std::string::npos)
      << errorOf(csv);
  write("run.json", "[1, 2]");
  EXPECT_NE(errorOf(csv).find("side file '" + path("run.json") + "': expected a JSON object"),
            std::string::npos)
      << errorOf(csv);
}

TEST_F(RecordingFileTest, RandomBytesAreReadOrRefusedNeverACrash) {
  std::mt19937 random(11);
  const std::string alphabet = "0123456789.,-+eEnaif\n\r\t x_";
  for (int i = 0; i < 500; ++i) {
    std::string bytes;
    const int n = static_cast<int>(random() % 200);
    for (int k = 0; k < n; ++k)
      bytes +=
          i % 5 == 0 ? static_cast<char>(random() % 256) : alphabet[random() % alphabet.size()];
    const std::string csv = write("random.csv", bytes);
    try {
      const Recording r = readRecording(csv);
      for (const auto& c : r.columns) EXPECT_EQ(c.rows(), r.rows);
    } catch (const RecordingError& e) {
      EXPECT_FALSE(e.message.empty());
    }
  }
}

TEST(MatlabNames, InvalidNamesAreMappedAndMadeUnique) {
  EXPECT_EQ(
      cli::matlabNames({"t", "x_dot", "1st", "end", "F x", "theta°", "_a", "for_x"}),
      (std::vector<std::string>{"t", "x_dot", "x1st", "xEnd", "F_x", "theta_", "x_a", "for_x"}));
  // Names that collide after mapping, or with a reserved one, get a suffix.
  EXPECT_EQ(cli::matlabNames({"a-b", "a_b", "a b", "metadata"}, {"metadata"}),
            (std::vector<std::string>{"a_b", "a_b_1", "a_b_2", "metadata_1"}));
  const std::vector<std::string> longer =
      cli::matlabNames({std::string(70, 'y'), std::string(64, 'y')});
  EXPECT_EQ(longer[0], std::string(63, 'y'));
  EXPECT_EQ(longer[1], std::string(61, 'y') + "_1");
}

}  // namespace
}  // namespace cranelab
