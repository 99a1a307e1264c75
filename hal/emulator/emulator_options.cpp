#include "emulator_options.h"

#include <charconv>
#include <cmath>
#include <functional>
#include <map>
#include <string_view>

#include "protocol/frames.h"

namespace cranelab::emulator {
namespace {

bool parseDouble(std::string_view text, double* out) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, *out);
  return ec == std::errc() && ptr == end && std::isfinite(*out);
}

template <class Int>
bool parseInt(std::string_view text, Int* out) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, *out);
  return ec == std::errc() && ptr == end;
}

// Each option: its expected form (for the error message) and a parser that
// returns false when the value does not fit that form.
struct OptionSpec {
  const char* form;
  std::function<bool(std::string_view, EmulatorOptions*)> apply;
};

bool fraction(std::string_view v, double* out) {
  return parseDouble(v, out) && *out >= 0 && *out <= 1;
}
bool positiveSeconds(std::string_view v, std::optional<double>* out) {
  double s = 0;
  if (!parseDouble(v, &s) || s <= 0) return false;
  *out = s;
  return true;
}

const std::map<std::string_view, OptionSpec>& specs() {
  static const std::map<std::string_view, OptionSpec> kSpecs{
      {"--drop-fraction",
       {"a number in [0, 1]", [](auto v, auto* o) { return fraction(v, &o->drop_fraction); }}},
      {"--corrupt-fraction",
       {"a number in [0, 1]", [](auto v, auto* o) { return fraction(v, &o->corrupt_fraction); }}},
      {"--delay-ms",
       {"an integer number of milliseconds in [0, 10000]",
        [](auto v, auto* o) {
          return parseInt(v, &o->delay_ms) && o->delay_ms >= 0 && o->delay_ms <= 10000;
        }}},
      {"--watchdog-ms",
       {"an integer number of milliseconds in [1, 10000]",
        [](auto v, auto* o) {
          return parseInt(v, &o->watchdog_ms) && o->watchdog_ms >= 1 && o->watchdog_ms <= 10000;
        }}},
      {"--priority",
       {"an integer in [0, 99]",
        [](auto v, auto* o) {
          return parseInt(v, &o->priority) && o->priority >= 0 && o->priority <= 99;
        }}},
      {"--watchdog",
       {"'ticks' or 'wall'",
        [](auto v, auto* o) {
          o->watchdog_wall = v == "wall";
          return v == "wall" || v == "ticks";
        }}},
      {"--disconnect-after",
       {"a positive number of seconds",
        [](auto v, auto* o) { return positiveSeconds(v, &o->disconnect_after_s); }}},
      {"--stop-answering-after",
       {"a positive number of seconds",
        [](auto v, auto* o) { return positiveSeconds(v, &o->stop_answering_after_s); }}},
      {"--garbage-after",
       {"a positive number of seconds",
        [](auto v, auto* o) { return positiveSeconds(v, &o->garbage_after_s); }}},
      {"--firmware-text",
       {"a text of at most 32 bytes",
        [](auto v, auto* o) {
          o->firmware_text = std::string(v);
          return v.size() <= protocol::kFirmwareTextSize;
        }}},
      {"--duration",
       {"a positive number of seconds",
        [](auto v, auto* o) { return positiveSeconds(v, &o->duration_s); }}},
      {"--seed", {"a non-negative integer", [](auto v, auto* o) { return parseInt(v, &o->seed); }}},
      {"--x0",
       {"a trolley position in metres, e.g. 0.1",
        [](auto v, auto* o) { return parseDouble(v, &o->x0_m); }}},
      {"--model",
       {"'paper' or 'lagrange'", [](auto v, auto* o) { return parseModelKind(v, &o->model); }}},
      {"--protocol-version",
       {"an integer in [1, 65535]",
        [](auto v, auto* o) {
          return parseInt(v, &o->protocol_version) && o->protocol_version > 0;
        }}},
      {"--link",
       {"a file path",
        [](auto v, auto* o) {
          o->link_path = v;
          return !v.empty();
        }}},
  };
  return kSpecs;
}

