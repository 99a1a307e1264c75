#pragma once
// Crane parameter sets (resources/params/inteco-tower-crane.json): every field of
// CraneParameters under its own name (units in the names), motors as nested objects.
#include <string>

#include <QJsonObject>

#include "dynamics/crane_parameters.h"

namespace cranelab::config {

CraneParameters parametersFromJson(const QJsonObject& o, const std::string& where);
QJsonObject parametersToJson(const CraneParameters& p);
/// Loads and validates; throws ConfigError naming the field.
CraneParameters loadParameters(const std::string& path);
void saveParameters(const std::string& path, const CraneParameters& p);

}  // namespace cranelab::config
