#include "ui_settings.h"

#include <cmath>

#include <QStringList>

namespace cranelab::ui {
namespace {
const char* const kGainNames[5] = {"lambda1", "lambda2", "lambda3", "alpha", "K"};

Vec2* field(SlidingGains& g, int i) {
  Vec2* f[5] = {&g.lambda1, &g.lambda2, &g.lambda3, &g.alpha, &g.K};
  return f[i];
}

QString prefix(ControllerType t) {
  return t == ControllerType::kIsmc ? "gains/ismc/" : "gains/smc/";
}

SlidingGains readGains(const QSettings& s, ControllerType t) {
  SlidingGains g = defaultGains(t);
  for (int i = 0; i < 5; ++i) {
    const QStringList v = s.value(prefix(t) + kGainNames[i]).toStringList();
    if (v.size() != 2) continue;
    bool ok0 = false, ok1 = false;
    const Vec2 pair(v[0].toDouble(&ok0), v[1].toDouble(&ok1));
    if (ok0 && ok1 && pair.allFinite() && (pair.array() >= 0).all()) *field(g, i) = pair;
  }
  return g;
}

double readNumber(const QSettings& s, const QString& key, double fallback, double lo, double hi) {
  bool ok = false;
  const double v = s.value(key).toDouble(&ok);
  return ok && std::isfinite(v) && v >= lo && v <= hi ? v : fallback;
}
}  // namespace

void saveTuning(QSettings* s, const TuningPanel& panel) {
  const RuntimeParameters p = panel.parameters();
  s->setValue("tuning/controller", p.controller.type == ControllerType::kIsmc ? "ismc" : "smc");
  s->setValue("tuning/epsilon", p.controller.epsilon);
  s->setValue("tuning/reaching_free", p.controller.reaching_free);
  s->setValue("tuning/x_d", p.setpoint[0]);
  s->setValue("tuning/theta_d", p.setpoint[1]);
  for (ControllerType t : {ControllerType::kSmc, ControllerType::kIsmc}) {
    SlidingGains g = panel.gainsFor(t);
    for (int i = 0; i < 5; ++i)
      s->setValue(prefix(t) + kGainNames[i],
                  QStringList{QString::number((*field(g, i))[0], 'g', 17),
                              QString::number((*field(g, i))[1], 'g', 17)});
  }
}

void loadTuning(const QSettings& s, RuntimeParameters* p, TuningPanel* panel) {
  p->controller.type = s.value("tuning/controller", "ismc").toString() == "smc"
                           ? ControllerType::kSmc
                           : ControllerType::kIsmc;
  p->controller.epsilon = readNumber(s, "tuning/epsilon", 2.0, 0.0, 5.0);
  p->controller.reaching_free = s.value("tuning/reaching_free", false).toBool();
  p->setpoint[0] = readNumber(s, "tuning/x_d", p->setpoint[0], 0.0, 1.0);
  p->setpoint[1] = readNumber(s, "tuning/theta_d", p->setpoint[1], -M_PI, M_PI);
  for (ControllerType t : {ControllerType::kSmc, ControllerType::kIsmc})
    panel->setGainsFor(t, readGains(s, t));
  p->controller.gains = readGains(s, p->controller.type);
}

void saveSimulatorOptions(QSettings* s, const SimulatorOptions& o) {
  s->setValue("simulator/friction", o.friction);
  s->setValue("simulator/payload_mass_scale", o.payload_mass_scale);
  s->setValue("simulator/sensor_noise", o.sensor_noise);
}

SimulatorOptions loadSimulatorOptions(const QSettings& s) {
  SimulatorOptions o;
  o.friction = s.value("simulator/friction", true).toBool();
  o.payload_mass_scale = readNumber(s, "simulator/payload_mass_scale", 1.0, 0.25, 4.0);
  o.sensor_noise = s.value("simulator/sensor_noise", false).toBool();
  return o;
}

}  // namespace cranelab::ui
