#include "panels/recording_banner.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>

namespace cranelab::ui {

RecordingBanner::RecordingBanner(QWidget* parent) : QWidget(parent) {
  setObjectName("recordingBanner");
  setAttribute(Qt::WA_StyledBackground);
  setStyleSheet(
      "#recordingBanner { background:#8a4b00; } #recordingBanner QLabel { color:white; "
      "font-weight:bold; }");
  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(6, 4, 6, 4);
  message_ = new QLabel;
  message_->setWordWrap(true);
  message_->setTextFormat(Qt::PlainText);  // a path is shown as it is, never as HTML
  message_->setTextInteractionFlags(Qt::TextSelectableByMouse);  // paths can be copied
  choose_folder_ = new QPushButton(tr("Choose folder…"));
  without_recording_ = new QPushButton(tr("Run without recording"));
  without_recording_->setToolTip(tr("Runs are not recorded until File → Record runs is on again"));
  retry_ = new QPushButton(tr("Check again"));
  acknowledge_ = new QPushButton(tr("Acknowledge"));
  row->addWidget(message_, 1);
  for (QPushButton* b : {choose_folder_, without_recording_, retry_, acknowledge_}) {
    b->setFocusPolicy(Qt::NoFocus);  // Space stays the emergency stop
    row->addWidget(b);
  }
  connect(choose_folder_, &QPushButton::clicked, this, &RecordingBanner::chooseFolderRequested);
  connect(without_recording_, &QPushButton::clicked, this,
          &RecordingBanner::runWithoutRecordingRequested);
  connect(retry_, &QPushButton::clicked, this, &RecordingBanner::retryRequested);
  connect(acknowledge_, &QPushButton::clicked, this, [this] {
    hide();
    emit acknowledged();
  });
  hide();
}

void RecordingBanner::showCannotRecord(const QString& reason) {
  mode_ = Mode::kCannotRecord;
  message_->setText(tr("Runs cannot be recorded: %1. Move is refused until a folder that can "
                       "be written is chosen, or you choose to run without recording.")
                        .arg(reason));
  choose_folder_->show();
  without_recording_->show();
  retry_->show();
  acknowledge_->hide();
  show();
}

void RecordingBanner::showRecordingFailed(const QString& failure) {
  mode_ = Mode::kFailed;
  message_->setText(tr("RECORDING STOPPED: %1. The file ends at its last whole row; the run "
                       "goes on unrecorded. The next run starts a new file.")
                        .arg(failure));
  choose_folder_->show();
  without_recording_->hide();
  retry_->hide();
  acknowledge_->show();
  show();
}

}  // namespace cranelab::ui