// Options without a value.
const std::map<std::string_view, std::function<void(EmulatorOptions*)>>& flagSpecs() {
  static const std::map<std::string_view, std::function<void(EmulatorOptions*)>> kFlags{
      {"--help", [](auto* o) { o->help = true; }},
      {"-h", [](auto* o) { o->help = true; }},
      {"--garbage-only", [](auto* o) { o->garbage_after_s = 0.0; }},
  };
  return kFlags;
}

std::string applyOption(std::string_view name, std::string_view value, EmulatorOptions* out) {
  const auto it = specs().find(name);
  if (it == specs().end()) return "unknown option '" + std::string(name) + "' (see --help)";
  if (!it->second.apply(value, out))
    return std::string(name) + " expects " + it->second.form + ", got '" + std::string(value) + "'";
  return {};
}

}  // namespace

std::string parseEmulatorOptions(int argc, const char* const* argv, EmulatorOptions* out) {
  for (int i = 1; i < argc; ++i) {
    std::string_view arg = argv[i];
    if (const auto flag = flagSpecs().find(arg); flag != flagSpecs().end()) {
      flag->second(out);
      continue;
    }
    std::string_view name = arg, value;
    if (const auto eq = arg.find('='); eq != std::string_view::npos) {
      name = arg.substr(0, eq);
      value = arg.substr(eq + 1);
    } else if (specs().count(name) && i + 1 < argc) {
      value = argv[++i];
    } else if (specs().count(name)) {
      return std::string(name) + " expects " + specs().at(name).form + ", got nothing";
    }
    if (std::string error = applyOption(name, value, out); !error.empty()) return error;
  }
  if (out->drop_fraction + out->corrupt_fraction > 1.0)
    return "--drop-fraction plus --corrupt-fraction must not exceed 1";
  return {};
}

const char* emulatorUsage() {
  return R"(Usage: cranelab-emulator [options]
Plays the crane's side of the CraneLab serial protocol (docs/serial-protocol.md) on a
pseudo-terminal at 1 kHz, with the simulated crane behind it. Frames from the host are
handled as they arrive; a host Heartbeat is echoed at once (a link probe). Prints the
pty's slave path as the first line of stdout, and one JSON line of frame counts on exit.

  --drop-fraction F          drop this fraction of sensor frames (0..1, default 0)
  --corrupt-fraction F       damage one byte of this fraction of sensor frames (0..1)
  --delay-ms N               delay everything the device sends by N ms (default 0)
  --disconnect-after S       close the pty after S seconds and exit (a pulled cable)
  --stop-answering-after S   after S seconds keep the pty open but send nothing
  --garbage-after S          after S seconds send random bytes in place of every frame
                             (a firmware CRC bug, a wrong baud rate: no valid frame)
  --garbage-only             the same from the start: not even the HelloAck is valid
  --watchdog-ms N            the command watchdog, ms (default 50, as the protocol says)
  --watchdog ticks|wall      what the watchdog measures: 'ticks' (default) counts executed
                             1 ms ticks, so a stall of the emulator process does not trip
                             it; 'wall' is the device's wall time since the last applied
                             command, as the protocol says and a firmware measures it
  --priority N               SCHED_FIFO priority tried for the emulator, 0..99; 0 = normal
                             scheduling (default 20; runs normally without the privilege)
  --duration S               exit after S seconds (default: run until SIGINT/SIGTERM)
  --seed N                   seed of the fault injection (default 1)
  --x0 M                     initial trolley position in metres (default 0)
  --model paper|lagrange     plant model (default paper)
  --protocol-version N       announce another protocol version (for tests)
  --firmware-text TEXT       the HelloAck's firmware text, at most 32 bytes, sent as
                             given (control characters too, e.g. $'\e[2J\r\nforged' in
                             bash: the host must show them escaped)
  --link PATH                also make PATH a symlink to the pty slave
)";
}

}  // namespace cranelab::emulator
