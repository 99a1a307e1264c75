#include "report/svg_writer.h"

#include <cstdio>

namespace cranelab::report {
namespace {
/// A coordinate to 0.01 units, without trailing zeros ("12.5", "300").
std::string num(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", v);
  std::string s = text;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

std::string colour(Rgb c) {
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", c.r, c.g, c.b);
  return text;
}

std::string pointsAttribute(const std::vector<Point>& points) {
  std::string out;
  out.reserve(points.size() * 14);
  for (const Point& p : points) out += (out.empty() ? "" : " ") + num(p.x) + "," + num(p.y);
  return out;
}

std::string polyline(const SceneLine& l) {
  std::string out = "<polyline";
  if (!l.id.empty()) out += " id=\"" + escapeMarkup(l.id) + "\" class=\"series\"";
  out += " fill=\"none\" stroke=\"" + colour(l.colour) + "\" stroke-width=\"" + num(l.width) +
         "\" stroke-linejoin=\"round\"";
  if (l.dashed) out += " stroke-dasharray=\"6 4\"";
  out += " points=\"" + pointsAttribute(l.points) + "\"";
  if (l.title.empty()) return out + "/>\n";
  return out + "><title>" + escapeMarkup(l.title) + "</title></polyline>\n";
}

std::string text(const SceneText& t, Rgb ink) {
  static const char* const kAnchors[] = {"start", "middle", "end"};
  std::string out = "<text x=\"" + num(t.at.x) + "\" y=\"" + num(t.at.y) + "\" font-size=\"" +
                    num(t.size) + "\" fill=\"" + colour(ink) + "\" text-anchor=\"" +
                    kAnchors[static_cast<int>(t.anchor)] + "\"";
  if (t.bold) out += " font-weight=\"bold\"";
  if (t.vertical) out += " transform=\"rotate(-90 " + num(t.at.x) + " " + num(t.at.y) + ")\"";
  return out + ">" + escapeMarkup(t.text) + "</text>\n";
}
}  // namespace

std::string escapeMarkup(const std::string& in) {
  std::string out;
  out.reserve(in.size());
  for (char c : in) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string svgElement(const Scene& s) {
  std::string out = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(s.width) +
                    "\" height=\"" + num(s.height) + "\" viewBox=\"0 0 " + num(s.width) + " " +
                    num(s.height) +
                    "\" font-family=\"DejaVu Sans, Verdana, sans-serif\" role=\"img\">\n"
                    "<title>" +
                    escapeMarkup(s.title) +
                    "</title>\n"
                    "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  for (const SceneLine& l : s.grid) out += polyline(l);
  out += "<rect x=\"" + num(s.frame_top_left.x) + "\" y=\"" + num(s.frame_top_left.y) +
         "\" width=\"" + num(s.frame_bottom_right.x - s.frame_top_left.x) + "\" height=\"" +
         num(s.frame_bottom_right.y - s.frame_top_left.y) + "\" fill=\"none\" stroke=\"" +
         colour(s.ink) + "\" stroke-width=\"1\"/>\n";
  for (const SceneLine& l : s.lines) out += polyline(l);
  for (const SceneText& t : s.texts) out += text(t, s.ink);
  return out + "</svg>\n";
}

std::string svgFile(const Scene& s) {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n" + svgElement(s);
}

}  // namespace cranelab::report
