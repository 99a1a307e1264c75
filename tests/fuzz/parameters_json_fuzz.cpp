// libFuzzer target: crane parameter files (app/config/parameters_json.cpp). The input
// is a file's content, loaded in memory (parametersFromJson) and, for a share of the
// inputs (json_fuzz_support.h), also from a file (loadParameters). Findings (abort
// with a message): anything thrown but config::ConfigError, a ConfigError not naming
// the file first, loadParameters(file) and parametersFromJson disagreeing, a loaded value that is
// not finite, loaded parameters that validateParameters rejects, and parameters that do not survive
// parametersToJson -> parametersFromJson, in memory and through JSON text.
#include <QJsonDocument>
#include <cmath>
#include <string>
#include <vector>

#include "config/parameters_json.h"
#include "dynamics/crane_parameters.h"
#include "json_fuzz_support.h"

namespace {

constexpr const char* kTarget = "parameters_json";

using cranelab::CraneParameters;
using cranelab::MotorParameters;

std::vector<double> values(const CraneParameters& p) {
  std::vector<double> v{p.trolley_mass_kg,
                        p.payload_mass_kg,
                        p.jib_inertia_kgm2,
                        p.payload_inertia_kgm2,
                        p.cable_length_m,
                        p.gravity_m_per_s2,
                        p.viscous_x_Ns_per_m,
                        p.viscous_theta_Nms_per_rad,
                        p.viscous_alpha_Nms_per_rad,
                        p.viscous_beta_Nms_per_rad,
                        p.coulomb_x_N,
                        p.coulomb_theta_Nm};
  for (const MotorParameters* m : {&p.motor_x, &p.motor_theta}) {
    v.insert(v.end(), {m->gear_ratio, m->efficiency, m->torque_constant_Nm_per_A,
                       m->pulley_radius_m, m->armature_resistance_ohm, m->amplifier_gain});
  }
  return v;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace cranelab;
  using fuzz::finding;
  using fuzz::guarded;

  QJsonParseError error;
  const QJsonDocument doc = QJsonDocument::fromJson(fuzz::bytesOf(data, size), &error);
  std::optional<CraneParameters> in_memory;
  if (error.error == QJsonParseError::NoError && doc.isObject())
    in_memory = guarded(kTarget, "memory",
                        [&] { return config::parametersFromJson(doc.object(), "memory"); });

  if (fuzz::throughFile(data, size)) {
    const std::string& path = fuzz::writeInputFile(kTarget, data, size);
    const auto from_file = guarded(kTarget, path, [&] { return config::loadParameters(path); });
    if (from_file.has_value() != in_memory.has_value())
      finding(kTarget, from_file ? "loadParameters accepts what parametersFromJson rejects"
                                 : "loadParameters rejects what parametersFromJson accepts");
    if (from_file && values(*from_file) != values(*in_memory))
      finding(kTarget, "loadParameters and parametersFromJson load different values");
  }
  if (!in_memory) return 0;
  const CraneParameters& p = *in_memory;
  const std::vector<double> loaded = values(p);
  for (const double v : loaded)
    if (!std::isfinite(v)) finding(kTarget, "a loaded parameter is not finite");
  if (const std::string problem = validateParameters(p); !problem.empty())
    finding(kTarget, "loaded parameters fail validateParameters: " + problem);

  const auto again = guarded(kTarget, "round trip", [&] {
    return config::parametersFromJson(config::parametersToJson(p), "round trip");
  });
  if (!again || values(*again) != loaded)
    finding(kTarget, "parametersToJson -> parametersFromJson changes the parameters");
  const QByteArray text = QJsonDocument(config::parametersToJson(p)).toJson();
  const QJsonDocument reparsed = QJsonDocument::fromJson(text, &error);
  if (error.error != QJsonParseError::NoError || !reparsed.isObject())
    finding(kTarget, "the JSON text of loaded parameters does not parse: " + text.toStdString());
  const auto saved = guarded(
      kTarget, "saved", [&] { return config::parametersFromJson(reparsed.object(), "saved"); });
  if (!saved || values(*saved) != loaded)
    finding(kTarget,
            "parameters change through their JSON text (save, load): " + text.toStdString());
  return 0;
}
