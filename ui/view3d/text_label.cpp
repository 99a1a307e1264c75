#include "view3d/text_label.h"

#include <cmath>
#include <cstring>

#include <osg/AutoTransform>
#include <osg/BlendFunc>
#include <osg/Depth>
#include <osg/Geometry>
#include <osg/Image>
#include <osg/Texture2D>

#include <QFont>
#include <QFontMetricsF>
#include <QImage>
#include <QPainter>
#include <QPainterPath>

namespace cranelab::ui::view3d {

namespace {

// Drawn at twice the screen size and filtered down: sharper than a 1:1 texture, which linear
// filtering blurs whenever the quad lands between pixels.
constexpr int kOversample = 2;

QColor toQColor(const osg::Vec4& c) {
  return QColor::fromRgbF(c.r(), c.g(), c.b(), c.a());
}

QImage renderText(const QString& text, const TextStyle& style) {
  QFont font;
  font.setPixelSize(style.pixel_size * kOversample);
  font.setBold(style.bold);
  const QFontMetricsF metrics(font);
  const double pad = 0.45 * style.pixel_size * kOversample;
  const QSizeF size(metrics.horizontalAdvance(text) + 2 * pad, metrics.height() + pad);
  QImage image(static_cast<int>(std::ceil(size.width())),
               static_cast<int>(std::ceil(size.height())), QImage::Format_RGBA8888);
  image.fill(Qt::transparent);
  QPainter painter(&image);
  painter.setRenderHint(QPainter::Antialiasing);
  painter.setRenderHint(QPainter::TextAntialiasing);
  QPainterPath box;
  box.addRoundedRect(QRectF(QPointF(0, 0), size), pad, pad);
  painter.fillPath(box, toQColor(style.background));
  painter.setFont(font);
  painter.setPen(toQColor(style.text));
  painter.drawText(QRectF(QPointF(0, 0), size), Qt::AlignCenter, text);
  painter.end();
  return image;
}

osg::ref_ptr<osg::Image> toOsgImage(const QImage& image) {
  const int bytes = static_cast<int>(image.sizeInBytes());
  auto* data = new unsigned char[static_cast<std::size_t>(bytes)];
  std::memcpy(data, image.constBits(), static_cast<std::size_t>(bytes));
  osg::ref_ptr<osg::Image> result = new osg::Image;
  result->setImage(image.width(), image.height(), 1, GL_RGBA, GL_RGBA, GL_UNSIGNED_BYTE, data,
                   osg::Image::USE_NEW_DELETE, 4);
  return result;
}

// A textured quad of the image's size in screen pixels, centred on the origin. Qt's first row is
// the top of the text, GL's first row the bottom of the texture: the t coordinates run down.
osg::ref_ptr<osg::Geode> quadOf(const QImage& image) {
  const float w = static_cast<float>(image.width()) / kOversample;
  const float h = static_cast<float>(image.height()) / kOversample;
  osg::ref_ptr<osg::Geometry> quad = osg::createTexturedQuadGeometry(
      osg::Vec3(-w / 2, -h / 2, 0), osg::Vec3(w, 0, 0), osg::Vec3(0, h, 0), 0.0f, 1.0f, 1.0f, 0.0f);
  osg::ref_ptr<osg::Texture2D> texture = new osg::Texture2D(toOsgImage(image));
  texture->setFilter(osg::Texture::MIN_FILTER, osg::Texture::LINEAR_MIPMAP_LINEAR);
  texture->setFilter(osg::Texture::MAG_FILTER, osg::Texture::LINEAR);
  texture->setWrap(osg::Texture::WRAP_S, osg::Texture::CLAMP_TO_EDGE);
  texture->setWrap(osg::Texture::WRAP_T, osg::Texture::CLAMP_TO_EDGE);
  texture->setResizeNonPowerOfTwoHint(false);
  osg::ref_ptr<osg::Vec4Array> white = new osg::Vec4Array;
  white->push_back(osg::Vec4(1, 1, 1, 1));
  quad->setColorArray(white, osg::Array::BIND_OVERALL);
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  geode->addDrawable(quad);
  osg::StateSet* state = geode->getOrCreateStateSet();
  state->setTextureAttributeAndModes(0, texture);
  state->setMode(GL_LIGHTING, osg::StateAttribute::OFF | osg::StateAttribute::PROTECTED);
  state->setMode(GL_BLEND, osg::StateAttribute::ON);
  state->setAttributeAndModes(new osg::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA));
  // Over everything else, and last: a label hidden behind the jib would not label anything.
  state->setMode(GL_DEPTH_TEST, osg::StateAttribute::OFF);
  state->setRenderBinDetails(20, "RenderBin");
  return geode;
}

}  // namespace

osg::ref_ptr<osg::Node> makeSceneLabel(const QString& text, const osg::Vec3& position,
                                       const TextStyle& style) {
  osg::ref_ptr<osg::AutoTransform> label = new osg::AutoTransform;
  label->setPosition(position);
  label->setAutoRotateMode(osg::AutoTransform::ROTATE_TO_SCREEN);
  label->setAutoScaleToScreen(true);  // one unit = one pixel
  label->addChild(quadOf(renderText(text, style)));
  return label;
}

osg::ref_ptr<osg::Geode> makeScreenText(const QString& text, const TextStyle& style) {
  return quadOf(renderText(text, style));
}

}  // namespace cranelab::ui::view3d
