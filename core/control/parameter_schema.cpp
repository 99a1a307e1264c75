#include "control/parameter_schema.h"

#include <cmath>
#include <cstdio>

namespace cranelab {
namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

bool inRange(const ParameterSpec& spec, int c, double v) {
  if (!std::isfinite(v)) return false;
  if (spec.isSwitch()) return v == 0.0 || v == 1.0;
  return v >= spec.minimum[c] && v <= spec.maximum[c];
}

std::string range(const ParameterSpec& spec, int c) {
  // Appended, not "[" + std::string&&: GCC 12 at -O3 warns (-Wrestrict) on the inlined
  // insert of that operator+ (a false positive, GCC bug 105329).
  std::string text = "[";
  text += number(spec.minimum[c]);
  text += ", ";
  text += number(spec.maximum[c]);
  text += "]";
  return text;
}

}  // namespace

int parameterOffset(ParameterSchema schema, std::string_view key) {
  int offset = 0;
  for (const ParameterSpec& spec : schema) {
    if (key == spec.key) return offset;
    offset += spec.components;
  }
  return -1;
}

int parameterCount(ParameterSchema schema) {
  int count = 0;
  for (const ParameterSpec& spec : schema) count += spec.components;
  return count;
}

ParameterValues defaultParameterValues(ParameterSchema schema) {
  ParameterValues values{};
  int offset = 0;
  for (const ParameterSpec& spec : schema)
    for (int c = 0; c < spec.components; ++c) values[offset++] = spec.default_value[c];
  return values;
}

std::string parameterForm(const ParameterSpec& spec) {
  if (spec.isSwitch()) return "0 or 1 (false or true)";
  if (spec.components == 1) return "a number in " + range(spec, 0);
  return "an array of two numbers, [x in " + range(spec, 0) + ", theta in " + range(spec, 1) + "]";
}

std::string validateParameterValues(ParameterSchema schema, const ParameterValues& values) {
  int offset = 0;
  for (const ParameterSpec& spec : schema) {
    for (int c = 0; c < spec.components; ++c, ++offset) {
      if (inRange(spec, c, values[offset])) continue;
      std::string where = spec.key;
      if (spec.components == 2) where += c == 0 ? " (x)" : " (theta)";
      return where + " is " + number(values[offset]) + ": it must be " + parameterForm(spec);
    }
  }
  return {};
}

}  // namespace cranelab
