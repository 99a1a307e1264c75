#pragma once
// The operator's main window: 3D crane, live plots, knobs with the stability indicator,
// connection, run controls with the emergency stop, metrics of the last move, simulator
// extras. The GUI thread never blocks on the loop: a frame timer drains the telemetry
// and redraws; a slower timer reads the loop's status.
#include <QColor>
#include <QElapsedTimer>
#include <QList>
#include <QMainWindow>
#include <QStringList>
#include <memory>
#include <vector>

#include "dynamics/plant_model.h"
#include "runtime/fault.h"
#include "session/move_tracker.h"
#include "session/runtime_link.h"
#include "tuning/tuning_panel.h"

class QAction;
class QDockWidget;
class QSplitter;
class QLabel;
class QTimer;

namespace cranelab::ui {

class CraneView3D;
class ConnectionPanel;
class LivePlotPanel;
class RecordingBanner;
class MetricsPanel;
class RunControls;
class SimulatorPanel;
class SlidingModeView;
class RunsPanel;
class ExperimentPanel;
class ReplayBar;
class RecordingSource;
struct ReplayRun;

struct MainWindowOptions {
  bool with_3d_view = true;       ///< false where no GL is available (offscreen tests)
  bool connect_simulator = true;  ///< connect to the built-in simulator at start-up
  bool restore_settings = true;   ///< QSettings: layout, last gains, connection
  /// `cranelab gui --backend`: a backend URI ("sim", "serial:PATH") to connect to at start,
  /// over what the settings say; empty: as last time.
  QString start_backend;
  /// The drain + redraw timer: 16 ms, 60 Hz (docs/gui.md: ~60 fps at ~40 % of a core with
  /// software GL).
  int frame_interval_ms = 16;
  /// The crane the runtime runs (`cranelab gui --params`): the 3D view draws its cable length
  /// and the stability indicator analyses it, so neither shows another crane than the
  /// session's simulator and controller.
  CraneParameters crane;
  ModelKind nominal_model = ModelKind::kPaper;  ///< the controller's nominal model
  QString crane_source;        ///< where `crane` came from (a file); empty: the built-in set
  QString experiments_folder;  ///< where Open experiment… starts (the shipped examples)
};

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  MainWindow(RuntimeLink& link, PresetIo presets, const MainWindowOptions& options = {},
             QWidget* parent = nullptr);
  ~MainWindow() override;

  TuningPanel* tuningPanel() const { return tuning_; }
  SimulatorPanel* simulatorPanel() const { return simulator_; }
  ExperimentPanel* experimentPanel() const { return experiment_; }
  ReplayBar* replayBar() const { return replay_bar_; }
  /// How recordings are read (app/ sets it; without one, Open recording… is not offered).
  void setRecordingSource(RecordingSource* source);
  bool replaying() const { return replay_ != nullptr; }
  RunControls* runControls() const { return run_; }
  LivePlotPanel* plots() const { return plots_; }
  /// The sliding-mode view (docs/gui.md, section 4.1) and its dock (hidden at first).
  SlidingModeView* slidingModeView() const { return sliding_; }
  QDockWidget* slidingModeDock() const { return sliding_dock_; }
  /// The Runs panel of a replay (docs/gui.md, "Comparing runs") and its dock (shown while
  /// replaying).
  RunsPanel* runsPanel() const { return runs_panel_; }
  QDockWidget* runsDock() const { return runs_dock_; }
  /// The plots with the Runs panel's table as PNG, SVG or PDF (plots/comparison_export.h).
  QString exportComparisonTo(const QString& path);
  CraneView3D* view3d() const { return view3d_; }
  MetricsPanel* metricsPanel() const { return metrics_; }
  QLabel* faultBanner() const { return fault_banner_; }
  RecordingBanner* recordingBanner() const { return recording_banner_; }
  /// What the last restore of the settings did not use (values outside a knob's range, an
  /// unreadable file); shown once in the status bar.
  const QStringList& settingsProblems() const { return settings_problems_; }
  /// The window as the operator sees it: the widgets plus the 3D view's own frame (a
  /// QWidget::grab() leaves the native GL window out).
  QImage screenshot();
  /// Plot refreshes per second over the last second.
  double plotFps() const { return plot_fps_; }
  /// Fraction of one core the GUI thread used over the last second.
  double guiCpuFraction() const { return gui_cpu_; }
  /// Averages since the last resetAverages(): frames per second and GUI-thread core fraction.
  struct Averages {
    double plot_fps = 0, view3d_fps = 0, gui_cpu_fraction = 0, seconds = 0;
  };
  Averages averages() const;
  void resetAverages();
  /// Benchmarks: keep draining the telemetry but draw neither plots nor 3D view, so the
  /// loop's timing can be compared with and without the GUI's drawing in one process.
  void setDrawingPaused(bool paused) { drawing_paused_ = paused; }

 public slots:
  void startRun();
  void emergencyStop();
  /// The Experiment panel's actions: load a file (false, with the reason shown, if it
  /// cannot be used), run the loaded one (refusals shown in the panel), and ask for a file.
  bool loadExperiment(const QString& path);
  void runExperiment();
  void openExperiment();
  /// Replays a recording (docs/gui.md, "Replaying a recording"): refused while the drives
  /// are on; otherwise the live loop is disconnected for the replay, clearly shown, and
  /// "Back to live" connects again. False, with the reason in the status bar, if the file
  /// cannot be replayed.
  bool openRecording(const QString& path);
  void chooseRecording();
  /// While replaying: draws another recording over the replayed one, in its own colour,
  /// aligned at both experiments' start (else at both first rows). At most
  /// LivePlotPanel::kMaxOverlays; false with the reason in the status bar.
  bool overlayRecording(const QString& path);
  void chooseOverlay();
  /// A recording file from the recordings folder, or empty if none was chosen.
  QString askForRecording(const QString& title);
  void leaveReplay();
  void exportPlots(const QString& path = {});
  void showAbout();

