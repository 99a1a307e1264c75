#include "view3d/crane_scene.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <osg/BlendFunc>
#include <osg/ComputeBoundsVisitor>
#include <osg/Depth>
#include <osg/Geode>
#include <osg/Light>
#include <osg/LightModel>
#include <osg/LightSource>
#include <osg/LineWidth>
#include <osg/Material>

#include <QString>

#include "units.h"
#include "view3d/mesh_builder.h"
#include "view3d/text_label.h"

namespace cranelab::ui::view3d {

namespace {

// --- Dimensions (m). The rail height and the cable come from the model; the rest is drawn to
// the scale of the laboratory crane (jib reach ~0.6 m) and only has to look right.
constexpr float kRail = static_cast<float>(kRailHeight_m);
constexpr float kFloorHalf = 2.0f;
constexpr float kBaseHalf = 0.17f;
constexpr float kBaseTop = 0.05f;
constexpr float kMastHalf = 0.04f;
constexpr float kMastTop = kRail - 0.03f;  // the slewing ring sits between mast and jib
constexpr float kChord = 0.005f;
constexpr float kLacing = 0.003f;
// Sides of the lattice's tubes: a lacing member is 1–3 px wide at the default camera, where 6
// sides look round; they are most of the scene's triangles, and llvmpipe shades and bins
// every vertex on the GUI thread.
constexpr int kChordSides = 8;
constexpr int kLacingSides = 6;
constexpr float kJibHalfWidth = 0.03f;
constexpr float kJibBottom = kRail + 0.012f;  // the bottom chords are the trolley's rails
constexpr float kJibTop = kRail + 0.085f;
constexpr float kJibStart = -0.03f;
constexpr float kJibTip = 0.69f;
constexpr float kCounterJibEnd = -0.34f;
constexpr float kPanel = 0.06f;
constexpr float kApex = kRail + 0.30f;
constexpr float kCableRadius = 0.0022f;  // thicker than real so that it stays >1 px wide
// The payload at its nominal mass: a cylinder centred on the cable's end, a hook ring above.
constexpr float kPayloadRadius = 0.026f;
constexpr float kPayloadTop = 0.022f;
constexpr float kPayloadBottom = -0.028f;
constexpr float kHookTop = 0.032f;
constexpr float kShadowRadius = 0.032f;
// Labels carry this node mask bit: their size is in screen pixels, so bounds and framing skip
// them (a bounding box would read their pixels as metres).
constexpr unsigned int kLabelMask = 0x2u;

// --- Colours: an industrial palette on a light background.
const osg::Vec4 kBackground(0.89f, 0.91f, 0.94f, 1.0f);
const osg::Vec4 kStructure(0.93f, 0.68f, 0.14f, 1.0f);
const osg::Vec4 kSteel(0.28f, 0.30f, 0.34f, 1.0f);
const osg::Vec4 kConcrete(0.62f, 0.62f, 0.60f, 1.0f);
const osg::Vec4 kCab(0.86f, 0.87f, 0.89f, 1.0f);
const osg::Vec4 kCable(0.12f, 0.12f, 0.13f, 1.0f);
const osg::Vec4 kPayload(0.16f, 0.40f, 0.75f, 1.0f);
const osg::Vec4 kTarget(0.10f, 0.62f, 0.32f, 1.0f);
const osg::Vec4 kFloor(0.965f, 0.97f, 0.975f, 1.0f);
const osg::Vec4 kGridMinor(0.80f, 0.82f, 0.85f, 1.0f);
const osg::Vec4 kGridMajor(0.64f, 0.67f, 0.72f, 1.0f);
const osg::Vec4 kAxisX(0.80f, 0.20f, 0.18f, 1.0f);
const osg::Vec4 kAxisY(0.20f, 0.62f, 0.25f, 1.0f);
const osg::Vec4 kAnnotation(0.30f, 0.32f, 0.36f, 1.0f);
// Stale: what no longer shows the crane as it is. Grey (no hue: it reads as "not live" on any
// screen) and translucent (the parts are where they were, not where they are).
const osg::Vec4 kStale(0.55f, 0.56f, 0.58f, 0.45f);

osg::Vec4 withAlpha(osg::Vec4 colour, float alpha) {
  colour.a() = alpha;
  return colour;
}

// --- State helpers.

void makeTranslucent(osg::StateSet* state) {
  state->setMode(GL_BLEND, osg::StateAttribute::ON);
  state->setAttributeAndModes(new osg::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA));
  // Translucent parts are drawn last, back to front, and must not hide what lies behind them.
  state->setRenderingHint(osg::StateSet::TRANSPARENT_BIN);
  state->setAttributeAndModes(new osg::Depth(osg::Depth::LESS, 0.0, 1.0, false));
}

void makeUnlit(osg::StateSet* state) {
  state->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
}

osg::ref_ptr<osg::Geode> solid(const MeshBuilder& mesh, const osg::Vec4& colour,
                               float shininess = 24.0f) {
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  geode->addDrawable(mesh.build());
  osg::ref_ptr<osg::Material> material = new osg::Material;
  material->setAmbient(osg::Material::FRONT_AND_BACK, colour);
  material->setDiffuse(osg::Material::FRONT_AND_BACK, colour);
  material->setSpecular(osg::Material::FRONT_AND_BACK, osg::Vec4(0.25f, 0.25f, 0.25f, 1.0f));
  material->setShininess(osg::Material::FRONT_AND_BACK, shininess);
  geode->getOrCreateStateSet()->setAttributeAndModes(material);
  if (colour.a() < 1.0f) makeTranslucent(geode->getOrCreateStateSet());
  return geode;
}

// Unlit, flat-coloured (the colour does not depend on the view), for marks and overlays.
osg::ref_ptr<osg::Geode> flat(osg::ref_ptr<osg::Geometry> geometry, const osg::Vec4& colour,
                              float line_width = 1.0f) {
  osg::ref_ptr<osg::Vec4Array> colours = new osg::Vec4Array;
  colours->push_back(colour);
  geometry->setColorArray(colours, osg::Array::BIND_OVERALL);
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  geode->addDrawable(geometry);
  osg::StateSet* state = geode->getOrCreateStateSet();
  makeUnlit(state);
  if (line_width != 1.0f) state->setAttributeAndModes(new osg::LineWidth(line_width));
  if (colour.a() < 1.0f) makeTranslucent(state);
  return geode;
}

osg::ref_ptr<osg::Geode> flat(const MeshBuilder& mesh, const osg::Vec4& colour) {
  return flat(mesh.build(), colour);
}

osg::Matrixd toOsg(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation) {
  // OSG multiplies row vectors (v' = v·M): the rotation goes in transposed, the translation in
  // the last row.
  osg::Matrixd m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m(i, j) = rotation(j, i);
    m(3, i) = translation[i];
  }
  return m;
}

