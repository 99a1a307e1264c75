#include "plots/comparison_export.h"

#include <QBuffer>
#include <QFileInfo>
#include <QFontMetrics>
#include <QImage>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSaveFile>
#include <QSvgGenerator>
#include <QWidget>
#include <functional>

#include "session/run_comparison.h"

namespace cranelab::ui {
namespace {

using Painting = std::function<void(QPainter&)>;

QString failure(const QString& path, const QString& reason) {
  return QStringLiteral("cannot write '%1': %2").arg(path, reason);
}

QString writeBytes(const QString& path, const QByteArray& bytes) {
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly)) return failure(path, file.errorString());
  if (file.write(bytes) != bytes.size()) {
    const QString why = file.errorString();
    file.cancelWriting();
    return failure(path, why);
  }
  if (!file.commit()) return failure(path, file.errorString());
  return {};
}

/// `paint` on a page of `size` pixels, encoded as the path's suffix says.
QString exportPainting(const QString& path, const QSize& size, const QString& title,
                       const Painting& paint) {
  const QString suffix = QFileInfo(path).suffix().toLower();
  QBuffer out;
  out.open(QIODevice::WriteOnly);
  if (suffix == "png") {
    QImage image(size, QImage::Format_ARGB32_Premultiplied);
    if (image.isNull()) return failure(path, QStringLiteral("the image is too large"));
    image.fill(Qt::white);
    {
      QPainter painter(&image);
      paint(painter);
    }
    if (!image.save(&out, "PNG")) return failure(path, QStringLiteral("PNG encoding failed"));
  } else if (suffix == "svg") {
    QSvgGenerator generator;
    generator.setOutputDevice(&out);
    generator.setSize(size);
    generator.setViewBox(QRect(QPoint(0, 0), size));
    generator.setTitle(title);
    QPainter painter(&generator);
    paint(painter);
  } else if (suffix == "pdf") {
    QPdfWriter pdf(&out);
    pdf.setTitle(title);
    pdf.setCreator(QStringLiteral("CraneLab"));
    pdf.setResolution(96);  // one widget pixel per PDF pixel: 96 per inch
    pdf.setPageMargins(QMarginsF(0, 0, 0, 0));
    pdf.setPageSize(QPageSize(QSizeF(size) * 72.0 / 96.0, QPageSize::Point));
    QPainter painter(&pdf);
    paint(painter);
  } else {
    return failure(path, QStringLiteral("the file name must end in .png, .svg or .pdf"));
  }
  return writeBytes(path, out.data());
}

/// The metrics table: a row per metric, a column per run (its colour in the header).
class TablePainter {
 public:
  TablePainter(const ComparisonTable& t, const QList<QColor>& colours, const QFont& font)
      : table_(t), colours_(colours), metrics_(font) {}

  int height() const { return (rowCount() + 2) * lineHeight() + 8; }

  void paint(QPainter& p, int top, int width) const {
    p.setPen(Qt::black);
    const int line = lineHeight();
    p.drawText(8, top + line,
               QString("Aligned at %1; differences (in brackets) against run %2")
                   .arg(QString::fromStdString(table_.alignment.describe()))
                   .arg(table_.baseline + 1));
    const int runs = static_cast<int>(table_.runs.size());
    const int first = nameWidth() + 16;
    const int column = runs > 0 ? std::max(60, (width - first - 8) / runs) : 60;
    for (int k = 0; k < runs; ++k) {
      const QRect cell(first + k * column, top + line, column - 6, line);
      const QString name =
          QString("%1%2").arg(k + 1).arg(k == table_.baseline ? " (baseline)" : "");
      const int swatch_left = cell.right() - metrics_.horizontalAdvance(name) - 14;
      if (colours_.value(k).isValid())
        p.fillRect(QRect(swatch_left, cell.top() + line / 4, 10, line / 2), colours_.value(k));
      p.drawText(cell, Qt::AlignRight | Qt::AlignVCenter, name);
    }
    const auto& metrics = comparisonMetrics();
    for (int m = 0; m < rowCount(); ++m) {
      const int y = top + (m + 2) * line;
      if (m % 2 == 0) p.fillRect(QRect(4, y, width - 8, line), QColor(0xf2, 0xf2, 0xf2));
      p.drawText(QRect(8, y, nameWidth(), line), Qt::AlignLeft | Qt::AlignVCenter,
                 rowName(metrics[m]));
      for (int k = 0; k < runs; ++k)
        p.drawText(QRect(first + k * column, y, column - 6, line),
                   Qt::AlignRight | Qt::AlignVCenter,
                   QString::fromStdString(table_.cellText(m, k)));
    }
  }

 private:
  int rowCount() const { return static_cast<int>(comparisonMetrics().size()); }
  int lineHeight() const { return metrics_.height() + 4; }
  static QString rowName(const ComparisonMetric& m) {
    return QString("%1 [%2]").arg(QString::fromUtf8(m.name), QString::fromUtf8(m.unit));
  }
  int nameWidth() const {
    int w = 0;
    for (const ComparisonMetric& m : comparisonMetrics())
      w = std::max(w, metrics_.horizontalAdvance(rowName(m)));
    return w;
  }
  const ComparisonTable& table_;
  const QList<QColor>& colours_;
  QFontMetrics metrics_;
};

}  // namespace

QString exportComparison(QWidget* plots, const ComparisonTable& table, const QList<QColor>& colours,
                         const QString& path) {
  const TablePainter t(table, colours, plots->font());
  const QSize size(plots->width(), plots->height() + t.height());
  return exportPainting(path, size, QStringLiteral("CraneLab run comparison"), [&](QPainter& p) {
    p.fillRect(QRect(QPoint(0, 0), size), Qt::white);
    plots->render(&p);
    p.setFont(plots->font());
    t.paint(p, plots->height(), size.width());
  });
}

QString exportWidgetPdf(QWidget* widget, const QString& path, const QString& title) {
  if (QFileInfo(path).suffix().toLower() != "pdf")
    return failure(path, QStringLiteral("the file name must end in .pdf"));
  return exportPainting(path, widget->size(), title, [&](QPainter& p) { widget->render(&p); });
}

}  // namespace cranelab::ui