 protected:
  void closeEvent(QCloseEvent* e) override;
  void dragEnterEvent(QDragEnterEvent* e) override;
  void dropEvent(QDropEvent* e) override;

 private:
  void buildCentre();
  void buildDocks();
  void buildMenus();
  /// 1500×950, or the screen's available size where that is smaller; below 1600 px wide
  /// the docks are tabbed on the right.
  void fitToScreen();
  /// Connects as `start_backend` says; by default the simulator unless the serial port was
  /// selected when the window was last closed.
  void connectAtStart();
  void installShortcuts();
  void wireSignals();
  void restoreSettings();
  void saveSettings() const;
  void wireRecording();
  void checkRecordingFolder();
  void chooseRecordingFolder();
  void openRecordingFolder();
  void showRecordingState();
  /// Closing while the drives are on: stop (ramp) first with the event loop running, so the
  /// emergency stop keeps working; close for real once the loop is idle.
  bool deferCloseUntilStopped();
  /// Connects to the backend a URI names; the simulator extras follow whether the link
  /// offers SimulatorControls.
  void connectTo(const QString& backend_uri);
  void applySimulatorOptions(const SimulatorOptions& options);
  void onFrame();
  void showPoseIn3d();
  void onStatusTick();
  void showExperiment(bool connected, bool idle);
  /// The replay at time t: the plots' cursor and the 3D crane at the sample there.
  void showReplayAt(double t_s);
  /// Back to the live view without connecting (the caller connects, or not).
  void endReplay();
  void showFaultOnce(const LoopStatus& s);
  /// The sliding-mode dock: built hidden, fed like the plots, ε and λ1 from the tuning panel.
  void buildSlidingModeDock();
  void wireSlidingMode();
  /// The tuning panel's values of every controller and the applied set, to the view.
  void feedSlidingModeFromPanel();
  /// The Runs dock: built hidden; its alignment re-lines the overlays.
  void buildRunsDock();
  /// The replayed run and the overlays to the Runs panel, in their colours.
  void compareRuns();
  QList<QColor> comparedColours() const;
  /// The overlays on the plots, each shifted to the Runs panel's alignment.
  void drawOverlays();
  void measureFrameRate();

  RuntimeLink& link_;
  MainWindowOptions options_;
  TuningPanel* tuning_ = nullptr;
  RunControls* run_ = nullptr;
  LivePlotPanel* plots_ = nullptr;
  CraneView3D* view3d_ = nullptr;
  ConnectionPanel* connection_ = nullptr;
  MetricsPanel* metrics_ = nullptr;
  SimulatorPanel* simulator_ = nullptr;
  ExperimentPanel* experiment_ = nullptr;
  ReplayBar* replay_bar_ = nullptr;
  RecordingSource* recordings_ = nullptr;
  QAction* open_recording_ = nullptr;
  QAction* overlay_recording_ = nullptr;
  QStringList overlay_names_;           ///< the overlaid runs 2, 3, ... by file name
  std::unique_ptr<ReplayRun> replay_;   ///< the recording replayed, or none (live)
  QString live_backend_;                ///< what "Back to live" connects to
  double live_window_s_ = 30.0;         ///< the plots' window before the replay
  SimulatorOptions simulator_applied_;  ///< what the simulator runs with; a refusal reverts to it
  QLabel* fault_banner_ = nullptr;
  QLabel* status_label_ = nullptr;
  QLabel* recording_label_ = nullptr;
  RecordingBanner* recording_banner_ = nullptr;
  QDockWidget* crane_dock_ = nullptr;
  QSplitter* centre_split_ = nullptr;
  QDockWidget* tuning_dock_ = nullptr;
  SlidingModeView* sliding_ = nullptr;
  QDockWidget* sliding_dock_ = nullptr;
  RunsPanel* runs_panel_ = nullptr;
  QDockWidget* runs_dock_ = nullptr;
  std::vector<std::unique_ptr<ReplayRun>> overlay_runs_;  ///< runs 2, 3, ... as opened
  QAction* record_runs_ = nullptr;
  QStringList settings_problems_;
  bool settings_usable_ = true;  ///< false: the settings file was refused; never saved over
  bool close_pending_ = false;
  bool settings_saved_ = false;
  QString shown_failure_;  ///< the recording failure the banner shows
  QElapsedTimer close_clock_;
  QTimer* close_poll_ = nullptr;
  /// How long a close waits for the stop ramp (0.5 s) before it switches the drives off.
  static constexpr int kCloseRampBoundMs = 2000;
  QTimer* frame_timer_ = nullptr;
  QTimer* status_timer_ = nullptr;
  std::vector<TelemetrySample> drained_;
  MoveTracker move_;
  FaultCode shown_fault_ = FaultCode::kNone;
  LoopState last_state_ = LoopState::kIdle;
  bool drawing_paused_ = false;
  int frames_ = 0;
  double plot_fps_ = 0.0, gui_cpu_ = 0.0;
  double cpu_mark_s_ = 0.0;
  QElapsedTimer fps_clock_;
  QElapsedTimer avg_clock_;
  long avg_frames_ = 0;
  double avg_cpu_mark_s_ = 0.0, avg_3d_fps_sum_ = 0.0;
  int avg_3d_samples_ = 0;
};

}  // namespace cranelab::ui