osg::Vec3d toOsg(const Eigen::Vector3d& v) {
  return osg::Vec3d(v.x(), v.y(), v.z());
}

/// The transforms a pose moves, the crane's and its ghost's alike.
struct MovingParts {
  osg::MatrixTransform* slewing;  ///< mast top, jib and everything on it
  osg::MatrixTransform* trolley;  ///< along the jib
  osg::MatrixTransform* cable;    ///< a unit cable, scaled to the length
  osg::MatrixTransform* payload;  ///< a unit payload, scaled to the payload's size
};

void place(const MovingParts& parts, const CranePose& pose, double payload_size) {
  parts.slewing->setMatrix(toOsg(pose.jib_rotation, Eigen::Vector3d::Zero()));
  const double x = pose.jib_rotation.col(0).dot(pose.trolley);
  parts.trolley->setMatrix(osg::Matrixd::translate(x, 0.0, 0.0));
  const double length = (pose.payload - pose.trolley).norm();
  parts.cable->setMatrix(osg::Matrixd::scale(1.0, 1.0, length) *
                         toOsg(pose.payload_rotation, pose.trolley));
  // The payload is a unit cube, scaled.
  parts.payload->setMatrix(osg::Matrixd::scale(payload_size, payload_size, payload_size) *
                           toOsg(pose.payload_rotation, pose.payload));
}

// --- Lights: fixed in the world (a key light from above the viewer's side and a weak fill from
// the opposite side), so that shading stays consistent while the user orbits.

osg::ref_ptr<osg::LightSource> directionalLight(int number, const osg::Vec3& towards_light,
                                                float diffuse, float specular) {
  osg::ref_ptr<osg::Light> light = new osg::Light(number);
  light->setPosition(osg::Vec4(towards_light, 0.0f));
  light->setAmbient(osg::Vec4(0.0f, 0.0f, 0.0f, 1.0f));
  light->setDiffuse(osg::Vec4(diffuse, diffuse, diffuse, 1.0f));
  light->setSpecular(osg::Vec4(specular, specular, specular, 1.0f));
  osg::ref_ptr<osg::LightSource> source = new osg::LightSource;
  source->setLight(light);
  source->setReferenceFrame(osg::LightSource::RELATIVE_RF);
  return source;
}

void addLights(osg::Group* root) {
  osg::StateSet* state = root->getOrCreateStateSet();
  osg::ref_ptr<osg::LightModel> model = new osg::LightModel;
  model->setAmbientIntensity(osg::Vec4(0.38f, 0.38f, 0.40f, 1.0f));
  model->setTwoSided(true);  // flat rings and discs are seen from below too
  state->setAttributeAndModes(model);
  // The viewer's own headlight is off (NO_LIGHT), and with it the GL_LIGHTING it would enable.
  state->setMode(GL_LIGHTING, osg::StateAttribute::ON);
  state->setMode(GL_NORMALIZE, osg::StateAttribute::ON);  // the cable is scaled to L
  const auto key = directionalLight(0, osg::Vec3(0.45f, -0.75f, 1.0f), 0.72f, 0.5f);
  const auto fill = directionalLight(1, osg::Vec3(-0.6f, 0.5f, 0.35f), 0.28f, 0.0f);
  for (const auto& source : {key, fill}) {
    source->setStateSetModes(*state, osg::StateAttribute::ON);
    root->addChild(source);
  }
}

