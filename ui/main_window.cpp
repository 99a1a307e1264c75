#include "main_window.h"

#include <algorithm>
#include <ctime>

#include <QApplication>
#include <QCloseEvent>
#include <QDesktopServices>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPainter>
#include <QPushButton>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QShortcut>
#include <QSplitter>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QUrl>
#include <QVBoxLayout>

#include "emergency_stop_keys.h"
#include "panels/connection_panel.h"
#include "panels/experiment_panel.h"
#include "panels/metrics_panel.h"
#include "panels/recording_banner.h"
#include "panels/replay_bar.h"
#include "panels/run_controls.h"
#include "panels/runs_panel.h"
#include "panels/simulator_panel.h"
#include "plots/comparison_export.h"
#include "plots/live_plot_panel.h"
#include "plots/sliding_mode_view.h"
#include "session/recording_source.h"
#include "session/run_comparison.h"
#include "ui_settings.h"
#include "view3d/crane_view_3d.h"

#ifndef CRANELAB_VERSION
#define CRANELAB_VERSION "unknown"
#endif

namespace cranelab::ui {
namespace {
double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + ts.tv_nsec * 1e-9;
}

/// A warning whose text is shown as typed: texts that come from a device or the OS (a
/// firmware name, a path) must not be read as HTML.
void warnPlain(QWidget* parent, const QString& title, const QString& text) {
  QMessageBox box(QMessageBox::Warning, title, text, QMessageBox::Ok, parent);
  box.setTextFormat(Qt::PlainText);
  box.exec();
}

QDockWidget* dock(const QString& title, const QString& name, QWidget* content, QMainWindow* w) {
  auto* d = new QDockWidget(title, w);
  d->setObjectName(name);  // QSettings restores dock positions by object name
  d->setWidget(content);
  // Closable: on a small screen a panel can be put away (View → Panels brings it back).
  d->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable |
                 QDockWidget::DockWidgetClosable);
  return d;
}
}  // namespace

MainWindow::MainWindow(RuntimeLink& link, PresetIo presets, const MainWindowOptions& options,
                       QWidget* parent)
    : QMainWindow(parent), link_(link), options_(options) {
  setWindowTitle(tr("CraneLab — tower crane control"));
  tuning_ = new TuningPanel;
  tuning_->setNominalModel(options_.nominal_model, options_.crane, options_.crane_source);
  tuning_->setPresetIo(std::move(presets));
  buildCentre();
  buildDocks();
  buildSlidingModeDock();
  buildRunsDock();
  buildMenus();
  installShortcuts();
  wireSignals();
  wireRecording();
  fitToScreen();
  if (options_.restore_settings) restoreSettings();
  link_.setParameters(tuning_->appliedParameters());
  wireSlidingMode();
  connectAtStart();
  checkRecordingFolder();
  if (!settings_problems_.isEmpty())
    statusBar()->showMessage(tr("Settings: %1").arg(settings_problems_.join(" | ")), 30000);

  frame_timer_ = new QTimer(this);
  frame_timer_->setTimerType(Qt::PreciseTimer);
  connect(frame_timer_, &QTimer::timeout, this, &MainWindow::onFrame);
  frame_timer_->start(options_.frame_interval_ms);
  status_timer_ = new QTimer(this);
  connect(status_timer_, &QTimer::timeout, this, &MainWindow::onStatusTick);
  status_timer_->start(200);
  fps_clock_.start();
  cpu_mark_s_ = threadCpuSeconds();
  resetAverages();
  onStatusTick();
  // Start with the focus away from the port path (the one free-text field, where Space types).
  run_->setFocus();
}

MainWindow::~MainWindow() = default;

void MainWindow::buildCentre() {
  auto* centre = new QWidget;
  auto* layout = new QVBoxLayout(centre);
  layout->setContentsMargins(2, 2, 2, 2);
  fault_banner_ = new QLabel;
  fault_banner_->setObjectName("faultBanner");
  fault_banner_->setStyleSheet("background:#b00000; color:white; font-weight:bold; padding:6px;");
  fault_banner_->setWordWrap(true);
  fault_banner_->setTextFormat(Qt::PlainText);  // details may quote a device
  fault_banner_->hide();
  layout->addWidget(fault_banner_);
  recording_banner_ = new RecordingBanner;
  layout->addWidget(recording_banner_);
  replay_bar_ = new ReplayBar;
  replay_bar_->setObjectName("replayBar");
  replay_bar_->setAutoFillBackground(true);
  replay_bar_->setStyleSheet("#replayBar { background: #dce8f7; }");
  replay_bar_->hide();
  layout->addWidget(replay_bar_);
  auto* split = new QSplitter(Qt::Horizontal);
  split->setObjectName("centreSplitter");
  centre_split_ = split;
  if (options_.with_3d_view) {
    view3d_ = new CraneView3D(options_.crane.cable_length_m);
    // One clock for the whole window: the 3D view repaints on the frame timer together
    // with the plots, so each frame composes the GL window once (with software GL the
    // composition of the whole window is what costs).
    view3d_->setFrameRate(0);
    view3d_->setMinimumSize(240, 200);  // small enough for a 1366×768 laptop
    view3d_->setToolTip(tr("Drag: orbit; right-drag: zoom; middle-drag: pan; Ctrl+R: reset view"));
    split->addWidget(view3d_);
  } else {
    auto* placeholder = new QLabel(tr("3D view needs OpenGL (not available on this platform)"));
    placeholder->setAlignment(Qt::AlignCenter);
    split->addWidget(placeholder);
  }
  plots_ = new LivePlotPanel;
  split->addWidget(plots_);
  split->setStretchFactor(0, 5);
  split->setStretchFactor(1, 4);
  layout->addWidget(split, 1);
  setCentralWidget(centre);
}

