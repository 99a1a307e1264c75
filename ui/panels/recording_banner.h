#pragma once
// The banner that says a run is not (or no longer) recorded. It stays until the operator
// acts: a lab must never find out afterwards that an experiment was not on disk.
// - cannot record (an unwritable folder, a full disk at the start): Move is refused until
//   another folder is chosen, the folder works again, or "Run without recording" is chosen;
// - recording failed (a write error during a run): the file ends at its last whole row;
//   the banner stays until acknowledged.
#include <QWidget>

class QLabel;
class QPushButton;

namespace cranelab::ui {

class RecordingBanner : public QWidget {
  Q_OBJECT
 public:
  explicit RecordingBanner(QWidget* parent = nullptr);
  void showCannotRecord(const QString& reason);
  void showRecordingFailed(const QString& failure);
  bool showingCannotRecord() const { return isVisible() && mode_ == Mode::kCannotRecord; }
  bool showingFailure() const { return isVisible() && mode_ == Mode::kFailed; }
  QLabel* message() const { return message_; }
  QPushButton* chooseFolderButton() const { return choose_folder_; }
  QPushButton* withoutRecordingButton() const { return without_recording_; }
  QPushButton* acknowledgeButton() const { return acknowledge_; }

 signals:
  void chooseFolderRequested();
  void runWithoutRecordingRequested();
  void retryRequested();
  void acknowledged();

 private:
  enum class Mode { kCannotRecord, kFailed };
  Mode mode_ = Mode::kCannotRecord;
  QLabel* message_;
  QPushButton* choose_folder_;
  QPushButton* without_recording_;
  QPushButton* retry_;
  QPushButton* acknowledge_;
};

}  // namespace cranelab::ui
