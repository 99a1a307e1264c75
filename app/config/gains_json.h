#pragma once
// Gain files: {"lambda1":[x,theta],"lambda2":[x,theta],"lambda3":[x,theta],
//              "alpha":[x,theta],"K":[x,theta]}  (the command line's --gains and the
// GUI's presets use the same format).
#include <string>

#include <QJsonObject>

#include "control/gains.h"

namespace cranelab::config {

SlidingGains gainsFromJson(const QJsonObject& o, const std::string& where);
QJsonObject gainsToJson(const SlidingGains& g);
SlidingGains loadGains(const std::string& path);
void saveGains(const std::string& path, const SlidingGains& g);

}  // namespace cranelab::config