void MainWindow::buildDocks() {
  run_ = new RunControls;
  auto* bar = new QToolBar(tr("Run"));
  bar->setObjectName("runToolbar");
  bar->setMovable(false);
  bar->addWidget(run_);
  addToolBar(Qt::TopToolBarArea, bar);

  auto* scroll = new QScrollArea;
  scroll->setWidget(tuning_);
  scroll->setWidgetResizable(true);
  scroll->setMinimumWidth(300);
  tuning_dock_ = dock(tr("Controller and gains"), "tuningDock", scroll, this);
  addDockWidget(Qt::RightDockWidgetArea, tuning_dock_);

  auto* left = new QWidget;
  auto* column = new QVBoxLayout(left);
  connection_ = new ConnectionPanel;
  metrics_ = new MetricsPanel;
  simulator_ = new SimulatorPanel;
  experiment_ = new ExperimentPanel;
  column->addWidget(connection_);
  column->addWidget(metrics_);
  column->addWidget(experiment_);
  column->addWidget(simulator_);
  column->addStretch(1);
  auto* left_scroll = new QScrollArea;  // scrolls instead of pushing the window off a laptop screen
  left_scroll->setWidget(left);
  left_scroll->setWidgetResizable(true);
  left_scroll->setFrameShape(QFrame::NoFrame);
  // The dock keeps the width of its widest state: a shorter status text on Disconnect must
  // not narrow it and make the buttons jump.
  left_scroll->setMinimumWidth(left->sizeHint().width() + 12);
  crane_dock_ = dock(tr("Crane"), "craneDock", left_scroll, this);
  addDockWidget(Qt::LeftDockWidgetArea, crane_dock_);

  status_label_ = new QLabel;
  recording_label_ = new QLabel;
  statusBar()->addWidget(status_label_, 1);
  statusBar()->addPermanentWidget(recording_label_);
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  plots_->addExportActions(file);  // PNG… (Ctrl+E, 1×–4×), SVG…, visible window as CSV…
  file->addAction(tr("Open experiment…"), this, &MainWindow::openExperiment);
  open_recording_ = file->addAction(tr("Open recording…"), QKeySequence::Open, this,
                                    &MainWindow::chooseRecording);
  open_recording_->setEnabled(false);  // until setRecordingSource()
  overlay_recording_ = file->addAction(tr("Overlay recording…"), this, &MainWindow::chooseOverlay);
  overlay_recording_->setEnabled(false);  // while replaying
  file->addAction(tr("Open recordings folder"), this, &MainWindow::openRecordingFolder);
  file->addAction(tr("Recording folder…"), this, &MainWindow::chooseRecordingFolder);
  record_runs_ = file->addAction(tr("Record runs"));
  record_runs_->setCheckable(true);
  record_runs_->setChecked(true);
  record_runs_->setToolTip(tr("Every run is recorded (CSV + JSON side file) unless this is off"));
  file->addSeparator();
  file->addAction(tr("Quit"), QKeySequence::Quit, this, &QWidget::close);
  QMenu* view = menuBar()->addMenu(tr("&View"));
  QMenu* panels = view->addMenu(tr("Panels"));
  panels->addAction(crane_dock_->toggleViewAction());
  panels->addAction(tuning_dock_->toggleViewAction());
  panels->addAction(sliding_dock_->toggleViewAction());
  panels->addAction(runs_dock_->toggleViewAction());
  view->addAction(tr("Reset 3D view"), QKeySequence(Qt::CTRL | Qt::Key_R), this, [this] {
    if (view3d_) view3d_->resetView();
  });
  view->addAction(plots_->pauseAction());      // Ctrl+P, in step with the Pause box
  view->addAction(plots_->autoRangeAction());  // Ctrl+A, even from a focused number box
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("About CraneLab"), this, &MainWindow::showAbout);
}

namespace {
constexpr int kRunsDockWidth = 520;  // px
}  // namespace

void MainWindow::buildRunsDock() {
  runs_panel_ = new RunsPanel;
  runs_dock_ = dock(tr("Runs"), "runsDock", runs_panel_, this);
  // A tab over the gains (a replay tunes nothing): shown and raised when a recording is
  // opened, hidden again when the replay ends.
  addDockWidget(Qt::RightDockWidgetArea, runs_dock_);
  tabifyDockWidget(tuning_dock_, runs_dock_);
  runs_dock_->hide();
  connect(runs_panel_, &RunsPanel::alignmentChanged, this, &MainWindow::drawOverlays);
  connect(runs_panel_, &RunsPanel::exportComparisonRequested, this, [this](const QString& path) {
    if (const QString error = exportComparisonTo(path); !error.isEmpty())
      warnPlain(this, tr("Export comparison"), error);
  });
}

QString MainWindow::exportComparisonTo(const QString& path) {
  return exportComparison(plots_, runs_panel_->table(), comparedColours(), path);
}

QList<QColor> MainWindow::comparedColours() const {
  QList<QColor> colours{QColor()};  // the replayed run: the plots' own colours
  for (std::size_t k = 0; k < overlay_runs_.size(); ++k)
    colours << LivePlotPanel::overlayColor(static_cast<int>(k));
  return colours;
}

