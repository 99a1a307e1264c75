#pragma once
// A plot scene (plot_scene.h) painted with QPainter: the report's PNGs. Needs a
// QGuiApplication (fonts); no display: the offscreen platform does (report_main.cpp).
#include <QByteArray>

#include "report/plot_scene.h"

class QPainter;

namespace cranelab::report {

/// Paints the scene; one scene unit is one unit of the painter's coordinates.
void paintScene(QPainter& painter, const Scene& scene);
/// The scene as a PNG file's bytes, `scale` pixels per scene unit (empty if encoding failed).
QByteArray pngOf(const Scene& scene, double scale);

}  // namespace cranelab::report
