#pragma once
// JSON for the metrics file of `cranelab simulate`: the scenario, how the run ended,
// the move's metrics and the stability verdict of the gain set. SI units and
// radians, with the unit in every key; NaN (not reached) is written as null.
#include <QJsonObject>

#include "analysis/metrics.h"
#include "control/stability.h"

namespace cranelab::output {

QJsonObject metricsToJson(const MoveMetrics& m);
QJsonObject stabilityToJson(const StabilityReport& r);
QJsonObject scenarioToJson(const SimulationConfig& c);
QJsonObject outcomeToJson(const SimulationOutcome& o);

}  // namespace cranelab::output
