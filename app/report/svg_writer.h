#pragma once
// A plot scene (plot_scene.h) as SVG, written directly rather than through QSvgGenerator:
// QSvgGenerator (Qt 6.4) emits every primitive as an anonymous <polyline> in a <g> per pen
// (a line of the grid looks like a series) and can give no element an id or a title, and
// the report's SVGs name each series (id, class "series", <title>) so that a reader, a
// browser's tooltip and the tests can tell them apart.
#include <string>

#include "report/plot_scene.h"

namespace cranelab::report {

/// The scene as an SVG file (XML declaration, then the <svg> element).
std::string svgFile(const Scene& scene);
/// The <svg> element alone, for inlining into HTML.
std::string svgElement(const Scene& scene);
/// `text` with &, <, > and " escaped (XML and HTML alike).
std::string escapeMarkup(const std::string& text);

}  // namespace cranelab::report