void MainWindow::compareRuns() {
  std::vector<const ReplayRun*> runs;
  if (replay_) runs.push_back(replay_.get());
  for (const auto& run : overlay_runs_) runs.push_back(run.get());
  runs_panel_->setRuns(runs, comparedColours());
}

void MainWindow::drawOverlays() {
  plots_->clearOverlays();
  const ComparisonTable& table = runs_panel_->table();
  for (std::size_t k = 0; k < overlay_runs_.size(); ++k)
    plots_->addOverlay(QString::fromStdString(overlay_runs_[k]->title), overlay_runs_[k]->samples,
                       table.shiftOf(static_cast<int>(k) + 1));
}

void MainWindow::buildSlidingModeDock() {
  sliding_ = new SlidingModeView;
  sliding_dock_ = dock(tr("Sliding mode"), "slidingModeDock", sliding_, this);
  // Under the 3D view and the plots, with their width for the time plots; hidden until
  // View → Panels shows it (restoreState() then remembers it like the other docks).
  addDockWidget(Qt::BottomDockWidgetArea, sliding_dock_);
  sliding_dock_->hide();
}

void MainWindow::feedSlidingModeFromPanel() {
  // Every controller's values first (a replay whose side file names none takes them),
  // then the set the runtime has, which a held-back set does not replace.
  for (ControllerId id = 0; id < static_cast<ControllerId>(controllerRegistry().size()); ++id)
    sliding_->setControllerSettings(tuning_->settingsFor(id));
  const RuntimeParameters applied = tuning_->appliedParameters();
  sliding_->setControllerSettings(applied.controller);
  sliding_->setCurrentController(applied.controller.controller);
}

void MainWindow::wireSlidingMode() {
  feedSlidingModeFromPanel();
  const auto follow = [this](const RuntimeParameters& p) {
    if (replay_ && !replay_->settings.empty()) return;  // the recording's values stand
    sliding_->setControllerSettings(p.controller);
    sliding_->setCurrentController(p.controller.controller);
  };
  connect(tuning_, &TuningPanel::parametersChanged, this, follow);
  connect(tuning_, &TuningPanel::moveRequested, this, follow);
  // Shown during a replay: it kept nothing while hidden, so it gets the slider's window.
  connect(sliding_, &SlidingModeView::becameVisible, this, [this] {
    if (replay_) showReplayAt(replay_bar_->time());
  });
}

void MainWindow::installShortcuts() {
  // The emergency stop must work whatever has focus, modal dialogs included.
  auto* keys = new EmergencyStopKeys(this);
  connect(keys, &EmergencyStopKeys::triggered, this, &MainWindow::emergencyStop);
}

void MainWindow::wireSignals() {
  connect(tuning_, &TuningPanel::parametersChanged, this,
          [this](const RuntimeParameters& p) { link_.setParameters(p); });
  connect(tuning_, &TuningPanel::moveRequested, this, [this](const RuntimeParameters& p) {
    link_.setParameters(p);
    move_.beginMove(p.setpoint);
    metrics_->clearMetrics();
    if (view3d_) view3d_->setTarget(p.setpoint[0], p.setpoint[1]);
    if (link_.status().state == LoopState::kIdle) startRun();
  });
  connect(tuning_, &TuningPanel::presetMessage, this,
          [this](const QString& m) { statusBar()->showMessage(m, 8000); });
  connect(tuning_, &TuningPanel::presetError, this,
          [this](const QString& m) { warnPlain(this, tr("Preset"), m); });
  connect(run_, &RunControls::startRequested, this, &MainWindow::startRun);
  connect(run_, &RunControls::stopRequested, this, [this] { link_.stop(); });
  connect(run_, &RunControls::resetRequested, this, [this] {
    link_.reset();
    fault_banner_->hide();
    shown_fault_ = FaultCode::kNone;
    statusBar()->clearMessage();  // "latched until Reset" is no longer true
  });
  connect(run_, &RunControls::emergencyStopRequested, this, &MainWindow::emergencyStop);
  connect(connection_, &ConnectionPanel::connectRequested, this, &MainWindow::connectTo);
  connect(connection_, &ConnectionPanel::disconnectRequested, this, [this] {
    link_.disconnect();
    if (view3d_) view3d_->setStale(true);  // nothing is measured any more
  });
  connect(simulator_, &SimulatorPanel::pushRequested, this, [this](Coord axis, double delta) {
    SimulatorControls* sim = link_.simulatorControls();
    if (!sim) return;  // a real crane: the panel is greyed, nothing to push
    sim->pushPayload(axis, delta);
    move_.notePush();  // the move's metrics stop at the push (section 10 of gui.md)
  });
  connect(simulator_, &SimulatorPanel::optionsChanged, this, &MainWindow::applySimulatorOptions);
  connect(simulator_, &SimulatorPanel::ghostChanged, this, [this](const GhostSettings& ghost) {
    SimulatorControls* sim = link_.simulatorControls();
    std::string error = "not connected to the simulator";
    if (sim && sim->setGhost(ghost, &error)) return;
    if (!ghost.enabled) return;          // nothing runs: nothing to say
    simulator_->setGhostChecked(false);  // shows what runs: no ghost
    statusBar()->showMessage(
        tr("Ghost crane not switched on: %1").arg(QString::fromStdString(error)), 8000);
  });
  connect(simulator_, &SimulatorPanel::ghostGainsRequested, this, [this](ControllerId id) {
    simulator_->setGhostGains(tuning_->settingsFor(id), tr("gains copied from the panel"));
  });
  connect(experiment_, &ExperimentPanel::openRequested, this, &MainWindow::openExperiment);
  connect(replay_bar_, &ReplayBar::timeChanged, this, &MainWindow::showReplayAt);
  connect(replay_bar_, &ReplayBar::liveRequested, this, &MainWindow::leaveReplay);
  connect(experiment_, &ExperimentPanel::runRequested, this, &MainWindow::runExperiment);
  connect(experiment_, &ExperimentPanel::abortRequested, this, &MainWindow::emergencyStop);
  connect(simulator_, &SimulatorPanel::resetCraneRequested, this, [this] {
    std::string error = "not connected to the simulator";
    SimulatorControls* sim = link_.simulatorControls();
    if (!sim || !sim->resetCrane(&error)) {
      statusBar()->showMessage(tr("Crane not reset: %1").arg(QString::fromStdString(error)), 8000);
      return;
    }
    plots_->clear();  // a new connection: the loop's clock starts at 0 again
    move_ = MoveTracker{};
    link_.setParameters(tuning_->appliedParameters());
    statusBar()->showMessage(tr("Simulated crane reset to rest"), 5000);
  });
}

