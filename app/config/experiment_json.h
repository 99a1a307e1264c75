#pragma once
// Experiment files (docs/experiments.md; schema resources/experiments/experiment.schema.json):
//   {"format": "cranelab-experiment", "version": 1, "name": "...", "steps": [
//      {"controller": "smc"} or {"controller": {"name": "smc", "gains": "smc-default",
//                                                "set": {"epsilon": 0.5}}},
//      {"move": {"x_m": 0.3, "theta_deg": 135, "trajectory": "scurve", "shaper": "zvd"}},
//      {"wait": {"s": 5}},
//      {"settle": {"x_mm": 5, "theta_deg": 0.5, "swing_deg": 0.5, "hold_s": 0.5,
//                  "timeout_s": 30, "on_timeout": "abort"}},
//      {"push": {"axis": "alpha", "rate_deg_s": 20}},
//      {"payload": {"mass_scale": 1.5}}, {"friction": {"on": false}},
//      {"mark": "name"},
//      {"repeat": 3, "steps": [...]}]}
// Every step object may also carry "comment". Errors name the file, the step (its index
// in the file, depth first from 0, and its kind) and the field, with the expected form.
#include <string>

#include <QJsonObject>

#include "dynamics/crane_parameters.h"
#include "experiment/experiment.h"

namespace cranelab::config {

constexpr int kExperimentFormatVersion = 1;

/// The steps of an experiment object, unrolled, in SI units, controllers not yet prepared
/// (prepareExperiment). `params` tunes the shapers to the crane's swing; `folder` is where
/// a relative "gains" path is looked for (then the shipped presets, resources/gains/NAME.json).
/// Throws ConfigError.
Experiment experimentFromJson(const QJsonObject& o, const CraneParameters& params,
                              const std::string& folder, const std::string& where);
/// The file `given` names: itself when it exists or contains a '/', else the shipped
/// example of that name (resources/experiments/NAME.json, e.g. "student-demo").
std::string resolveExperimentPath(const std::string& given);
/// "disturbance-rejection, paper-study, student-demo": the shipped examples, by name.
std::string shippedExperimentNames();
/// Reads and parses a file (readJsonObject, then experimentFromJson).
Experiment loadExperiment(const std::string& path, const CraneParameters& params);

}  // namespace cranelab::config
