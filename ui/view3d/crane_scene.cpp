#include "view3d/crane_scene.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <osg/BlendFunc>
#include <osg/Depth>
#include <osg/Geode>
#include <osg/Light>
#include <osg/LightModel>
#include <osg/LightSource>
#include <osg/LineWidth>
#include <osg/Material>

#include "view3d/mesh_builder.h"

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
constexpr float kJibHalfWidth = 0.03f;
constexpr float kJibBottom = kRail + 0.012f;  // the bottom chords are the trolley's rails
constexpr float kJibTop = kRail + 0.085f;
constexpr float kJibStart = -0.03f;
constexpr float kJibTip = 0.69f;
constexpr float kCounterJibEnd = -0.34f;
constexpr float kPanel = 0.06f;
constexpr float kApex = kRail + 0.30f;
constexpr float kCableRadius = 0.0022f;  // thicker than real so that it stays >1 px wide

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
  for (const auto& c : corners) mesh.addTube(c + bottom, c + top, kChord);
  const int panels = static_cast<int>(std::lround((kMastTop - kBaseTop) / 0.1f));
  const float step = (kMastTop - kBaseTop) / static_cast<float>(panels);
  for (int i = 0; i < panels; ++i) {
    const osg::Vec3 z0(0, 0, kBaseTop + step * static_cast<float>(i));
    const osg::Vec3 z1(0, 0, kBaseTop + step * static_cast<float>(i + 1));
    for (int f = 0; f < 4; ++f) {
      const osg::Vec3& a = corners[f];
      const osg::Vec3& b = corners[(f + 1) % 4];
      mesh.addTube(a + z1, b + z1, kLacing);
      if (i % 2 == 0) {
        mesh.addTube(a + z0, b + z1, kLacing);
      } else {
        mesh.addTube(b + z0, a + z1, kLacing);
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
  mesh.addTube(left + at(kJibStart), left + at(kJibTip), kChord);
  mesh.addTube(right + at(kJibStart), right + at(kJibTip), kChord);
  const osg::Vec3 top(0, 0, kJibTop);
  const float half = kPanel / 2;
  mesh.addTube(top + at(kJibStart + half), top + at(kJibTip - half), kChord);
  for (int i = 0; i < panels; ++i) {
    const float r0 = kJibStart + kPanel * static_cast<float>(i);
    const float r1 = r0 + kPanel;
    for (const auto& side : {left, right}) {
      mesh.addTube(side + at(r0), top + at(r0 + half), kLacing);
      mesh.addTube(top + at(r0 + half), side + at(r1), kLacing);
    }
    mesh.addTube(left + at(r1), right + at(r1), kLacing);
  }
  mesh.addTube(left + at(kJibStart), right + at(kJibStart), kLacing);
}

// A flat counter-jib with cross members, carrying the counterweight.
void addCounterJib(MeshBuilder& mesh) {
  const osg::Vec3 left(0, kJibHalfWidth, kJibBottom), right(0, -kJibHalfWidth, kJibBottom);
  const osg::Vec3 along(1, 0, 0);
  mesh.addTube(left + along * kJibStart, left + along * kCounterJibEnd, kChord);
  mesh.addTube(right + along * kJibStart, right + along * kCounterJibEnd, kChord);
  for (float r = kJibStart - kPanel; r > kCounterJibEnd; r -= kPanel) {
    mesh.addTube(left + along * r, right + along * r, kLacing);
  }
  mesh.addTube(left + along * kCounterJibEnd, right + along * kCounterJibEnd, kLacing);
}

// The tower head: a four-legged pyramid above the slewing ring, the pendants' anchor.
void addTowerHead(MeshBuilder& mesh) {
  const osg::Vec3 apex(0, 0, kApex);
  const float h = kJibHalfWidth;
  for (const auto& foot : {osg::Vec3(h, h, kJibBottom), osg::Vec3(-h, h, kJibBottom),
                           osg::Vec3(-h, -h, kJibBottom), osg::Vec3(h, -h, kJibBottom)}) {
    mesh.addTube(foot, apex, kChord);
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
  mesh.addTube(osg::Vec3(0, 0, 0.022f), osg::Vec3(0, 0, -0.028f), 0.026f, true, 32);
  mesh.addTube(osg::Vec3(0, 0, 0.022f), osg::Vec3(0, 0, 0.032f), 0.006f, true, 12);
  return solid(mesh, kPayload, 60.0f);
}

osg::ref_ptr<osg::Geode> makeShadow() {
  MeshBuilder mesh;
  mesh.addRing(osg::Vec3(0, 0, 0), 0.0f, 0.032f, 32);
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

}  // namespace

CraneScene::CraneScene() : root_(new osg::Group) {
  addLights(root_);
  addStaticParts();
  addMovingParts();
  addTarget();
  addTrail();
  setPose(cranePose(Vec4::Zero(), 0.5));
}

CameraHome CraneScene::home() {
  // From the −y side, a little towards +x and ~30° up: θ = 0 points to the right, and the jib
  // stays readable (not end-on) over most of its rotation.
  const osg::Vec3d center(0.05, 0.12, 0.62);
  osg::Vec3d towards_eye(0.3, -1.0, 0.65);
  towards_eye.normalize();
  return {center + towards_eye * 3.1, center, osg::Vec3d(0, 0, 1)};
}

osg::Vec4 CraneScene::background() {
  return kBackground;
}

void CraneScene::addStaticParts() {
  root_->addChild(makeFloor());
  root_->addChild(makeBase());
  MeshBuilder mast;
  addMast(mast);
  root_->addChild(solid(mast, kStructure));
  root_->addChild(makeSlewingRing());
}

void CraneScene::addMovingParts() {
  slewing_ = new osg::MatrixTransform;
  slewing_->addChild(makeJibAssembly());
  trolley_ = new osg::MatrixTransform;
  trolley_->addChild(makeTrolley());
  slewing_->addChild(trolley_);
  root_->addChild(slewing_);
  // The pendulum is placed in world coordinates (from CranePose), not under the trolley, so that
  // its transform is exactly the geometry of docs/model.md.
  cable_ = new osg::MatrixTransform;
  cable_->addChild(makeCable());
  payload_ = new osg::MatrixTransform;
  payload_->addChild(makePayload());
  shadow_ = new osg::MatrixTransform;
  shadow_->addChild(makeShadow());
  for (osg::Node* node : {cable_.get(), payload_.get(), shadow_.get()}) root_->addChild(node);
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

void CraneScene::setPose(const CranePose& pose) {
  slewing_->setMatrix(toOsg(pose.jib_rotation, Eigen::Vector3d::Zero()));
  const double x = pose.jib_rotation.col(0).dot(pose.trolley);
  trolley_->setMatrix(osg::Matrixd::translate(x, 0.0, 0.0));
  const double length = (pose.payload - pose.trolley).norm();
  cable_->setMatrix(osg::Matrixd::scale(1.0, 1.0, length) *
                    toOsg(pose.payload_rotation, pose.trolley));
  payload_->setMatrix(toOsg(pose.payload_rotation, pose.payload));
  shadow_->setMatrix(osg::Matrixd::translate(pose.payload.x(), pose.payload.y(), 0.0015));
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

void CraneScene::setTrail(const PayloadTrail& trail) {
  auto* vertices = static_cast<osg::Vec3Array*>(trail_->getVertexArray());
  auto* colours = static_cast<osg::Vec4Array*>(trail_->getColorArray());
  vertices->clear();
  colours->clear();
  for (const auto& sample : trail.samples()) {
    vertices->push_back(osg::Vec3(toOsg(sample.position)));
    // Fade quadratically: the last second or so stays clearly visible.
    const float fresh = static_cast<float>(1.0 - trail.ageFraction(sample));
    colours->push_back(withAlpha(kPayload, 0.9f * fresh * fresh));
  }
  vertices->dirty();
  colours->dirty();
  auto* strip = static_cast<osg::DrawArrays*>(trail_->getPrimitiveSet(0));
  strip->setCount(vertices->size() >= 2 ? static_cast<GLsizei>(vertices->size()) : 0);
  strip->dirty();
  trail_->dirtyBound();
}

}  // namespace cranelab::ui::view3d