void MainWindow::connectAtStart() {
  if (!options_.start_backend.isEmpty()) {
    // `cranelab gui --backend URI`, e.g. a lab PC started straight onto its rig with
    // serial:/dev/ttyACM0: connect to that, whatever was selected last time.
    connection_->selectBackend(options_.start_backend);
    connectTo(options_.start_backend);
    return;
  }
  if (options_.connect_simulator && !connection_->serialSelected())
    connectTo(connection_->selectedBackend());
}

void MainWindow::fitToScreen() {
  const QScreen* s = screen() ? screen() : QGuiApplication::primaryScreen();
  const QSize available = s ? s->availableGeometry().size() : QSize(1500, 950);
  const QSize preferred(1500, 950);
  resize(preferred.boundedTo(available));
  if (available.width() >= 1600) return;
  // A laptop screen: the two docks share the right side as tabs, which leaves the 3D view
  // and the plots the width they need; the run toolbar (E-stop first) stays on top.
  tabifyDockWidget(tuning_dock_, crane_dock_);
  tuning_dock_->raise();
}

void MainWindow::applySimulatorOptions(const SimulatorOptions& options) {
  std::string error;
  SimulatorControls* sim = link_.simulatorControls();
  if (!sim || sim->setOptions(options, &error)) {
    simulator_applied_ = options;  // off the simulator: used at the next connect
    if (view3d_ && sim) view3d_->setPayloadMassScale(options.payload_mass_scale);
    return;
  }
  // Refused (a run is going on): the switches must keep showing what the plant runs with.
  simulator_->setOptions(simulator_applied_);
  statusBar()->showMessage(
      tr("Simulator options not applied: %1").arg(QString::fromStdString(error)), 8000);
}

void MainWindow::connectTo(const QString& backend_uri) {
  endReplay();  // the plots and the 3D view become live again
  live_backend_ = backend_uri;
  plots_->clear();  // a new connection restarts the loop's clock at 0
  move_ = MoveTracker{};
  std::string error;
  const bool connected = link_.connect(backend_uri.toStdString(), &error);
  SimulatorControls* sim = connected ? link_.simulatorControls() : nullptr;
  if (sim && !(sim->options() == simulator_->options()) &&
      !sim->setOptions(simulator_->options(), &error)) {
    simulator_->setOptions(sim->options());  // the switches show what the plant runs with
    statusBar()->showMessage(
        tr("Simulator options not applied: %1").arg(QString::fromStdString(error)), 8000);
  }
  if (sim) simulator_applied_ = sim->options();
  if (sim && !(sim->ghost() == simulator_->ghost()) && !sim->setGhost(simulator_->ghost(), &error))
    simulator_->setGhostChecked(false);
  // Anything but a simulation is a real crane: a red set is held back before it can reach
  // it. Set before the parameters below; the drives are off until Move.
  tuning_->setOnRealHardware(connected && !sim);
  if (view3d_) {
    view3d_->setStale(!connected);
    // A real payload's mass is not known here: the nominal one is drawn.
    view3d_->setPayloadMassScale(sim ? simulator_applied_.payload_mass_scale : 1.0);
  }
  if (!connected) {
    warnPlain(this, tr("Connection"),
              tr("Could not connect to %1:\n%2").arg(backend_uri, QString::fromStdString(error)));
    return;
  }
  link_.setParameters(tuning_->appliedParameters());
  if (view3d_)
    view3d_->setTarget(tuning_->appliedParameters().setpoint[0],
                       tuning_->appliedParameters().setpoint[1]);
}

void MainWindow::startRun() {
  if (!move_.active()) move_.beginMove(tuning_->appliedParameters().setpoint);
  link_.setParameters(tuning_->appliedParameters());
  std::string why_not;
  if (link_.start(&why_not)) return;
  const QString why = QString::fromStdString(why_not);
  if (link_.connected()) recording_banner_->showCannotRecord(why);
  statusBar()->showMessage(tr("Not started: %1").arg(why), 10000);
}