// --- Static parts.

osg::ref_ptr<osg::Vec3Array> gridLines(float spacing, float z, bool skip_major) {
  osg::ref_ptr<osg::Vec3Array> lines = new osg::Vec3Array;
  const int n = static_cast<int>(std::lround(kFloorHalf / spacing));
  for (int i = -n; i <= n; ++i) {
    if (skip_major && i % 5 == 0) continue;
    const float c = static_cast<float>(i) * spacing;
    lines->push_back(osg::Vec3(c, -kFloorHalf, z));
    lines->push_back(osg::Vec3(c, kFloorHalf, z));
    lines->push_back(osg::Vec3(-kFloorHalf, c, z));
    lines->push_back(osg::Vec3(kFloorHalf, c, z));
  }
  return lines;
}

osg::ref_ptr<osg::Geode> axisLine(const osg::Vec3& direction, const osg::Vec4& colour) {
  osg::ref_ptr<osg::Vec3Array> line = new osg::Vec3Array;
  line->push_back(direction * (kBaseHalf + 0.03f) + osg::Vec3(0, 0, 0.002f));
  line->push_back(direction * 0.5f + osg::Vec3(0, 0, 0.002f));
  return flat(makeLines(line), colour, 2.5f);
}

// A quarter arc on the floor from +x towards +y with an arrow head: the sense of positive θ.
osg::ref_ptr<osg::Geode> thetaArrow() {
  constexpr float kRadius = 0.30f, kZ = 0.003f;
  constexpr float kFrom = 0.12f, kTo = 1.40f;  // rad
  osg::ref_ptr<osg::Vec3Array> lines = new osg::Vec3Array;
  const auto at = [&](float angle, float radius) {
    return osg::Vec3(radius * std::cos(angle), radius * std::sin(angle), kZ);
  };
  constexpr int kSegments = 24;
  for (int i = 0; i < kSegments; ++i) {
    lines->push_back(at(kFrom + (kTo - kFrom) * static_cast<float>(i) / kSegments, kRadius));
    lines->push_back(at(kFrom + (kTo - kFrom) * static_cast<float>(i + 1) / kSegments, kRadius));
  }
  const osg::Vec3 tip = at(kTo, kRadius);
  for (const float side : {-1.0f, 1.0f}) {
    lines->push_back(tip);
    lines->push_back(at(kTo - 0.09f, kRadius + side * 0.025f));
  }
  return flat(makeLines(lines), kAnnotation, 2.0f);
}

// The floor, a 0.1 m grid (0.5 m major lines), and the +x / +y axes that θ is measured from.
osg::ref_ptr<osg::Group> makeFloor() {
  osg::ref_ptr<osg::Group> floor = new osg::Group;
  MeshBuilder plane;
  plane.addBox(osg::Vec3(0, 0, -0.005f), osg::Vec3(kFloorHalf, kFloorHalf, 0.005f));
  floor->addChild(solid(plane, kFloor, 4.0f));
  floor->addChild(flat(makeLines(gridLines(0.1f, 0.0008f, true)), kGridMinor));
  floor->addChild(flat(makeLines(gridLines(0.5f, 0.001f, false)), kGridMajor, 1.5f));
  floor->addChild(axisLine(osg::Vec3(1, 0, 0), kAxisX));
  floor->addChild(axisLine(osg::Vec3(0, 1, 0), kAxisY));
  floor->addChild(thetaArrow());
  return floor;
}

osg::ref_ptr<osg::Geode> makeBase() {
  MeshBuilder mesh;
  mesh.addBox(osg::Vec3(0, 0, kBaseTop / 2), osg::Vec3(kBaseHalf, kBaseHalf, kBaseTop / 2));
  return solid(mesh, kConcrete, 8.0f);
}

// A square lattice mast: four corner chords, and on each face horizontals and zigzag diagonals.
void addMast(MeshBuilder& mesh) {
  const float h = kMastHalf;
  const osg::Vec3 corners[4] = {{h, h, 0}, {-h, h, 0}, {-h, -h, 0}, {h, -h, 0}};
  const osg::Vec3 bottom(0, 0, kBaseTop), top(0, 0, kMastTop);
  for (const auto& c : corners) mesh.addTube(c + bottom, c + top, kChord, false, kChordSides);
  const int panels = static_cast<int>(std::lround((kMastTop - kBaseTop) / 0.1f));
  const float step = (kMastTop - kBaseTop) / static_cast<float>(panels);
  for (int i = 0; i < panels; ++i) {
    const osg::Vec3 z0(0, 0, kBaseTop + step * static_cast<float>(i));
    const osg::Vec3 z1(0, 0, kBaseTop + step * static_cast<float>(i + 1));
    for (int f = 0; f < 4; ++f) {
      const osg::Vec3& a = corners[f];
      const osg::Vec3& b = corners[(f + 1) % 4];
      mesh.addTube(a + z1, b + z1, kLacing, false, kLacingSides);
      if (i % 2 == 0) {
        mesh.addTube(a + z0, b + z1, kLacing, false, kLacingSides);
      } else {
        mesh.addTube(b + z0, a + z1, kLacing, false, kLacingSides);
      }
    }
  }
}

