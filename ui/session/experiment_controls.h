#pragma once
// What the GUI may do with experiment files (docs/experiments.md): load one, run it, abort
// it, and see where it stands. A capability of the RuntimeLink (experimentControls()), as
// the simulator's extras are; calls come from the GUI thread and none blocks on the loop.
#include <string>

namespace cranelab::ui {

struct ExperimentProgress {
  bool loaded = false;
  std::string name;  ///< the file's "name", else its file name
  std::string path;
  int steps = 0;             ///< unrolled
  bool running = false;      ///< started and not finished
  bool finished = false;     ///< the last run of it ended
  bool succeeded = false;    ///< ... and every step was done
  int current = -1;          ///< the step running now (0-based, unrolled), -1 if none
  int done = 0;              ///< steps done: all at a successful end, else those before the
                             ///< running (or, after an abort, the last started) one
  std::string current_text;  ///< "step 3 (file step 2): settle", empty if none
  std::string last_event;    ///< the newest event as the run prints it
};

class ExperimentControls {
 public:
  virtual ~ExperimentControls() = default;
  /// Reads and checks a file (errors name the file, step and field); the loaded one stays
  /// on failure.
  virtual bool load(const std::string& path, std::string* error) = 0;
  /// Runs the loaded experiment from its first step: refused while the drives are on, when
  /// nothing is loaded, and with a simulator-only step on a real crane (naming the step).
  virtual bool run(std::string* error) = 0;
  /// Abort with emergency-stop semantics: zero duty at once, latched until reset.
  virtual void abort() = 0;
  virtual ExperimentProgress progress() const = 0;
};

}  // namespace cranelab::ui
