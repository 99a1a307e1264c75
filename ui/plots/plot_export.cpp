#include "plots/plot_export.h"

#include <cmath>
#include <cstdio>

#include <QBuffer>
#include <QImage>
#include <QPainter>
#include <QSaveFile>
#include <QSvgGenerator>
#include <QWidget>

#include "plots/signal_history.h"

namespace cranelab::ui {
namespace {

QString failure(const QString& path, const QString& reason) {
  return QStringLiteral("cannot write '%1': %2").arg(path, reason);
}

/// Opens a QSaveFile, lets `write` fill it, commits; the reason of the first failure.
template <typename F>
QString writeAtomically(const QString& path, F&& write) {
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly)) return failure(path, file.errorString());
  QString why = write(file);
  if (why.isEmpty() && file.error() != QFileDevice::NoError) why = file.errorString();
  if (!why.isEmpty()) {
    file.cancelWriting();
    return failure(path, why);
  }
  if (!file.commit()) return failure(path, file.errorString());
  return {};
}

/// Buffers text and writes it in blocks; remembers the first failed write.
class CsvOut {
 public:
  explicit CsvOut(QSaveFile& f) : file_(f) { buffer_.reserve(1 << 17); }
  void cell(const char* text) {
    if (!first_) buffer_.append(',');
    first_ = false;
    buffer_.append(text);
  }
  void number(const char* format, double v) {
    char text[40];
    std::snprintf(text, sizeof text, format, v);
    cell(text);
  }
  void endRow() {
    buffer_.append('\n');
    first_ = true;
    if (buffer_.size() >= (1 << 16)) flush();
  }
  bool flush() {
    if (!buffer_.isEmpty() && ok_) ok_ = file_.write(buffer_) == buffer_.size();
    buffer_.clear();
    return ok_;
  }

 private:
  QSaveFile& file_;
  QByteArray buffer_;
  bool first_ = true;
  bool ok_ = true;
};

}  // namespace

QString exportWidgetPng(QWidget* widget, const QString& path, double scale) {
  if (!(scale >= 0.25 && scale <= 8.0))
    return failure(path, QStringLiteral("the scale must be between 0.25 and 8"));
  QImage image(widget->size() * scale, QImage::Format_ARGB32_Premultiplied);
  if (image.isNull()) return failure(path, QStringLiteral("the image is too large"));
  // Drawn at `scale` device pixels per widget pixel: text and lines are drawn anew at the
  // resolution asked for, not magnified.
  image.setDevicePixelRatio(scale);
  image.fill(Qt::white);
  {
    QPainter painter(&image);
    widget->render(&painter);
  }
  return writeAtomically(path, [&](QSaveFile& file) {
    return image.save(&file, "PNG") ? QString() : QStringLiteral("PNG encoding failed");
  });
}

QString exportWidgetSvg(QWidget* widget, const QString& path, const QString& title) {
  QBuffer svg;
  svg.open(QIODevice::WriteOnly);
  {
    QSvgGenerator generator;
    generator.setOutputDevice(&svg);
    generator.setSize(widget->size());
    generator.setViewBox(QRect(QPoint(0, 0), widget->size()));
    generator.setTitle(title);
    generator.setDescription(QStringLiteral("CraneLab live plots"));
    QPainter painter(&generator);
    widget->render(&painter);
  }
  return writeAtomically(path, [&](QSaveFile& file) {
    return file.write(svg.data()) == svg.data().size() ? QString() : file.errorString();
  });
}

QString exportHistoryCsv(const SignalHistory& history, const TimeInterval& range,
                         const QString& path) {
  // The finest level that still reaches back to the range's start.
  int k = 0;
  while (k + 1 < SignalHistory::kLevels &&
         (history.level(k).empty() || history.level(k).time(0) > range.begin))
    ++k;
  const HistoryLevel& level = history.level(k);
  const bool envelope = level.bucketSeconds() > 0.0;
  return writeAtomically(path, [&](QSaveFile& file) {
    CsvOut out(file);
    out.cell("t_s");
    for (const ChannelInfo& info : kChannelInfo) {
      if (!envelope) {
        out.cell(info.csv_name);
        continue;
      }
      out.cell((std::string(info.csv_name) + "_min").c_str());
      out.cell((std::string(info.csv_name) + "_max").c_str());
    }
    out.cell("fresh");
    out.endRow();
    for (int i = level.lowerBound(range.begin); i < level.size(); ++i) {
      const double t = level.time(i);
      if (t > range.end) break;
      const bool stale = level.stale(i);
      out.number("%.6f", t);
      for (int c = 0; c < kChannelCount; ++c) {
        const auto ch = static_cast<Channel>(c);
        const float lo = level.low(ch, i), hi = level.high(ch, i);
        const bool empty = (stale && kChannelInfo[c].measured) || !(lo <= hi);
        for (int part = 0; part < (envelope ? 2 : 1); ++part) {
          if (empty)
            out.cell("");
          else
            out.number("%.7g", part == 0 ? lo : hi);
        }
      }
      out.cell(stale ? "0" : "1");
      out.endRow();
    }
    return out.flush() ? QString() : file.errorString();
  });
}

}  // namespace cranelab::ui