void MainWindow::wireRecording() {
  connect(recording_banner_, &RecordingBanner::chooseFolderRequested, this,
          &MainWindow::chooseRecordingFolder);
  connect(recording_banner_, &RecordingBanner::retryRequested, this,
          &MainWindow::checkRecordingFolder);
  connect(recording_banner_, &RecordingBanner::runWithoutRecordingRequested, this,
          [this] { record_runs_->setChecked(false); });
  connect(recording_banner_, &RecordingBanner::acknowledged, this,
          [this] { link_.acknowledgeRecordingFailure(); });
  connect(record_runs_, &QAction::toggled, this, [this](bool on) {
    link_.setRecordingEnabled(on);
    if (on) {
      checkRecordingFolder();
    } else if (recording_banner_->showingCannotRecord()) {
      recording_banner_->hide();
    }
    statusBar()->showMessage(
        on ? tr("Runs are recorded again") : tr("Runs are NOT recorded (File → Record runs)"),
        10000);
    showRecordingState();
  });
}

void MainWindow::checkRecordingFolder() {
  if (!link_.recordingEnabled()) return;
  const std::string problem = link_.recordingFolderProblem();
  if (!problem.empty())
    recording_banner_->showCannotRecord(QString::fromStdString(problem));
  else if (recording_banner_->showingCannotRecord())
    recording_banner_->hide();
}

void MainWindow::openRecordingFolder() {
  const QString folder = QString::fromStdString(link_.recordingFolder());
  QDir().mkpath(folder);
  if (QDesktopServices::openUrl(QUrl::fromLocalFile(folder))) return;
  // No file manager (a bare lab PC, a remote session): say so, with the path to copy.
  statusBar()->showMessage(tr("No file manager could open the recordings folder: %1").arg(folder),
                           20000);
}

void MainWindow::chooseRecordingFolder() {
  const QString folder = QFileDialog::getExistingDirectory(
      this, tr("Recording folder"), QString::fromStdString(link_.recordingFolder()));
  if (folder.isEmpty()) return;
  std::string error;
  if (!link_.setRecordingFolder(folder.toStdString(), &error)) {
    recording_banner_->showCannotRecord(QString::fromStdString(error));
    return;
  }
  statusBar()->showMessage(tr("Runs are recorded in %1").arg(folder), 10000);
  record_runs_->setChecked(true);
  checkRecordingFolder();
}

void MainWindow::showRecordingState() {
  // A new failure replaces the text even while an earlier one is still shown.
  const QString failure = QString::fromStdString(link_.recordingFailure());
  if (!failure.isEmpty() && (!recording_banner_->showingFailure() || failure != shown_failure_)) {
    recording_banner_->showRecordingFailed(failure);
    shown_failure_ = failure;
  }
  const QString rec = QString::fromStdString(link_.currentRecording());
  if (!link_.recordingEnabled()) {
    recording_label_->setText(tr("NOT RECORDING (switched off)"));
    recording_label_->setStyleSheet("color:white; background:#8a4b00; font-weight:bold;");
    return;
  }
  recording_label_->setStyleSheet({});
  recording_label_->setText(rec.isEmpty() ? tr("not recording") : tr("recording: %1").arg(rec));
}

void MainWindow::emergencyStop() {
  link_.emergencyStop();
  statusBar()->showMessage(tr("EMERGENCY STOP: PWM zero, latched until Reset"), 10000);
}

void MainWindow::onFrame() {
  drained_.clear();
  link_.drainTelemetry(&drained_);
  if (!drained_.empty()) {
    plots_->appendSamples(drained_);
    sliding_->appendSamples(drained_);  // returns at once while its dock is hidden
    move_.add(drained_);
    if (view3d_) showPoseIn3d();
    simulator_->showGhostState(drained_.back().ghost_on, drained_.back().ghost_stopped);
  }
  if (drawing_paused_) return;
  plots_->refresh();
  sliding_->refresh();
  if (view3d_) view3d_->update();
  measureFrameRate();
}

void MainWindow::showPoseIn3d() {
  // Only a measured pose is drawn; after a lost link the crane freezes at its last one and
  // is drawn as stale, instead of spinning on extrapolated velocities.
  const auto fresh = std::find_if(drained_.rbegin(), drained_.rend(),
                                  [](const TelemetrySample& s) { return s.fresh; });
  if (fresh != drained_.rend()) view3d_->setCraneState(fresh->q, fresh->t_s);
  view3d_->setStale(!drained_.back().fresh);
  // The ghost is simulated (always known): drawn from the newest sample while it is on.
  if (drained_.back().ghost_on)
    view3d_->setGhostState(drained_.back().ghost_q);
  else
    view3d_->hideGhost();
}

void MainWindow::resetAverages() {
  avg_clock_.restart();
  avg_frames_ = 0;
  avg_cpu_mark_s_ = threadCpuSeconds();
  avg_3d_fps_sum_ = 0.0;
  avg_3d_samples_ = 0;
}

MainWindow::Averages MainWindow::averages() const {
  Averages a;
  a.seconds = avg_clock_.isValid() ? avg_clock_.elapsed() / 1000.0 : 0.0;
  if (a.seconds <= 0) return a;
  a.plot_fps = avg_frames_ / a.seconds;
  a.gui_cpu_fraction = (threadCpuSeconds() - avg_cpu_mark_s_) / a.seconds;
  a.view3d_fps = avg_3d_samples_ ? avg_3d_fps_sum_ / avg_3d_samples_ : 0.0;
  return a;
}