osg::ref_ptr<osg::Geode> makeSlewingRing() {
  MeshBuilder mesh;
  mesh.addTube(osg::Vec3(0, 0, kMastTop), osg::Vec3(0, 0, kRail + 0.006f), 0.055f, true, 32);
  return solid(mesh, kSteel, 40.0f);
}

// --- Parts that rotate with the jib, in the jib frame (x along e_r, y along e_t, z up).

// A triangular truss: two bottom chords (the trolley's rails) and one top chord.
void addJib(MeshBuilder& mesh) {
  const osg::Vec3 left(0, kJibHalfWidth, kJibBottom), right(0, -kJibHalfWidth, kJibBottom);
  const osg::Vec3 along(1, 0, 0);
  const int panels = static_cast<int>(std::lround((kJibTip - kJibStart) / kPanel));
  const auto at = [&](float r) { return along * r; };
  mesh.addTube(left + at(kJibStart), left + at(kJibTip), kChord, false, kChordSides);
  mesh.addTube(right + at(kJibStart), right + at(kJibTip), kChord, false, kChordSides);
  const osg::Vec3 top(0, 0, kJibTop);
  const float half = kPanel / 2;
  mesh.addTube(top + at(kJibStart + half), top + at(kJibTip - half), kChord, false, kChordSides);
  for (int i = 0; i < panels; ++i) {
    const float r0 = kJibStart + kPanel * static_cast<float>(i);
    const float r1 = r0 + kPanel;
    for (const auto& side : {left, right}) {
      mesh.addTube(side + at(r0), top + at(r0 + half), kLacing, false, kLacingSides);
      mesh.addTube(top + at(r0 + half), side + at(r1), kLacing, false, kLacingSides);
    }
    mesh.addTube(left + at(r1), right + at(r1), kLacing, false, kLacingSides);
  }
  mesh.addTube(left + at(kJibStart), right + at(kJibStart), kLacing, false, kLacingSides);
}

// A flat counter-jib with cross members, carrying the counterweight.
void addCounterJib(MeshBuilder& mesh) {
  const osg::Vec3 left(0, kJibHalfWidth, kJibBottom), right(0, -kJibHalfWidth, kJibBottom);
  const osg::Vec3 along(1, 0, 0);
  mesh.addTube(left + along * kJibStart, left + along * kCounterJibEnd, kChord, false, kChordSides);
  mesh.addTube(right + along * kJibStart, right + along * kCounterJibEnd, kChord, false,
               kChordSides);
  for (float r = kJibStart - kPanel; r > kCounterJibEnd; r -= kPanel) {
    mesh.addTube(left + along * r, right + along * r, kLacing, false, kLacingSides);
  }
  mesh.addTube(left + along * kCounterJibEnd, right + along * kCounterJibEnd, kLacing, false,
               kLacingSides);
}

// The tower head: a four-legged pyramid above the slewing ring, the pendants' anchor.
void addTowerHead(MeshBuilder& mesh) {
  const osg::Vec3 apex(0, 0, kApex);
  const float h = kJibHalfWidth;
  for (const auto& foot : {osg::Vec3(h, h, kJibBottom), osg::Vec3(-h, h, kJibBottom),
                           osg::Vec3(-h, -h, kJibBottom), osg::Vec3(h, -h, kJibBottom)}) {
    mesh.addTube(foot, apex, kChord, false, kChordSides);
  }
}

osg::ref_ptr<osg::Geode> makePendants() {
  osg::ref_ptr<osg::Vec3Array> lines = new osg::Vec3Array;
  const osg::Vec3 apex(0, 0, kApex);
  for (const auto& anchor :
       {osg::Vec3(0.45f, 0, kJibTop), osg::Vec3(kCounterJibEnd, 0.03f, kJibBottom),
        osg::Vec3(kCounterJibEnd, -0.03f, kJibBottom)}) {
    lines->push_back(apex);
    lines->push_back(anchor);
  }
  return flat(makeLines(lines), kSteel, 1.5f);
}

