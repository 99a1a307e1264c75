#pragma once
// Reads a recording (`cranelab run --record`, the GUI) or a `cranelab simulate --out` CSV,
// and its JSON side file if there is one (RunRecorder::sidePath: FILE.json next to
// FILE.csv). No GUI code: `cranelab export` uses it, and the GUI's replay through
// recording/replay_loader.h.
//
// The CSV: a header line of column names, then one line per row, cells separated by ','
// (no quoting: the program never writes a ',' inside a cell). Spaces and tabs around a
// cell and a '\r' before the '\n' are ignored. Every cell is a number ("nan" and "inf"
// included, as the program prints them), except in the text columns (`fault` and
// `controller` of a recording), which hold names. Blank lines at the end are ignored.
// A last line without its newline is a row like any other, except when the side file
// says the recording was still in progress: then it may be torn (kill -9, power loss;
// docs/runtime.md 10.1) and is dropped, with a warning.
//
// Any other deviation (an empty file, no header, a ragged row, a cell that is not a
// number, a side file that is not a JSON object) throws RecordingError naming the file,
// the line and the column and saying what was expected, e.g.
//   'x.csv' line 17, column 'theta': expected a number, got 'abc'
// Memory: 8 bytes per number and 4 per text cell; the file is read in chunks.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <QJsonObject>

namespace cranelab::recording {

struct RecordingError {
  std::string message;
};

/// One column: numbers, or text kept as its distinct values and one index per row (a
/// recording's fault and controller columns hold a handful of names over millions of rows).
struct RecordingColumn {
  std::string name;
  bool is_text = false;
  std::vector<double> numbers;      ///< numeric column: one value per row
  std::vector<std::string> labels;  ///< text column: the distinct texts, in first-seen order
  std::vector<std::uint32_t>
      label_index;  ///< text column: per row, the index of its text in labels

  std::size_t rows() const { return is_text ? label_index.size() : numbers.size(); }
  const std::string& text(std::size_t row) const { return labels[label_index[row]]; }
};

struct Recording {
  std::string csv_path;
  std::string side_path;       ///< where the side file is, or would be
  bool has_side_file = false;  ///< false: no side file, metadata is empty
  QJsonObject metadata;        ///< the side file's top-level object
  std::vector<RecordingColumn> columns;
  std::size_t rows = 0;               ///< data rows (the header not counted)
  std::vector<std::string> warnings;  ///< what was read but looks wrong, e.g. a dropped torn line

  /// The column of that name, or nullptr.
  const RecordingColumn* column(std::string_view name) const;
};

struct RecordingReadOptions {
  /// Columns of text (names), not numbers: those of a recording (TrajectoryCsv).
  std::vector<std::string> text_columns = {"fault", "controller"};
};

/// Reads `csv_path` and its side file; throws RecordingError (see above).
Recording readRecording(const std::string& csv_path, const RecordingReadOptions& options = {});

}  // namespace cranelab::recording