void MainWindow::measureFrameRate() {
  ++frames_;
  ++avg_frames_;
  const qint64 ms = fps_clock_.elapsed();
  if (ms < 1000) return;
  const double now_cpu = threadCpuSeconds();
  plot_fps_ = frames_ * 1000.0 / ms;
  gui_cpu_ = (now_cpu - cpu_mark_s_) * 1000.0 / ms;
  frames_ = 0;
  cpu_mark_s_ = now_cpu;
  fps_clock_.restart();
}

void MainWindow::onStatusTick() {
  const bool connected = link_.connected();
  const LoopStatus s = link_.status();
  run_->showState(connected, s.state);
  run_->showHeld(connected ? s.travel_inhibited : 0);
  connection_->showStatus(connected, QString::fromStdString(link_.backendName()), s,
                          link_.counters());
  simulator_->setEnabled(connected && link_.simulatorControls() != nullptr);
  const bool drives_on = s.state == LoopState::kRunning || s.state == LoopState::kStopping;
  simulator_->setRunning(drives_on);
  tuning_->setDrivesOn(drives_on);  // parameters that are not live wait for the drives off
  showExperiment(connected, s.state == LoopState::kIdle);
  showFaultOnce(s);
  if (move_.hasData() && (s.state == LoopState::kRunning || last_state_ == LoopState::kRunning))
    metrics_->showMetrics(move_.metrics(), move_.elapsed());
  last_state_ = s.state;
  const double fps3d = view3d_ ? view3d_->measuredFps() : 0.0;
  avg_3d_fps_sum_ += fps3d;
  ++avg_3d_samples_;
  status_label_->setText(
      tr("%1 | loop p99 %2 µs, %3 overruns | plots %4 fps, 3D %5 fps")
          .arg(connected ? QString::fromUtf8(loopStateName(s.state)) : tr("not connected"))
          .arg(s.period.p99_us, 0, 'f', 0)
          .arg(s.overruns)
          .arg(plot_fps_, 0, 'f', 0)
          .arg(fps3d, 0, 'f', 0));
  showRecordingState();
}

void MainWindow::showExperiment(bool connected, bool idle) {
  ExperimentControls* controls = link_.experimentControls();
  experiment_->display(controls ? controls->progress() : ExperimentProgress{},
                       connected && controls != nullptr, idle);
}

bool MainWindow::loadExperiment(const QString& path) {
  ExperimentControls* controls = link_.experimentControls();
  std::string error = "this link runs no experiments";
  const bool ok = controls && controls->load(path.toStdString(), &error);
  experiment_->showProblem(ok ? QString() : QString::fromStdString(error));
  showExperiment(link_.connected(), link_.status().state == LoopState::kIdle);
  return ok;
}

void MainWindow::runExperiment() {
  ExperimentControls* controls = link_.experimentControls();
  std::string error = "this link runs no experiments";
  if (controls && controls->run(&error)) {
    experiment_->showProblem({});
    move_ = MoveTracker{};  // the experiment's moves are its own
    return;
  }
  experiment_->showProblem(tr("Not started: %1").arg(QString::fromStdString(error)));
}

void MainWindow::openExperiment() {
  const QString path =
      QFileDialog::getOpenFileName(this, tr("Open experiment"), options_.experiments_folder,
                                   tr("Experiment files (*.json);;All files (*)"));
  if (!path.isEmpty()) loadExperiment(path);
}

void MainWindow::setRecordingSource(RecordingSource* source) {
  recordings_ = source;
  open_recording_->setEnabled(source != nullptr);
  setAcceptDrops(source != nullptr);
}

QString MainWindow::askForRecording(const QString& title) {
  return QFileDialog::getOpenFileName(this, title, QString::fromStdString(link_.recordingFolder()),
                                      tr("Recordings (*.csv);;All files (*)"));
}

void MainWindow::chooseRecording() {
  if (const QString path = askForRecording(tr("Open recording")); !path.isEmpty())
    openRecording(path);
}

bool MainWindow::openRecording(const QString& path) {
  const auto refuse = [this](const QString& why) {
    statusBar()->showMessage(tr("Recording not opened: %1").arg(why), 10000);
    return false;
  };
  if (!recordings_) return refuse(tr("this window reads no recordings"));
  const LoopState state = link_.status().state;
  if (link_.connected() && (state == LoopState::kRunning || state == LoopState::kStopping))
    return refuse(tr("the drives are on: stop the run first"));
  auto run = std::make_unique<ReplayRun>();
  std::string error;
  if (!recordings_->open(path.toStdString(), run.get(), &error))
    return refuse(QString::fromStdString(error));
  // The live loop is not touched while replaying: it is disconnected, and says so.
  if (link_.connected()) link_.disconnect();
  if (!replay_) live_window_s_ = plots_->windowSeconds();
  replay_ = std::move(run);
  plots_->clear();
  plots_->appendSamples(replay_->samples);
  const double t0 = replay_->samples.front().t_s, t1 = replay_->samples.back().t_s;
  // The whole recording: as the window's length when it fits in one (the axes then follow
  // and fit as live), else on a held time axis.
  if (t1 - t0 <= 120.0) {
    plots_->setWindowSeconds(std::max(2.0, std::ceil(t1 - t0)));
    plots_->autoRange();
  } else {
    plots_->showTimeRange(t0, t1);
  }
  if (view3d_) view3d_->setStale(false);
  replay_bar_->setRun(QString::fromStdString(replay_->title),
                      QString::fromStdString(replay_->summary), t0, t1);
  replay_bar_->show();
  plots_->clearOverlays();
  overlay_names_.clear();
  overlay_runs_.clear();
  compareRuns();
  runs_dock_->show();
  runs_dock_->raise();
  // Wide enough for the metrics of three runs side by side (the rest scroll sideways).
  if (runs_dock_->width() < kRunsDockWidth)
    resizeDocks({runs_dock_}, {kRunsDockWidth}, Qt::Horizontal);
  overlay_recording_->setEnabled(true);
  QString note = QString::fromStdString(replay_->summary);
  if (!replay_->warnings.empty())
    note += tr("; %1").arg(QString::fromStdString(replay_->warnings.front()));
  statusBar()->showMessage(tr("Replaying %1 (the live loop is disconnected): %2")
                               .arg(QString::fromStdString(replay_->title), note),
                           15000);
  return true;
}