osg::ref_ptr<osg::Group> makeJibAssembly() {
  osg::ref_ptr<osg::Group> group = new osg::Group;
  MeshBuilder structure;
  addJib(structure);
  addCounterJib(structure);
  addTowerHead(structure);
  group->addChild(solid(structure, kStructure));
  MeshBuilder counterweight;
  counterweight.addBox(osg::Vec3(kCounterJibEnd + 0.045f, 0, kRail - 0.005f),
                       osg::Vec3(0.035f, 0.05f, 0.045f));
  group->addChild(solid(counterweight, kConcrete, 8.0f));
  MeshBuilder cab;  // the operator's cab beside the slewing ring
  cab.addBox(osg::Vec3(0.02f, 0.07f, kRail - 0.01f), osg::Vec3(0.025f, 0.025f, 0.028f));
  group->addChild(solid(cab, kCab, 60.0f));
  group->addChild(makePendants());
  return group;
}

// The trolley straddles the bottom chords; its hook block's underside is the cable's pivot.
osg::ref_ptr<osg::Geode> makeTrolley() {
  MeshBuilder mesh;
  mesh.addBox(osg::Vec3(0, 0, kJibBottom + 0.006f), osg::Vec3(0.028f, 0.042f, 0.011f));
  mesh.addBox(osg::Vec3(0, 0, kRail + 0.002f), osg::Vec3(0.012f, 0.012f, 0.006f));
  return solid(mesh, kSteel, 40.0f);
}

// --- Pendulum parts.

// A unit-length cable from the origin down to z = −1; its transform scales it to L.
osg::ref_ptr<osg::Geode> makeCable() {
  MeshBuilder mesh;
  mesh.addTube(osg::Vec3(0, 0, 0), osg::Vec3(0, 0, -1), kCableRadius, false, 8);
  return solid(mesh, kCable, 8.0f);
}

// A cylindrical weight centred on the cable's end, with a hook ring above it.
osg::ref_ptr<osg::Geode> makePayload() {
  MeshBuilder mesh;
  mesh.addTube(osg::Vec3(0, 0, kPayloadTop), osg::Vec3(0, 0, kPayloadBottom), kPayloadRadius, true,
               32);
  mesh.addTube(osg::Vec3(0, 0, kPayloadTop), osg::Vec3(0, 0, kHookTop), 0.006f, true, 12);
  return solid(mesh, kPayload, 60.0f);
}

osg::ref_ptr<osg::Geode> makeShadow() {
  MeshBuilder mesh;
  mesh.addRing(osg::Vec3(0, 0, 0), 0.0f, kShadowRadius, 32);
  return flat(mesh, osg::Vec4(0.0f, 0.0f, 0.0f, 0.16f));
}

// On the floor under the target: a cross, a ring, and a dashed plumb line up to the rail.
osg::ref_ptr<osg::Group> makeTargetFloorMark() {
  osg::ref_ptr<osg::Group> group = new osg::Group;
  osg::ref_ptr<osg::Vec3Array> cross = new osg::Vec3Array;
  const float z = 0.0025f, arm = 0.07f;
  for (const auto& d : {osg::Vec3(arm, 0, 0), osg::Vec3(0, arm, 0)}) {
    cross->push_back(osg::Vec3(0, 0, z) - d);
    cross->push_back(osg::Vec3(0, 0, z) + d);
  }
  group->addChild(flat(makeLines(cross), kTarget, 2.0f));
  MeshBuilder ring;
  ring.addRing(osg::Vec3(0, 0, z), 0.038f, 0.048f);
  group->addChild(flat(ring, withAlpha(kTarget, 0.7f)));
  osg::ref_ptr<osg::Vec3Array> dashes = new osg::Vec3Array;
  for (float h = 0.0f; h < kRail; h += 0.05f) {
    dashes->push_back(osg::Vec3(0, 0, h));
    dashes->push_back(osg::Vec3(0, 0, std::min(h + 0.025f, kRail)));
  }
  group->addChild(flat(makeLines(dashes), withAlpha(kTarget, 0.6f), 1.5f));
  return group;
}

// Around the payload's resting position: a translucent ring the payload should come to rest in.
osg::ref_ptr<osg::Geode> makeTargetRing() {
  MeshBuilder ring;
  ring.addRing(osg::Vec3(0, 0, 0), 0.036f, 0.056f);
  return flat(ring, withAlpha(kTarget, 0.45f));
}

osg::ref_ptr<osg::Geometry> makeTrailGeometry() {
  osg::ref_ptr<osg::Geometry> trail = new osg::Geometry;
  // Rewritten every frame: vertex buffers, not display lists; DYNAMIC keeps OSG from treating
  // the arrays as immutable.
  trail->setDataVariance(osg::Object::DYNAMIC);
  trail->setUseDisplayList(false);
  trail->setUseVertexBufferObjects(true);
  trail->setVertexArray(new osg::Vec3Array);
  trail->setColorArray(new osg::Vec4Array, osg::Array::BIND_PER_VERTEX);
  trail->addPrimitiveSet(new osg::DrawArrays(GL_LINE_STRIP, 0, 0));
  return trail;
}

