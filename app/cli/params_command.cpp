#include "cli/params_command.h"

#include <QJsonDocument>

#include "cli/argument_parser.h"
#include "config/json_file.h"
#include "config/parameters_json.h"

namespace cranelab::cli {

int runParams(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  std::string out_path, check_path;
  bool help = false;
  ArgumentParser ap("params");
  ap.option("--out", "FILE.json", "write the built-in parameter set to FILE",
            [&](const std::string& f, const std::string& v) { out_path = parsePath(f, v); });
  ap.option("--check", "FILE.json", "load and validate a parameter file",
            [&](const std::string& f, const std::string& v) { check_path = parsePath(f, v); });
  ap.flag("--help", "show this help", [&] { help = true; });
  try {
    ap.parse(args);
    if (help) {
      out << ap.usage();
      return 0;
    }
    if (!check_path.empty()) {
      config::loadParameters(check_path);
      out << check_path << ": valid\n";
    }
    if (!out_path.empty()) config::saveParameters(out_path, CraneParameters{});
    if (out_path.empty() && check_path.empty())
      out << QJsonDocument(config::parametersToJson(CraneParameters{})).toJson().toStdString();
    return 0;
  } catch (const UsageError& e) {
    err << "cranelab params: " << e.message << "\n";
  } catch (const config::ConfigError& e) {
    err << "cranelab params: " << e.message << "\n";
  }
  return 2;
}

}  // namespace cranelab::cli
