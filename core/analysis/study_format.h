#pragma once
// How the paper study's figures are printed (docs/reproduction.md, report.html and the
// claims' measured values alike): with the digits that tell the runs apart, not more.
// A value that is not finite (a metric not reached) prints as "—".
#include <string>

namespace cranelab {

/// Metres as millimetres: 3 decimals below 1 mm, else 2 ("0.023 mm", "2.43 mm"); `sign`:
/// always signed, with a real minus ("−2.40 mm", "+0.029 mm").
std::string formatMillimetres(double metres, bool sign = false);
/// Radians as degrees: 4 decimals below 0.01°, 3 below 1°, else 2 ("0.0071°", "2.17°");
/// `sign` as for formatMillimetres.
std::string formatDegrees(double radians, bool sign = false);
/// Two decimals and the unit: "16.18 N", "22.19 N·m", "2.74 s".
std::string formatFixed2(double value, const char* unit);
/// "0 %" for exactly none, else two decimals ("2.72 %").
std::string formatPercent(double percent);

}  // namespace cranelab