// A translucent colour over every part below it (its material and blending overridden),
// drawn depth-sorted in render bin `bin`.
osg::ref_ptr<osg::StateSet> makeOverrideLook(const osg::Vec4& colour, int bin) {
  osg::ref_ptr<osg::StateSet> state = new osg::StateSet;
  osg::ref_ptr<osg::Material> material = new osg::Material;
  material->setAmbient(osg::Material::FRONT_AND_BACK, colour);
  material->setDiffuse(osg::Material::FRONT_AND_BACK, colour);
  material->setSpecular(osg::Material::FRONT_AND_BACK, osg::Vec4(0, 0, 0, 1));
  const auto override_on = osg::StateAttribute::ON | osg::StateAttribute::OVERRIDE;
  state->setAttributeAndModes(material, override_on);
  state->setAttributeAndModes(new osg::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA),
                              override_on);
  state->setRenderBinDetails(bin, "DepthSortedBin", osg::StateSet::OVERRIDE_RENDERBIN_DETAILS);
  return state;
}

// The grey translucent look of a stale crane: it overrides the parts' own materials.
osg::ref_ptr<osg::StateSet> makeStaleState() {
  return makeOverrideLook(kStale, 10);
}

/// The ghost crane's look: translucent orange (the plots' ghost colour) over every part,
/// drawn after the opaque crane and without depth writes, so neither hides the other.
osg::ref_ptr<osg::StateSet> makeGhostState() {
  osg::ref_ptr<osg::StateSet> state = makeOverrideLook(osg::Vec4(1.0f, 0.5f, 0.05f, 0.35f), 20);
  state->setAttributeAndModes(new osg::Depth(osg::Depth::LESS, 0.0, 1.0, false),
                              osg::StateAttribute::ON | osg::StateAttribute::OVERRIDE);
  return state;
}

osg::BoundingBox boundsOf(osg::Node* node) {
  osg::ComputeBoundsVisitor visitor;
  visitor.setTraversalMask(~kLabelMask);
  node->accept(visitor);
  return visitor.getBoundingBox();
}

void addCorners(const osg::BoundingBox& box, std::vector<Eigen::Vector3d>* points) {
  if (!box.valid()) return;
  for (unsigned int i = 0; i < 8; ++i) {
    const osg::Vec3 c = box.corner(i);
    points->emplace_back(c.x(), c.y(), c.z());
  }
}

}  // namespace

CraneScene::CraneScene(double cable_length_m) : root_(new osg::Group), crane_(new osg::Group) {
  addLights(root_);
  addStaticParts();
  root_->addChild(crane_);
  addMovingParts();
  addTarget();
  addTrail();
  addLabels();
  addBanner();
  addGhost();
  stale_state_ = makeStaleState();
  measureRigidParts();
  setPose(cranePose(Vec4::Zero(), cable_length_m));
}

osg::Vec3d CraneScene::homeViewDirection() {
  // From the −y side, a little towards +x and ~30° up: θ = 0 points to the right, and the jib
  // stays readable (not end-on) over most of its rotation.
  return -osg::Vec3d(0.3, -1.0, 0.65);
}

osg::Vec3d CraneScene::homeUp() {
  return osg::Vec3d(0, 0, 1);
}

osg::Vec3d CraneScene::homePivot() {
  return osg::Vec3d(0.0, 0.0, 0.6);
}

osg::Vec4 CraneScene::background() {
  return kBackground;
}

void CraneScene::addStaticParts() {
  root_->addChild(makeFloor());
  structure_ = new osg::Group;
  structure_->addChild(makeBase());
  MeshBuilder mast;
  addMast(mast);
  structure_->addChild(solid(mast, kStructure));
  structure_->addChild(makeSlewingRing());
  crane_->addChild(structure_);
}

void CraneScene::addMovingParts() {
  slewing_ = new osg::MatrixTransform;
  jib_ = makeJibAssembly();
  slewing_->addChild(jib_);
  trolley_ = new osg::MatrixTransform;
  trolley_->addChild(makeTrolley());
  slewing_->addChild(trolley_);
  crane_->addChild(slewing_);
  // The pendulum is placed in world coordinates (from CranePose), not under the trolley, so that
  // its transform is exactly the geometry of docs/model.md.
  cable_ = new osg::MatrixTransform;
  cable_->addChild(makeCable());
  payload_ = new osg::MatrixTransform;
  payload_->addChild(makePayload());
  shadow_ = new osg::MatrixTransform;
  shadow_->addChild(makeShadow());
  for (osg::Node* node : {cable_.get(), payload_.get(), shadow_.get()}) crane_->addChild(node);
}

