#pragma once
// Text in the 3-D view, drawn by Qt into a texture. Qt's fonts are there wherever the GUI runs,
// whereas osgText would need a font file and OSG's freetype plugin found at run time.
#include <osg/Geode>
#include <osg/Node>
#include <osg/Vec3>
#include <osg/Vec4>
#include <osg/ref_ptr>

#include <QString>

namespace cranelab::ui::view3d {

struct TextStyle {
  osg::Vec4 text{0.12f, 0.13f, 0.15f, 1.0f};
  osg::Vec4 background{1.0f, 1.0f, 1.0f, 0.72f};  ///< a rounded box behind the text
  int pixel_size = 13;                            ///< the font's height on the screen
  bool bold = false;
};

/// A label whose centre sits at `position` (scene units), always facing the viewer and keeping
/// its size on the screen, drawn over the scene (never hidden by the crane).
osg::ref_ptr<osg::Node> makeSceneLabel(const QString& text, const osg::Vec3& position,
                                       const TextStyle& style = {});

/// The same text as a quad in screen pixels centred on the origin, for a HUD camera.
osg::ref_ptr<osg::Geode> makeScreenText(const QString& text, const TextStyle& style);

}  // namespace cranelab::ui::view3d