void MainWindow::chooseOverlay() {
  if (const QString path = askForRecording(tr("Overlay recording")); !path.isEmpty())
    overlayRecording(path);
}

bool MainWindow::overlayRecording(const QString& path) {
  const auto refuse = [this](const QString& why) {
    statusBar()->showMessage(tr("Recording not overlaid: %1").arg(why), 10000);
    return false;
  };
  if (!replay_) return refuse(tr("open a recording first (File → Open recording…)"));
  if (plots_->overlayCount() >= LivePlotPanel::kMaxOverlays)
    return refuse(tr("%1 runs are shown already").arg(LivePlotPanel::kMaxOverlays + 1));
  auto other = std::make_unique<ReplayRun>();
  std::string error;
  if (!recordings_->open(path.toStdString(), other.get(), &error))
    return refuse(QString::fromStdString(error));
  const QString name = QString::fromStdString(other->title);
  const QString summary = QString::fromStdString(other->summary);
  overlay_runs_.push_back(std::move(other));
  compareRuns();  // lines the new run up at the panel's alignment
  drawOverlays();
  overlay_names_ << name;
  QList<QColor> colours;
  for (int k = 0; k < overlay_names_.size(); ++k) colours << LivePlotPanel::overlayColor(k);
  replay_bar_->setOverlays(overlay_names_, colours);
  const ComparisonTable& table = runs_panel_->table();
  const ComparedRun& added = table.runs.back();
  statusBar()->showMessage(
      tr("Overlaid %1, aligned at %2%3 (shifted %4 s): %5")
          .arg(name, QString::fromStdString(table.alignment.describe()),
               added.has_alignment ? QString() : tr(" (it has none: at its first row)"))
          .arg(table.shiftOf(static_cast<int>(table.runs.size()) - 1), 0, 'f', 3)
          .arg(summary),
      15000);
  return true;
}

void MainWindow::showReplayAt(double t_s) {
  if (!replay_) return;
  const auto& samples = replay_->samples;
  const auto at = std::lower_bound(samples.begin(), samples.end(), t_s,
                                   [](const TelemetrySample& s, double t) { return s.t_s < t; });
  const TelemetrySample& s = at == samples.end() ? samples.back() : *at;
  plots_->showCursorAt(s.t_s);
  // The sliding-mode view: the window up to the sample shown, that sample marked, with ε and
  // λ1 as recorded up to then (the side file's parameters and knob steps).
  for (const auto& [t, settings] : replay_->settings)
    if (t <= s.t_s) sliding_->setControllerSettings(settings);
  const auto shown = static_cast<std::size_t>(&s - samples.data()) + 1;
  sliding_->showWindow({samples.data(), shown});
  if (!view3d_) return;
  view3d_->setCraneState(s.q, s.t_s);
  view3d_->setStale(!s.fresh);  // as live: a held (not measured) row is drawn as such
  view3d_->hideGhost();         // a recording has no ghost crane
}

void MainWindow::endReplay() {
  if (!replay_) return;
  replay_bar_->setPlaying(false);
  replay_bar_->hide();
  replay_.reset();
  plots_->clearOverlays();
  overlay_names_.clear();
  overlay_runs_.clear();
  runs_panel_->clear();
  runs_dock_->hide();
  overlay_recording_->setEnabled(false);
  plots_->hideCursor();
  plots_->clear();
  sliding_->clear();
  feedSlidingModeFromPanel();  // the recording's gains are gone with it
  plots_->setWindowSeconds(live_window_s_);
  plots_->autoRange();
}

void MainWindow::leaveReplay() {
  if (!replay_) return;
  endReplay();
  // Where the window was connected before, else what the Connection panel selects.
  connectTo(live_backend_.isEmpty() ? connection_->selectedBackend() : live_backend_);
}

void MainWindow::dragEnterEvent(QDragEnterEvent* e) {
  const QList<QUrl> urls = e->mimeData()->urls();
  if (recordings_ && urls.size() == 1 && urls.front().toLocalFile().endsWith(".csv"))
    e->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* e) {
  const QList<QUrl> urls = e->mimeData()->urls();
  if (!urls.isEmpty()) openRecording(urls.front().toLocalFile());
}