void CraneScene::addGhost() {
  ghost_ = new osg::Group;
  ghost_->setStateSet(makeGhostState());
  ghost_slewing_ = new osg::MatrixTransform;
  ghost_trolley_ = new osg::MatrixTransform;
  ghost_cable_ = new osg::MatrixTransform;
  ghost_payload_ = new osg::MatrixTransform;
  // The same geometry nodes as the crane's, under transforms of the ghost's pose.
  ghost_slewing_->addChild(jib_);
  ghost_trolley_->addChild(trolley_->getChild(0));
  ghost_slewing_->addChild(ghost_trolley_);
  ghost_cable_->addChild(cable_->getChild(0));
  ghost_payload_->addChild(payload_->getChild(0));
  for (osg::Node* node : {ghost_slewing_.get(), ghost_cable_.get(), ghost_payload_.get()})
    ghost_->addChild(node);
  ghost_->setNodeMask(0u);
  root_->addChild(ghost_);
}

void CraneScene::setGhostPose(const CranePose& pose) {
  place({ghost_slewing_.get(), ghost_trolley_.get(), ghost_cable_.get(), ghost_payload_.get()},
        pose, payload_size_);
  ghost_->setNodeMask(~0u);
}

void CraneScene::hideGhost() {
  ghost_->setNodeMask(0u);
}

bool CraneScene::ghostShown() const {
  return ghost_->getNodeMask() != 0u;
}

osg::BoundingBox CraneScene::ghostPayloadBounds() const {
  return ghostShown() ? boundsOf(ghost_payload_) : osg::BoundingBox();
}

void CraneScene::addTarget() {
  target_floor_ = new osg::MatrixTransform;
  target_floor_->addChild(makeTargetFloorMark());
  target_ring_ = new osg::MatrixTransform;
  target_ring_->addChild(makeTargetRing());
  root_->addChild(target_floor_);
  root_->addChild(target_ring_);
  hideTarget();
}

void CraneScene::addTrail() {
  trail_ = makeTrailGeometry();
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  geode->addDrawable(trail_);
  osg::StateSet* state = geode->getOrCreateStateSet();
  makeUnlit(state);
  makeTranslucent(state);
  state->setAttributeAndModes(new osg::LineWidth(2.0f));
  root_->addChild(geode);
}

// What the coordinates mean: the floor axes θ is measured from, the sense of θ, and the
// trolley's x along the jib (it turns with the jib).
void CraneScene::addLabels() {
  TextStyle x_style, y_style, plain;
  x_style.text = kAxisX * 0.8f;
  x_style.text.a() = 1.0f;
  y_style.text = kAxisY * 0.8f;
  y_style.text.a() = 1.0f;
  osg::ref_ptr<osg::Group> labels = new osg::Group;
  labels->addChild(
      makeSceneLabel(QStringLiteral("+x   θ = 0°"), osg::Vec3(0.62f, 0, 0.01f), x_style));
  // Left of the +y axis's end: from the default camera that axis runs up the screen behind the
  // mast, and a label on its end would sit on the mast.
  labels->addChild(makeSceneLabel(QStringLiteral("+y"), osg::Vec3(-0.15f, 0.52f, 0.01f), y_style));
  labels->addChild(makeSceneLabel(QStringLiteral("+θ"), osg::Vec3(0.25f, 0.25f, 0.01f), plain));
  labels->setNodeMask(kLabelMask);
  root_->addChild(labels);
  osg::ref_ptr<osg::Node> trolley_x =
      makeSceneLabel(QStringLiteral("trolley x"), osg::Vec3(kJibTip - 0.12f, 0, kJibTop + 0.05f));
  trolley_x->setNodeMask(kLabelMask);
  slewing_->addChild(trolley_x);
}

// A screen-space banner over the view, shown while stale.
void CraneScene::addBanner() {
  banner_camera_ = new osg::Camera;
  banner_camera_->setReferenceFrame(osg::Transform::ABSOLUTE_RF);
  banner_camera_->setRenderOrder(osg::Camera::POST_RENDER);
  banner_camera_->setClearMask(GL_DEPTH_BUFFER_BIT);
  banner_camera_->setAllowEventFocus(false);
  banner_camera_->setViewMatrix(osg::Matrixd::identity());
  TextStyle style;
  style.text = osg::Vec4(1, 1, 1, 1);
  style.background = osg::Vec4(0.62f, 0.08f, 0.06f, 0.88f);
  style.pixel_size = 17;
  style.bold = true;
  banner_ = new osg::MatrixTransform;
  const osg::ref_ptr<osg::Geode> banner_text = makeScreenText(
      QStringLiteral("NO SIGNAL — the last measured pose, not the crane now"), style);
  banner_width_px_ = banner_text->getBoundingBox().xMax() - banner_text->getBoundingBox().xMin();
  banner_->addChild(banner_text);
  banner_camera_->addChild(banner_);
  banner_camera_->setNodeMask(0u);
  root_->addChild(banner_camera_);
  setViewportSize(800, 600);
}

