#include "gui/gui_app.h"

#include <cstdio>
#include <iostream>

#include <unistd.h>

#include <QApplication>
#include <QBuffer>
#include <QScreen>
#include <QSocketNotifier>
#include <QTimer>

#include "cli/argument_parser.h"
#include "config/experiment_json.h"
#include "config/gains_json.h"
#include "config/json_file.h"
#include "config/parameters_json.h"
#include "config/resource_paths.h"
#include "gui/drawing_ab_benchmark.h"
#include "gui/preset_io.h"
#include "main_window.h"
#include "output/atomic_file.h"
#include "panels/replay_bar.h"
#include "recording/replay_loader.h"
#include "session/runtime_session.h"
#include "signals/stop_signals.h"
#include "tuning/tuning_panel.h"
#include "view3d/crane_view_3d.h"

#ifndef CRANELAB_VERSION
#define CRANELAB_VERSION "unknown"
#endif

namespace cranelab::gui {
namespace {
struct GuiOptions {
  std::string screenshot;
  double quit_after_s = 0;
  double move_after_s = -1;  ///< press Move after this long (demo / screenshot)
  double stats_after_s = 0;  ///< start the averages printed at quit after this long
  bool no_settings = false;
  bool no_3d = false;
  int loop_priority = 50;
  int frame_ms = 16;
  double ab_blocks_s = 0;       ///< from --stats-after on, alternate drawing / not (benchmark)
  std::string backend_uri;      ///< empty: as last time
  std::string params_path;      ///< --params; empty: the built-in parameter set
  CraneParameters params;       ///< loaded from params_path
  std::string experiment_path;  ///< --experiment: loaded into the Experiment panel
  double run_experiment_after_s = -1;        ///< press the panel's Run after this long
  std::vector<std::string> open_recordings;  ///< --open: the first replayed, the rest overlaid
  bool play = false;                         ///< --play: the replay plays from the start
};

/// Saves the screenshot; false, with a message naming the file, if it cannot be written.
bool saveScreenshot(const QImage& shot, const std::string& path) {
  QByteArray png;
  QBuffer buffer(&png);
  buffer.open(QIODevice::WriteOnly);
  if (shot.isNull() || !shot.save(&buffer, "PNG")) {
    std::cerr << "cranelab gui: --screenshot: the window could not be captured\n";
    return false;
  }
  try {
    output::writeFileAtomically(path, std::string_view(png.constData(), png.size()));
  } catch (const output::WriteError& e) {
    std::cerr << "cranelab gui: --screenshot: " << e.message << "\n";
    return false;
  }
  return true;
}

GuiOptions parseGuiOptions(const std::vector<std::string>& args) {
  GuiOptions o;
  cli::ArgumentParser ap("gui");
  ap.option(
      "--screenshot", "FILE.png",
      "save a screenshot of the window when --quit-after quits (exit 2 if it fails)",
      [&](const std::string& f, const std::string& v) { o.screenshot = cli::parsePath(f, v); });
  ap.option("--quit-after", "S", "quit after S seconds (0 = never)",
            [&](const std::string& f, const std::string& v) {
              o.quit_after_s = cli::parseNumber(f, v, 0, 86400, "seconds in [0, 86400]");
            });
  ap.option("--move-after", "S", "press Move after S seconds",
            [&](const std::string& f, const std::string& v) {
              o.move_after_s = cli::parseNumber(f, v, 0, 86400, "seconds in [0, 86400]");
            });
  ap.option("--stats-after", "S",
            "average the frame rates and CPU printed at quit from S seconds on",
            [&](const std::string& f, const std::string& v) {
              o.stats_after_s = cli::parseNumber(f, v, 0, 86400, "seconds in [0, 86400]");
            });
  ap.option(
      "--priority", "N", "SCHED_FIFO priority of the loop thread, [0, 99]; 0 = normal (default 50)",
      [&](const std::string& f, const std::string& v) {
        o.loop_priority = static_cast<int>(cli::parseNumber(f, v, 0, 99, "an integer in [0, 99]"));
      });
  ap.option("--frame-ms", "N", "redraw interval of plots and 3D view, [10, 100] ms (default 16)",
            [&](const std::string& f, const std::string& v) {
              o.frame_ms =
                  static_cast<int>(cli::parseNumber(f, v, 10, 100, "milliseconds in [10, 100]"));
            });
  ap.option("--ab-blocks", "S",
            "benchmark: from --stats-after on, alternate S s of drawing and of not drawing, "
            "and print the loop's period p99 for each at quit",
            [&](const std::string& f, const std::string& v) {
              o.ab_blocks_s = cli::parseNumber(f, v, 1, 600, "seconds in [1, 600]");
            });
  ap.option("--backend", std::string(hal::backendUriForms()),
            "start connected to the simulator or a serial device (default: as last time)",
            [&](const std::string& f, const std::string& v) {
              o.backend_uri = cli::parseBackend(f, v).text();
            });
  ap.option(
      "--params", "FILE.json",
      "crane parameter set of the simulator, the controller's model and the 3D view "
      "(default: built-in Table 1/2 values)",
      [&](const std::string& f, const std::string& v) { o.params_path = cli::parsePath(f, v); });
  ap.option("--experiment", "FILE.json",
            "load an experiment file (or a shipped one by name) into the Experiment panel",
            [&](const std::string& f, const std::string& v) {
              o.experiment_path = config::resolveExperimentPath(cli::parsePath(f, v));
            });
  ap.option("--run-experiment-after", "S", "press the Experiment panel's Run after S seconds",
            [&](const std::string& f, const std::string& v) {
              o.run_experiment_after_s = cli::parseNumber(f, v, 0, 86400, "seconds in [0, 86400]");
            });
  ap.option("--open", "FILE.csv",
            "replay a recording (the live loop is disconnected meanwhile); repeated: the "
            "others overlaid on it (at most 6 runs)",
            [&](const std::string& f, const std::string& v) {
              o.open_recordings.push_back(cli::parsePath(f, v));
            });
  ap.flag("--play", "with --open: play the replay at once (1x; demos and benchmarks)",
          [&] { o.play = true; });
  ap.flag("--no-3d", "no 3D view (remote desktops without OpenGL; benchmarks)",
          [&] { o.no_3d = true; });
  ap.flag("--help", "show this help", [&] { throw cli::UsageError{ap.usage()}; });
  ap.flag("--no-settings", "neither restore nor save the window's settings",
          [&] { o.no_settings = true; });
  ap.parse(args);
  if (!o.screenshot.empty() && o.quit_after_s <= 0)
    throw cli::UsageError{"--screenshot needs --quit-after S (the screenshot is taken at quit)"};
  // Loaded here, before any window exists: a bad file is a usage error (exit 2), as in
  // `cranelab simulate --params`.
  try {
    if (!o.params_path.empty()) o.params = config::loadParameters(o.params_path);
  } catch (const config::ConfigError& e) {
    throw cli::UsageError{"--params: " + e.message};
  }
  try {
    if (!o.experiment_path.empty()) config::loadExperiment(o.experiment_path, o.params);
  } catch (const config::ConfigError& e) {
    throw cli::UsageError{"--experiment: " + e.message};
  }
  // Read once here too: a file that cannot be replayed exits 2 before any window opens.
  if (o.open_recordings.size() > 1 + ui::kMaxOverlayRuns)
    throw cli::UsageError{"--open: at most 6 recordings (one replayed, five overlaid)"};
  for (const std::string& path : o.open_recordings) {
    ui::ReplayRun run;
    std::string error;
    if (!recording::FileRecordingSource().open(path, &run, &error))
      throw cli::UsageError{"--open: " + error};
  }
  if (o.run_experiment_after_s >= 0 && o.experiment_path.empty())
    throw cli::UsageError{"--run-experiment-after needs --experiment FILE"};
  if (o.play && o.open_recordings.empty()) throw cli::UsageError{"--play needs --open FILE.csv"};
  return o;
}
}  // namespace

int runGui(int argc, char** argv, const std::vector<std::string>& args) {
  GuiOptions o;
  try {
    o = parseGuiOptions(args);
  } catch (const cli::UsageError& e) {
    if (e.message.rfind("usage:", 0) == 0) {
      std::cout << e.message;
      return 0;
    }
    std::cerr << "cranelab gui: " << e.message << "\n";
    return 2;
  }
  // Before QApplication: OSG needs a compatibility profile. No multisampling: with
  // software GL (llvmpipe) 4x MSAA costs ~40 ms a frame (25 fps) against ~13 ms (60 fps).
  ui::CraneView3D::installDefaultSurfaceFormat(0);
  QApplication app(argc, argv);
  app::catchStopSignals();  // from here on a stop signal closes the window the normal way
  QApplication::setOrganizationName("CraneLab");
  QApplication::setApplicationName("CraneLab");
  QApplication::setApplicationVersion(CRANELAB_VERSION);

  app::SessionConfig config;
  config.version = CRANELAB_VERSION;
  config.loop.realtime_priority = o.loop_priority;
  config.params = o.params;  // the simulated crane and the controller's nominal model
  app::RuntimeSession session(config);
  ui::MainWindowOptions options;
  options.restore_settings = !o.no_settings;
  options.with_3d_view = !o.no_3d;
  options.frame_interval_ms = o.frame_ms;
  options.start_backend = QString::fromStdString(o.backend_uri);
  options.crane = config.params;
  options.nominal_model = config.loop.nominal_model;
  options.crane_source = QString::fromStdString(o.params_path);
  options.experiments_folder = QString::fromStdString(config::shippedFile("experiments"));
  ui::MainWindow window(session, filePresetIo(), options);
  if (!o.experiment_path.empty()) window.loadExperiment(QString::fromStdString(o.experiment_path));
  recording::FileRecordingSource recordings;
  window.setRecordingSource(&recordings);
  // Load…/Save… of presets open in the shipped gain sets (build tree or /usr/share/cranelab).
  if (const std::string gains = config::shippedFile("gains"); !gains.empty())
    window.tuningPanel()->setPresetFolder(QString::fromStdString(gains));
  window.show();

  if (o.move_after_s >= 0)
    QTimer::singleShot(static_cast<int>(o.move_after_s * 1000), &window,
                       [&] { window.tuningPanel()->requestMove(); });
  // After the window connected at start: the replay then disconnects it, as Open would.
  if (!o.open_recordings.empty())
    QTimer::singleShot(0, &window, [&] {
      if (!window.openRecording(QString::fromStdString(o.open_recordings.front()))) return;
      for (std::size_t i = 1; i < o.open_recordings.size(); ++i)
        window.overlayRecording(QString::fromStdString(o.open_recordings[i]));
      if (o.play) window.replayBar()->setPlaying(true);
    });
  if (o.run_experiment_after_s >= 0)
    QTimer::singleShot(static_cast<int>(o.run_experiment_after_s * 1000), &window,
                       [&] { window.runExperiment(); });
  DrawingAbBenchmark ab(window, session, o.ab_blocks_s > 0 ? o.ab_blocks_s : 1.0);
  if (o.stats_after_s > 0)
    QTimer::singleShot(static_cast<int>(o.stats_after_s * 1000), &window, [&] {
      window.resetAverages();
      session.clearLoopStatistics();
      if (o.ab_blocks_s > 0) ab.start();
    });
  int exit_status = 0;
  if (o.quit_after_s > 0) {
    QTimer::singleShot(static_cast<int>(o.quit_after_s * 1000), &window, [&] {
      if (!o.screenshot.empty() && !saveScreenshot(window.screenshot(), o.screenshot)) {
        exit_status = 2;
      }
      const ui::MainWindow::Averages a = window.averages();
      const LoopStatus st = session.status();
      std::printf(
          "over %.0f s: plots %.1f fps, 3D %.1f fps, gui thread %.1f %% of a core; loop period "
          "p50 %.0f us, p99 %.0f us, max %.0f us, %llu overruns\n",
          a.seconds, a.plot_fps, a.view3d_fps, 100 * a.gui_cpu_fraction, st.period.p50_us,
          st.period.p99_us, st.period.max_us, static_cast<unsigned long long>(st.overruns));
      if (o.ab_blocks_s > 0) std::printf("%s\n", ab.report().c_str());
      std::fflush(stdout);
      window.close();
    });
  }
  // A stop signal closes the window the normal way: drives ramped to zero, recording
  // completed, settings saved; the exit status says "interrupted". One that came while the
  // window was being built is in the pipe already and is handled at the first event.
  QSocketNotifier stop_signal(app::stopSignalFd(), QSocketNotifier::Read);
  QObject::connect(&stop_signal, &QSocketNotifier::activated, &window, [&] {
    char drain[16];
    while (::read(app::stopSignalFd(), drain, sizeof drain) > 0) {
    }
    std::cerr << "cranelab gui: " << app::stopSignalName(app::pendingStopSignal())
              << ": closing (drives ramped to zero, recording completed)\n";
    // A dialog's own event loop would hold the close back: close it first.
    if (QWidget* modal = QApplication::activeModalWidget()) modal->close();
    QTimer::singleShot(0, &window, [&window] { window.close(); });
  });
  const int status = app.exec();
  app::releaseStopSignals();
  if (app::pendingStopSignal() != 0) return app::kExitInterrupted;
  return status != 0 ? status : exit_status;
}

}  // namespace cranelab::gui
