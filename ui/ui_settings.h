#pragma once
// What the GUI keeps across restarts (QSettings): the tuning (controller, epsilon, each
// controller's gains, set-points) and the simulator's teaching switches. Values that do
// not parse fall back to the shipped defaults: a damaged settings file never yields NaN gains.
#include <QSettings>

#include "session/runtime_link.h"
#include "tuning/tuning_panel.h"

namespace cranelab::ui {

void saveTuning(QSettings* s, const TuningPanel& panel);
/// Fills `p` from the settings and gives the panel both controllers' gains.
void loadTuning(const QSettings& s, RuntimeParameters* p, TuningPanel* panel);
void saveSimulatorOptions(QSettings* s, const SimulatorOptions& o);
SimulatorOptions loadSimulatorOptions(const QSettings& s);

}  // namespace cranelab::ui
