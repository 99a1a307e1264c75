#pragma once
// The Experiment panel (docs/experiments.md, docs/gui.md): open an experiment file, run it,
// abort it (emergency-stop semantics), and follow it: a progress bar over its steps, the
// step running now, the newest event. It shows what an ExperimentProgress says; the main
// window feeds it at its status rate and acts on its signals through ExperimentControls.
#include <QWidget>

#include "session/experiment_controls.h"

class QLabel;
class QProgressBar;
class QPushButton;

namespace cranelab::ui {

class ExperimentPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ExperimentPanel(QWidget* parent = nullptr);
  /// What to display; `available` false greys everything (no link that runs experiments);
  /// Run is offered only with the loop `idle` (drives off, no fault or e-stop latched).
  void display(const ExperimentProgress& progress, bool available, bool idle);
  /// One line under the bar: a refusal or a load error, until the next problem or load.
  void showProblem(const QString& text);

  QPushButton* openButton() const { return open_; }
  QPushButton* runButton() const { return run_; }
  QPushButton* abortButton() const { return abort_; }
  QProgressBar* progressBar() const { return bar_; }
  QLabel* stepLabel() const { return step_; }

 signals:
  void openRequested();
  void runRequested();
  void abortRequested();

 private:
  QPushButton* open_;
  QPushButton* run_;
  QPushButton* abort_;
  QLabel* name_;
  QProgressBar* bar_;
  QLabel* step_;
  QLabel* event_;
  QLabel* problem_;
};

}  // namespace cranelab::ui
