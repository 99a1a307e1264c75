#include "panels/experiment_panel.h"

#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>

namespace cranelab::ui {

ExperimentPanel::ExperimentPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* box = new QGroupBox(tr("Experiment"));
  auto* column = new QVBoxLayout(box);
  open_ = new QPushButton(tr("Open…"));
  open_->setToolTip(tr("An experiment file (docs/experiments.md): moves, waits, settles, pushes"));
  run_ = new QPushButton(tr("Run"));
  run_->setToolTip(tr("Runs the experiment from its first step; the drives come on"));
  abort_ = new QPushButton(tr("Abort"));
  abort_->setToolTip(tr("Emergency stop: PWM zero at once, latched until Reset"));
  abort_->setStyleSheet("QPushButton:enabled { color: white; background: #b3261e; }");
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(open_);
  buttons->addWidget(run_);
  buttons->addWidget(abort_);
  name_ = new QLabel(tr("No experiment loaded"));
  name_->setWordWrap(true);
  bar_ = new QProgressBar;
  bar_->setFormat(tr("%v of %m steps"));
  bar_->setRange(0, 1);
  bar_->setValue(0);
  step_ = new QLabel;
  event_ = new QLabel;
  problem_ = new QLabel;
  problem_->setWordWrap(true);
  problem_->setStyleSheet("color: #b3261e;");
  for (QLabel* l : {step_, event_}) l->setWordWrap(true);
  column->addLayout(buttons);
  column->addWidget(name_);
  column->addWidget(bar_);
  column->addWidget(step_);
  column->addWidget(event_);
  column->addWidget(problem_);
  layout->addWidget(box);
  connect(open_, &QPushButton::clicked, this, &ExperimentPanel::openRequested);
  connect(run_, &QPushButton::clicked, this, &ExperimentPanel::runRequested);
  connect(abort_, &QPushButton::clicked, this, &ExperimentPanel::abortRequested);
  display(ExperimentProgress{}, false, true);
}

void ExperimentPanel::display(const ExperimentProgress& p, bool available, bool idle) {
  open_->setEnabled(available && !p.running);
  run_->setEnabled(available && p.loaded && !p.running && idle);
  abort_->setEnabled(available && p.running);
  name_->setText(p.loaded ? tr("%1 (%2 steps)").arg(QString::fromStdString(p.name)).arg(p.steps)
                          : tr("No experiment loaded"));
  name_->setToolTip(QString::fromStdString(p.path));
  bar_->setRange(0, std::max(1, p.steps));
  bar_->setTextVisible(p.loaded);
  bar_->setValue(std::min(p.done, std::max(1, p.steps)));
  if (p.running)
    step_->setText(QString::fromStdString(p.current_text));
  else if (p.finished)
    step_->setText(
        p.succeeded
            ? tr("Completed")
            : tr("Did not complete: stopped in step %1 of %2").arg(p.done + 1).arg(p.steps));
  else
    step_->setText(p.loaded ? tr("Ready") : QString());
  event_->setText(QString::fromStdString(p.last_event));
}

void ExperimentPanel::showProblem(const QString& text) {
  problem_->setText(text);
}

}  // namespace cranelab::ui
