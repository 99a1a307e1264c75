#pragma once
// Exports of a replay's comparison (docs/gui.md, "Comparing runs"): the plots as drawn (the
// overlays in their colours) with the Runs panel's metrics table beneath, one page, as PNG,
// SVG or PDF by the file's suffix (.png, .svg, .pdf). Returns an empty string on success,
// else "cannot write '<path>': <reason>"; written beside the path and renamed at the end
// (QSaveFile), so an existing file stays as it was when the export fails.
#include <QColor>
#include <QList>
#include <QString>

class QWidget;

namespace cranelab::ui {

struct ComparisonTable;

QString exportComparison(QWidget* plots, const ComparisonTable& table, const QList<QColor>& colours,
                         const QString& path);

/// The plots alone as a one-page PDF of the widget's size.
QString exportWidgetPdf(QWidget* widget, const QString& path, const QString& title);

}  // namespace cranelab::ui