void CraneScene::measureRigidParts() {
  structure_box_ = boundsOf(structure_);
  jib_box_ = boundsOf(jib_);
  // The trolley anywhere from the tower to the jib's tip.
  for (const double x : {0.0, static_cast<double>(kJibTip)}) {
    trolley_->setMatrix(osg::Matrixd::translate(x, 0.0, 0.0));
    jib_box_.expandBy(boundsOf(trolley_));
  }
}

std::vector<Eigen::Vector3d> CraneScene::framingPoints(double cable_length_m) const {
  // The hook hanging straight at its lowest, anywhere under the jib, at the drawn size.
  osg::BoundingBox local = jib_box_;
  const double r = std::max(kPayloadRadius, kShadowRadius) * payload_size_;
  const double bottom = kRail - cable_length_m + kPayloadBottom * payload_size_;
  local.expandBy(
      osg::Vec3(static_cast<float>(-r), static_cast<float>(-r), static_cast<float>(bottom)));
  local.expandBy(osg::Vec3(static_cast<float>(kJibTip + r), static_cast<float>(r), kRail));
  std::vector<Eigen::Vector3d> points;
  for (int degrees = 0; degrees < 360; degrees += 5) {
    const osg::Matrixd turn = osg::Matrixd::rotate(units::radians(degrees), osg::Vec3d(0, 0, 1));
    osg::BoundingBox box = structure_box_;
    for (unsigned int i = 0; i < 8; ++i) box.expandBy(local.corner(i) * turn);
    addCorners(box, &points);
  }
  addCorners(targetBounds(), &points);
  return points;
}

osg::BoundingBox CraneScene::craneBounds() const {
  return boundsOf(crane_);
}

osg::BoundingBox CraneScene::targetBounds() const {
  osg::BoundingBox box = boundsOf(target_floor_);
  box.expandBy(boundsOf(target_ring_));
  return box;
}

osg::BoundingBox CraneScene::cableBounds() const {
  return boundsOf(cable_);
}

osg::BoundingBox CraneScene::payloadBounds() const {
  return boundsOf(payload_);
}

void CraneScene::setPose(const CranePose& pose) {
  pose_ = pose;
  place({slewing_.get(), trolley_.get(), cable_.get(), payload_.get()}, pose, payload_size_);
  shadow_->setMatrix(osg::Matrixd::scale(payload_size_, payload_size_, 1.0) *
                     osg::Matrixd::translate(pose.payload.x(), pose.payload.y(), 0.0015));
}

void CraneScene::setPayloadSize(double linear_scale) {
  payload_size_ = linear_scale;
  setPose(pose_);
}

void CraneScene::setTarget(const Eigen::Vector3d& resting_payload) {
  const osg::Vec3d p = toOsg(resting_payload);
  target_floor_->setMatrix(osg::Matrixd::translate(p.x(), p.y(), 0.0));
  target_ring_->setMatrix(osg::Matrixd::translate(p));
  target_floor_->setNodeMask(~0u);
  target_ring_->setNodeMask(~0u);
}

void CraneScene::hideTarget() {
  target_floor_->setNodeMask(0u);
  target_ring_->setNodeMask(0u);
}

void CraneScene::setStale(bool stale) {
  stale_ = stale;
  crane_->setStateSet(stale ? stale_state_.get() : nullptr);
  banner_camera_->setNodeMask(stale ? ~0u : 0u);
}

void CraneScene::setViewportSize(int width_px, int height_px) {
  banner_camera_->setProjectionMatrixAsOrtho2D(0, std::max(1, width_px), 0, std::max(1, height_px));
  // Centred, near the top edge, and shrunk to fit a narrow view (a laptop screen).
  const double fit = banner_width_px_ > 0 ? (width_px - 16.0) / banner_width_px_ : 1.0;
  const double scale = std::clamp(fit, 0.3, 1.0);
  banner_->setMatrix(osg::Matrixd::scale(scale, scale, 1.0) *
                     osg::Matrixd::translate(width_px / 2.0, height_px - 28.0, 0.0));
}

void CraneScene::setTrail(const PayloadTrail& trail) {
  auto* vertices = static_cast<osg::Vec3Array*>(trail_->getVertexArray());
  auto* colours = static_cast<osg::Vec4Array*>(trail_->getColorArray());
  vertices->clear();
  colours->clear();
  const osg::Vec4 colour = stale_ ? kStale : kPayload;
  for (const auto& sample : trail.samples()) {
    vertices->push_back(osg::Vec3(toOsg(sample.position)));
    // Fade quadratically: the last second or so stays clearly visible.
    const float fresh = static_cast<float>(1.0 - trail.ageFraction(sample));
    colours->push_back(withAlpha(colour, 0.9f * fresh * fresh));
  }
  vertices->dirty();
  colours->dirty();
  auto* strip = static_cast<osg::DrawArrays*>(trail_->getPrimitiveSet(0));
  strip->setCount(vertices->size() >= 2 ? static_cast<GLsizei>(vertices->size()) : 0);
  strip->dirty();
  trail_->dirtyBound();
}

}  // namespace cranelab::ui::view3d
