#include "config/parameters_json.h"

#include "config/json_file.h"

namespace cranelab::config {
namespace {

struct ScalarField {
  const char* key;
  double CraneParameters::*member;
};
constexpr ScalarField kScalars[] = {
    {"trolley_mass_kg", &CraneParameters::trolley_mass_kg},
    {"payload_mass_kg", &CraneParameters::payload_mass_kg},
    {"jib_inertia_kgm2", &CraneParameters::jib_inertia_kgm2},
    {"payload_inertia_kgm2", &CraneParameters::payload_inertia_kgm2},
    {"cable_length_m", &CraneParameters::cable_length_m},
    {"gravity_m_per_s2", &CraneParameters::gravity_m_per_s2},
    {"viscous_x_Ns_per_m", &CraneParameters::viscous_x_Ns_per_m},
    {"viscous_theta_Nms_per_rad", &CraneParameters::viscous_theta_Nms_per_rad},
    {"viscous_alpha_Nms_per_rad", &CraneParameters::viscous_alpha_Nms_per_rad},
    {"viscous_beta_Nms_per_rad", &CraneParameters::viscous_beta_Nms_per_rad},
    {"coulomb_x_N", &CraneParameters::coulomb_x_N},
    {"coulomb_theta_Nm", &CraneParameters::coulomb_theta_Nm},
};

struct MotorField {
  const char* key;
  double MotorParameters::*member;
};
constexpr MotorField kMotorFields[] = {
    {"gear_ratio", &MotorParameters::gear_ratio},
    {"efficiency", &MotorParameters::efficiency},
    {"torque_constant_Nm_per_A", &MotorParameters::torque_constant_Nm_per_A},
    {"pulley_radius_m", &MotorParameters::pulley_radius_m},
    {"armature_resistance_ohm", &MotorParameters::armature_resistance_ohm},
    {"amplifier_gain", &MotorParameters::amplifier_gain},
};

QStringList knownKeys() {
  QStringList keys{"name", "comment", "motor_x", "motor_theta"};
  for (const ScalarField& f : kScalars) keys << f.key;
  return keys;
}

MotorParameters motorFromJson(const QJsonObject& parent, const char* key,
                              const std::string& where) {
  const QJsonValue value = parent.value(key);
  if (value.isUndefined())
    throw ConfigError{where + ": missing field '" + key +
                      "' (an object with the motor's constants)"};
  if (!value.isObject())
    throw ConfigError{where + ": field '" + key + "' must be an object with the motor's " +
                      "constants, not " + jsonTypeName(value)};
  const QJsonObject o = parent.value(key).toObject();
  const std::string inner = where + ": " + key;
  QStringList known{"comment"};
  for (const MotorField& f : kMotorFields) known << f.key;
  rejectUnknownKeys(o, known, inner);
  MotorParameters m;
  for (const MotorField& f : kMotorFields) m.*f.member = requireNumber(o, f.key, inner);
  return m;
}

QJsonObject motorToJson(const MotorParameters& m) {
  QJsonObject o;
  for (const MotorField& f : kMotorFields) o[f.key] = m.*f.member;
  return o;
}
}  // namespace

CraneParameters parametersFromJson(const QJsonObject& o, const std::string& where) {
  rejectUnknownKeys(o, knownKeys(), where);
  CraneParameters p;
  for (const ScalarField& f : kScalars) p.*f.member = requireNumber(o, f.key, where);
  p.motor_x = motorFromJson(o, "motor_x", where);
  p.motor_theta = motorFromJson(o, "motor_theta", where);
  if (const std::string problem = validateParameters(p); !problem.empty())
    throw ConfigError{where + ": " + problem};
  return p;
}

QJsonObject parametersToJson(const CraneParameters& p) {
  QJsonObject o;
  for (const ScalarField& f : kScalars) o[f.key] = p.*f.member;
  o["motor_x"] = motorToJson(p.motor_x);
  o["motor_theta"] = motorToJson(p.motor_theta);
  return o;
}

CraneParameters loadParameters(const std::string& path) {
  return parametersFromJson(readJsonObject(path), path);
}

void saveParameters(const std::string& path, const CraneParameters& p) {
  writeJsonObject(path, parametersToJson(p));
}

}  // namespace cranelab::config