void MainWindow::showFaultOnce(const LoopStatus& s) {
  const bool latched = s.state == LoopState::kFault || s.state == LoopState::kEstopped;
  if (!latched) {
    shown_fault_ = FaultCode::kNone;
    fault_banner_->hide();
    return;
  }
  if (s.fault == shown_fault_) return;  // shown already: no flood
  shown_fault_ = s.fault;
  QString text = QString::fromUtf8(faultMessage(s.fault));
  if (s.fault_detail[0]) text += QStringLiteral(": ") + QString::fromUtf8(s.fault_detail);
  fault_banner_->setText(
      tr("%1 — %2. The drives are off; press Reset (F8) to continue.")
          .arg(s.state == LoopState::kEstopped ? tr("EMERGENCY STOP") : tr("FAULT"), text));
  fault_banner_->show();
}

QImage MainWindow::screenshot() {
  QImage shot = grab().toImage().convertToFormat(QImage::Format_RGB32);
  if (view3d_ && view3d_->isVisible()) {
    QPainter p(&shot);
    p.drawImage(view3d_->mapTo(this, QPoint(0, 0)) * devicePixelRatioF(),
                view3d_->grabFramebuffer());
  }
  return shot;
}

void MainWindow::exportPlots(const QString& given) {
  QString path = given;
  if (path.isEmpty())
    path =
        QFileDialog::getSaveFileName(this, tr("Export plots"), "cranelab-plots.png", "PNG (*.png)");
  if (path.isEmpty()) return;
  if (const QString error = plots_->exportPng(path, 1.0); !error.isEmpty())
    warnPlain(this, tr("Export plots"), error);
}

void MainWindow::showAbout() {
  QMessageBox::about(
      this, tr("About CraneLab"),
      tr("<b>CraneLab %1</b><p>Operator and lab program for a laboratory tower crane: "
         "SMC and ISMC after \"Robust integral sliding mode control of tower cranes\", "
         "on a simulator or the real crane over serial.</p>")
          .arg(CRANELAB_VERSION));
}

bool MainWindow::deferCloseUntilStopped() {
  const LoopState s = link_.status().state;
  const bool driving = link_.connected() && (s == LoopState::kRunning || s == LoopState::kStopping);
  if (!driving || (close_clock_.isValid() && close_clock_.elapsed() >= kCloseRampBoundMs))
    return false;
  if (close_pending_) return true;  // a second close (✕ twice, two signals): keep waiting
  close_pending_ = true;
  link_.stop();  // the ramp to zero; Esc/Space still trigger the emergency stop meanwhile
  statusBar()->showMessage(tr("Stopping the crane before closing…"));
  close_clock_.start();
  close_poll_ = new QTimer(this);
  connect(close_poll_, &QTimer::timeout, this, [this] {
    const LoopState now = link_.status().state;
    const bool still = now == LoopState::kRunning || now == LoopState::kStopping;
    // Bounded: after the bound the close goes on and the drives are switched off at once.
    if (still && close_clock_.elapsed() < kCloseRampBoundMs) return;
    close_poll_->stop();
    close();
  });
  close_poll_->start(20);
  return true;
}

void MainWindow::closeEvent(QCloseEvent* e) {
  if (deferCloseUntilStopped()) {
    e->ignore();
    return;
  }
  if (close_poll_) close_poll_->stop();
  frame_timer_->stop();
  status_timer_->stop();
  // The loop is idle; after the bound it may still ramp: then the drives go off at once.
  if (close_clock_.isValid() && close_clock_.elapsed() >= kCloseRampBoundMs) link_.emergencyStop();
  link_.disconnect();  // drives off, recording completed
  // Saved only now, with the drives off: a slow disk cannot hold the crane in motion.
  if (options_.restore_settings && settings_usable_ && !settings_saved_) {
    saveSettings();
    settings_saved_ = true;
  }
  e->accept();
}

void MainWindow::restoreSettings() {
  if (const QString problem = settingsFileProblem(settingsFilePath()); !problem.isEmpty()) {
    // Not read, and never saved over: the operator may want what is in it.
    settings_usable_ = false;
    settings_problems_ << tr("%1; defaults used, settings not saved this session").arg(problem);
    return;
  }
  QSettings s;
  restoreGeometry(s.value("window/geometry").toByteArray());
  restoreState(s.value("window/state").toByteArray());
  centre_split_->restoreState(s.value("window/centre_splitter").toByteArray());
  plots_->setWindowSeconds(
      readSetting(s, "plots/window_s", 30.0, {2.0, 120.0}, &settings_problems_));
  connection_->setSerialSelected(s.value("connection/serial", false).toBool());
  connection_->setSerialPath(s.value("connection/path").toString());
  simulator_->setOptions(loadSimulatorOptions(s, &settings_problems_));
  RuntimeParameters p = tuning_->parameters();
  settings_problems_ << loadTuning(s, &p, tuning_);
  tuning_->setParameters(p);
  if (!settings_problems_.isEmpty())
    settings_problems_.front().prepend(tr("shipped defaults used for "));
}

void MainWindow::saveSettings() const {
  QSettings s;
  s.setValue("window/geometry", saveGeometry());
  s.setValue("window/state", saveState());
  s.setValue("window/centre_splitter", centre_split_->saveState());
  s.setValue("plots/window_s", plots_->windowSeconds());
  s.setValue("connection/serial", connection_->serialSelected());
  s.setValue("connection/path", connection_->serialPath());
  saveSimulatorOptions(&s, simulator_->options());
  saveTuning(&s, *tuning_);
}

}  // namespace cranelab::ui
