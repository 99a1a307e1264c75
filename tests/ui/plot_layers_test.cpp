// The items that draw a time plot's lines and grid (plots/series_layer.h, plots/tick_grid.h):
// where they put data and ticks on screen, what they leave out, and what a vector file gets.
#include <cmath>

#include <gtest/gtest.h>

#include <QBuffer>
#include <QGraphicsScene>
#include <QImage>
#include <QPainter>
#include <QSvgGenerator>

#include "plots/series_layer.h"
#include "plots/tick_grid.h"

namespace cranelab::ui {
namespace {

const QRectF kArea(10, 10, 200, 100);  // t 0..10 s across, values 0..1 up

/// A scene holding one item, rendered 1:1 onto white.
QImage render(QGraphicsScene& scene) {
  QImage image(230, 130, QImage::Format_RGB32);
  image.fill(Qt::white);
  QPainter painter(&image);
  scene.render(&painter, QRectF(0, 0, 230, 130), QRectF(0, 0, 230, 130));
  return image;
}

bool reddish(QRgb c) {
  return qRed(c) > 150 && qGreen(c) < 150 && qBlue(c) < 150;
}

/// Rows of column x where the pixel is reddish.
std::vector<int> redRows(const QImage& image, int x) {
  std::vector<int> rows;
  for (int y = 0; y < image.height(); ++y)
    if (reddish(image.pixel(x, y))) rows.push_back(y);
  return rows;
}

struct LayerScene {
  QGraphicsScene scene;
  SeriesLayer* layer = new SeriesLayer(nullptr);
  LayerScene() {
    scene.addItem(layer);
    layer->setMapping(kArea, 0.0, 10.0, 0.0, 1.0);
  }
};

TEST(SeriesLayer, DrawsTheDataWhereTheAxesPutThemAndNothingOutsideThePlotArea) {
  LayerScene s;
  const int red = s.layer->addSeries(QPen(Qt::red, 1.5));
  // A level line at 0.5 from t = -5 (left of the area) to 10, then a step up to 0.9.
  s.layer->setPieces(red, {{{-5.0, 0.5}, {5.0, 0.5}, {5.0, 0.9}, {10.0, 0.9}}});
  const QImage image = render(s.scene);
  // Value 0.5 is 50 px above the area's bottom (row 110): row 60, about 1.5 px thick.
  const std::vector<int> at_2s = redRows(image, 50);  // t = 2 s
  ASSERT_FALSE(at_2s.empty());
  EXPECT_GE(at_2s.front(), 59);
  EXPECT_LE(at_2s.back(), 62);
  const std::vector<int> at_8s = redRows(image, 170);  // value 0.9: row 20
  ASSERT_FALSE(at_8s.empty());
  EXPECT_GE(at_8s.front(), 19);
  EXPECT_LE(at_8s.back(), 22);
  // t < 0 lies left of the area (x < 10): clipped, though the piece starts at x = -90.
  for (int x = 0; x < 9; ++x) EXPECT_TRUE(redRows(image, x).empty()) << "column " << x;
  EXPECT_TRUE(redRows(image, 220).empty()) << "right of the area";
}

TEST(SeriesLayer, AHiddenSeriesIsNotDrawnAndEmptyPiecesAreNotCounted) {
  LayerScene s;
  const int red = s.layer->addSeries(QPen(Qt::red, 1.5));
  s.layer->setPieces(red, {{{0.0, 0.5}, {4.0, 0.5}}, {}, {{6.0, 0.5}, {10.0, 0.5}}});
  EXPECT_EQ(s.layer->pieceCount(red), 2);
  EXPECT_FALSE(redRows(render(s.scene), 50).empty());
  EXPECT_TRUE(redRows(render(s.scene), 110).empty()) << "the gap between the pieces (t = 5 s)";
  s.layer->setSeriesVisible(red, false);
  EXPECT_TRUE(redRows(render(s.scene), 50).empty());
}

TEST(SeriesLayer, FollowsANewMapping) {
  LayerScene s;
  const int red = s.layer->addSeries(QPen(Qt::red, 1.5));
  s.layer->setPieces(red, {{{0.0, 0.5}, {10.0, 0.5}}});
  s.layer->setMapping(kArea, 0.0, 10.0, 0.25, 1.25);  // 0.5 is now a quarter up: row 85
  const std::vector<int> rows = redRows(render(s.scene), 50);
  ASSERT_FALSE(rows.empty());
  EXPECT_GE(rows.front(), 84);
  EXPECT_LE(rows.back(), 87);
}

TEST(SeriesLayer, AVectorFileGetsOneStrokePerPieceInTheSeriesPen) {
  LayerScene s;
  QPen dashed(QColor(0x12, 0x34, 0x56), 1.5);
  dashed.setDashPattern({4.0, 3.0});
  const int line = s.layer->addSeries(dashed);
  s.layer->setPieces(line, {{{0.0, 0.2}, {4.0, 0.3}}, {{6.0, 0.4}, {9.0, 0.5}, {10.0, 0.6}}});
  QBuffer svg;
  QSvgGenerator generator;
  generator.setOutputDevice(&svg);
  generator.setSize(QSize(230, 130));
  {
    QPainter painter(&generator);
    s.scene.render(&painter, QRectF(0, 0, 230, 130), QRectF(0, 0, 230, 130));
  }
  const QString text = QString::fromUtf8(svg.data());
  EXPECT_EQ(text.count("<polyline"), 2) << "one per piece, not the screen's two passes";
  EXPECT_TRUE(text.contains("stroke=\"#123456\"")) << text.toStdString();
  EXPECT_TRUE(text.contains("stroke-width=\"1.5\""));
  EXPECT_TRUE(text.contains("stroke-dasharray")) << "dashed";
}

TEST(SeriesLayer, AnImageDrawnAtTwiceTheSizeGetsTheLineAtTwiceTheWidth) {
  LayerScene s;
  const int red = s.layer->addSeries(QPen(Qt::red, 1.5));
  s.layer->setPieces(red, {{{0.0, 0.5}, {10.0, 0.5}}});
  QImage image(460, 260, QImage::Format_RGB32);  // a PNG export at scale 2
  image.fill(Qt::white);
  {
    QPainter painter(&image);
    s.scene.render(&painter, QRectF(0, 0, 460, 260), QRectF(0, 0, 230, 130));
  }
  const std::vector<int> rows = redRows(image, 100);  // the 1.5 px pen, scaled: ~3 px
  ASSERT_FALSE(rows.empty());
  EXPECT_LE(rows.size(), 4u);
  EXPECT_GE(rows.front(), 117);
  EXPECT_LE(rows.back(), 123);
  // Solid at its core: two full-colour rows (two 1 px screen passes would give faint ones).
  int solid = 0;
  for (const int y : rows) solid += qGreen(image.pixel(100, y)) < 40 ? 1 : 0;
  EXPECT_GE(solid, 2);
}

TEST(TickValues, AreTheMultiplesOfTheStepInTheRangeWithoutMinusZero) {
  const std::vector<double> ticks = tickValues(-1.0 - 1e-9, 1.0 + 1e-9, 0.2);
  ASSERT_EQ(ticks.size(), 11u);
  EXPECT_DOUBLE_EQ(ticks.front(), -1.0);
  EXPECT_DOUBLE_EQ(ticks.back(), 1.0);
  EXPECT_EQ(ticks[5], 0.0);
  EXPECT_FALSE(std::signbit(ticks[5])) << "0, never -0";
  EXPECT_EQ(tickValues(0.05, 0.15, 0.2).size(), 0u) << "no multiple inside";
  EXPECT_TRUE(tickValues(0, 1, 0.0).empty());
  EXPECT_TRUE(tickValues(0, 1, -0.1).empty());
  EXPECT_TRUE(tickValues(0, 100, 1.0, 50).empty()) << "more than max_ticks";
}

TEST(TickGrid, DrawsItsLinesAcrossThePlotAreaOnly) {
  QGraphicsScene scene;
  auto* grid = new TickGrid(nullptr, QPen(Qt::red, 0), QPen(Qt::blue, 0));
  scene.addItem(grid);
  grid->setLines(kArea, {60.0, 160.0}, {35.0});
  const QImage image = render(scene);
  const std::vector<int> column = redRows(image, 60);
  ASSERT_FALSE(column.empty());
  EXPECT_GE(column.front(), 10);
  EXPECT_LE(column.back(), 110) << "from the area's top to its bottom, not beyond";
  EXPECT_GT(column.size(), 90u);
  EXPECT_FALSE(redRows(image, 160).empty());
  EXPECT_TRUE(redRows(image, 100).size() <= 2u) << "only the horizontal line crosses x = 100";
  // The frame: the left and bottom edges in the axis pen.
  EXPECT_EQ(image.pixel(10, 50), QColor(Qt::blue).rgb());
  EXPECT_EQ(image.pixel(100, 110), QColor(Qt::blue).rgb());
}

}  // namespace
}  // namespace cranelab::ui
