#pragma once
// Writing the plots to files: an image (PNG at a chosen scale), a drawing (SVG, strokes
// and text), and the samples of a time range (CSV). Every function returns an
// empty string on success, or "cannot write '<path>': <reason>". A failed export leaves
// nothing under the final name: the file is written beside it and renamed at the end
// (QSaveFile), so an existing file stays as it was.
#include <QString>

#include "plots/time_interval.h"

class QWidget;

namespace cranelab::ui {

class SignalHistory;

/// `scale` x the widget's size in pixels (0.25 to 8).
QString exportWidgetPng(QWidget* widget, const QString& path, double scale);
QString exportWidgetSvg(QWidget* widget, const QString& path, const QString& title);
/// The samples with begin <= t <= end: `t_s`, every channel in SI units (the names say
/// which), `fresh`. A measured channel's cell is empty where the sample is not fresh (its
/// value was held, not measured). Where the full-rate samples are gone (older than the
/// full-rate part of the history), each row is a bucket: `<name>_min` and `<name>_max`.
QString exportHistoryCsv(const SignalHistory& history, const TimeInterval& range,
                         const QString& path);

}  // namespace cranelab::ui
