#include "gui/preset_io.h"

#include "config/gains_json.h"
#include "config/json_file.h"

namespace cranelab::gui {

ui::PresetIo filePresetIo() {
  ui::PresetIo io;
  io.load = [](const QString& path, ui::Preset* out, QString* error) {
    try {
      const config::GainsFile f = config::loadGainsFile(path.toStdString());
      static_cast<SlidingGains&>(*out) = f.gains;
      out->controller = f.controller;
      out->epsilon = f.epsilon;
      return true;
    } catch (const config::ConfigError& e) {
      *error = QString::fromStdString(e.message);
      return false;
    }
  };
  io.save = [](const QString& path, const ui::Preset& p, QString* error) {
    try {
      config::saveGainsFile(path.toStdString(), {p, p.controller, p.epsilon});
      return true;
    } catch (const config::ConfigError& e) {
      *error = QString::fromStdString(e.message);
      return false;
    }
  };
  return io;
}

}  // namespace cranelab::gui
