#include "ui_settings.h"

#include <cmath>

#include <QCoreApplication>
#include <QFileInfo>
#include <QStandardPaths>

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

QString rangeText(const TuningPanel::Range& r) {
  return QString("[%1, %2]").arg(r.min, 0, 'g', 6).arg(r.max, 0, 'g', 6);
}

/// The value at `key` if it is a number inside `range`; else `fallback`, and a line in
/// `rejected` (a missing key is no error: the default is meant).
double readNumber(const QSettings& s, const QString& key, double fallback,
                  const TuningPanel::Range& range, QStringList* rejected) {
  if (!s.contains(key)) return fallback;
  bool ok = false;
  const QString text = s.value(key).toString();
  const double v = text.toDouble(&ok);
  if (ok && std::isfinite(v) && range.contains(v)) return v;
  if (rejected)
    rejected->append(
        QString("%1 = '%2': %3")
            .arg(key, text.left(40), ok ? "outside " + rangeText(range) : QString("not a number")));
  return fallback;
}

SlidingGains readGains(const QSettings& s, ControllerType t, QStringList* rejected) {
  SlidingGains g = defaultGains(t);
  for (int i = 0; i < 5; ++i) {
    const QString key = prefix(t) + kGainNames[i];
    if (!s.contains(key)) continue;
    const QStringList v = s.value(key).toStringList();
    bool ok[2] = {false, false};
    const Vec2 pair(v.value(0).toDouble(&ok[0]), v.value(1).toDouble(&ok[1]));
    QStringList problems;
    if (v.size() != 2) problems << "expected two numbers [x, theta]";
    for (int axis = 0; axis < 2 && problems.isEmpty(); ++axis)
      if (!ok[axis] || !TuningPanel::gainRange(i, axis).contains(pair[axis]))
        problems << QString("%1 %2 outside %3")
                        .arg(axis ? "theta" : "x", v.value(axis).left(40),
                             rangeText(TuningPanel::gainRange(i, axis)));
    if (problems.isEmpty())
      *field(g, i) = pair;
    else
      rejected->append(QString("%1: %2").arg(key, problems.join("; ")));
  }
  return g;
}
}  // namespace

double readSetting(const QSettings& s, const QString& key, double fallback,
                   const TuningPanel::Range& range, QStringList* rejected) {
  return readNumber(s, key, fallback, range, rejected);
}

QString settingsFilePath() {
  // QSettings' native format for the user scope on Linux: $XDG_CONFIG_HOME/ORG/APP.conf.
  // Computed, not asked of a QSettings object: constructing one reads the file.
  return QStandardPaths::writableLocation(QStandardPaths::GenericConfigLocation) + "/" +
         QCoreApplication::organizationName() + "/" + QCoreApplication::applicationName() + ".conf";
}

QString settingsFileProblem(const QString& path) {
  const QFileInfo info(path);
  if (!info.exists() && !info.isSymLink()) return {};
  if (info.isDir()) return QString("%1 is a folder, not a file").arg(path);
  if (!info.isFile())
    return QString("%1 is not a regular file (a device, FIFO or socket is not read)").arg(path);
  if (info.size() > kMaxSettingsFileBytes)
    return QString("%1 is too large: %2 bytes, at most %3 (16 MiB)")
        .arg(path)
        .arg(info.size())
        .arg(kMaxSettingsFileBytes);
  return {};
}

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

QStringList loadTuning(const QSettings& s, RuntimeParameters* p, TuningPanel* panel) {
  QStringList rejected;
  const QString controller = s.value("tuning/controller", "ismc").toString();
  if (controller != "smc" && controller != "ismc")
    rejected << QString("tuning/controller = '%1': expected smc or ismc").arg(controller.left(40));
  p->controller.type = controller == "smc" ? ControllerType::kSmc : ControllerType::kIsmc;
  p->controller.epsilon =
      readNumber(s, "tuning/epsilon", 2.0, TuningPanel::epsilonRange(), &rejected);
  p->controller.reaching_free = s.value("tuning/reaching_free", false).toBool();
  p->setpoint[0] =
      readNumber(s, "tuning/x_d", p->setpoint[0], TuningPanel::xTargetRange(), &rejected);
  p->setpoint[1] =
      readNumber(s, "tuning/theta_d", p->setpoint[1], TuningPanel::thetaTargetRange(), &rejected);
  for (ControllerType t : {ControllerType::kSmc, ControllerType::kIsmc}) {
    const SlidingGains g = readGains(s, t, &rejected);
    panel->setGainsFor(t, g);
    if (t == p->controller.type) p->controller.gains = g;
  }
  return rejected;
}

void saveSimulatorOptions(QSettings* s, const SimulatorOptions& o) {
  s->setValue("simulator/friction", o.friction);
  s->setValue("simulator/payload_mass_scale", o.payload_mass_scale);
  s->setValue("simulator/sensor_noise", o.sensor_noise);
}

SimulatorOptions loadSimulatorOptions(const QSettings& s, QStringList* rejected) {
  SimulatorOptions o;
  o.friction = s.value("simulator/friction", true).toBool();
  o.payload_mass_scale = readNumber(s, "simulator/payload_mass_scale", 1.0, {0.25, 4.0}, rejected);
  o.sensor_noise = s.value("simulator/sensor_noise", false).toBool();
  return o;
}

}  // namespace cranelab::ui
