#pragma once
// Gain files: {"lambda1":[x,theta],"lambda2":[x,theta],"lambda3":[x,theta],
//              "alpha":[x,theta],"K":[x,theta], "controller":"smc"|"ismc", "epsilon":E,
//              "comment":"..."}  (the command line's --gains and the GUI's presets use the
// same format). "controller" and "epsilon" record what the gains were tuned for; they are
// optional, so files written before they existed still load (as gains only).
#include <optional>
#include <string>

#include <QJsonObject>

#include "control/gains.h"

namespace cranelab::config {

struct GainsFile {
  SlidingGains gains;
  std::optional<ControllerType> controller;  ///< absent in old files
  std::optional<double> epsilon;             ///< boundary layer; absent in old files
};

SlidingGains gainsFromJson(const QJsonObject& o, const std::string& where);
QJsonObject gainsToJson(const SlidingGains& g);
GainsFile gainsFileFromJson(const QJsonObject& o, const std::string& where);
QJsonObject gainsFileToJson(const GainsFile& f);

/// The gains of a file, with or without "controller" and "epsilon".
SlidingGains loadGains(const std::string& path);
/// Writes the gains alone (no controller, no epsilon).
void saveGains(const std::string& path, const SlidingGains& g);
GainsFile loadGainsFile(const std::string& path);
void saveGainsFile(const std::string& path, const GainsFile& f);

}  // namespace cranelab::config
