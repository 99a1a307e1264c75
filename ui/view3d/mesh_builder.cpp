#include "view3d/mesh_builder.h"

#include <cmath>

namespace cranelab::ui::view3d {

namespace {

constexpr float kTwoPi = 6.28318530718f;

// Two unit vectors perpendicular to `axis` and to each other.
void perpendicularBasis(const osg::Vec3& axis, osg::Vec3& u, osg::Vec3& v) {
  const osg::Vec3 helper = std::fabs(axis.z()) < 0.9f ? osg::Vec3(0, 0, 1) : osg::Vec3(1, 0, 0);
  u = axis ^ helper;
  u.normalize();
  v = axis ^ u;
}

osg::Vec3 onCircle(const osg::Vec3& u, const osg::Vec3& v, int i, int segments) {
  const float a = kTwoPi * static_cast<float>(i) / static_cast<float>(segments);
  return u * std::cos(a) + v * std::sin(a);
}

}  // namespace

MeshBuilder::MeshBuilder() : vertices_(new osg::Vec3Array), normals_(new osg::Vec3Array) {}

void MeshBuilder::addTriangle(const osg::Vec3& a, const osg::Vec3& b, const osg::Vec3& c,
                              const osg::Vec3& na, const osg::Vec3& nb, const osg::Vec3& nc) {
  vertices_->push_back(a);
  vertices_->push_back(b);
  vertices_->push_back(c);
  normals_->push_back(na);
  normals_->push_back(nb);
  normals_->push_back(nc);
}

void MeshBuilder::addQuad(const osg::Vec3& a, const osg::Vec3& b, const osg::Vec3& c,
                          const osg::Vec3& d, const osg::Vec3& normal) {
  addTriangle(a, b, c, normal, normal, normal);
  addTriangle(a, c, d, normal, normal, normal);
}

void MeshBuilder::addCap(const osg::Vec3& center, const osg::Vec3& u, const osg::Vec3& v,
                         const osg::Vec3& normal, float radius, int segments) {
  for (int i = 0; i < segments; ++i) {
    osg::Vec3 p0 = center + onCircle(u, v, i, segments) * radius;
    osg::Vec3 p1 = center + onCircle(u, v, i + 1, segments) * radius;
    // Keep the winding counter-clockwise seen from the side the normal points to.
    if (((p0 - center) ^ (p1 - center)) * normal < 0.0f) std::swap(p0, p1);
    addTriangle(center, p0, p1, normal, normal, normal);
  }
}

void MeshBuilder::addTube(const osg::Vec3& a, const osg::Vec3& b, float radius, bool capped,
                          int segments) {
  osg::Vec3 axis = b - a;
  if (axis.length2() <= 0.0f) return;
  axis.normalize();
  osg::Vec3 u, v;
  perpendicularBasis(axis, u, v);
  for (int i = 0; i < segments; ++i) {
    const osg::Vec3 n0 = onCircle(u, v, i, segments);
    const osg::Vec3 n1 = onCircle(u, v, i + 1, segments);
    addTriangle(a + n0 * radius, a + n1 * radius, b + n1 * radius, n0, n1, n1);
    addTriangle(a + n0 * radius, b + n1 * radius, b + n0 * radius, n0, n1, n0);
  }
  if (capped) {
    addCap(a, u, v, -axis, radius, segments);
    addCap(b, u, v, axis, radius, segments);
  }
}

void MeshBuilder::addBox(const osg::Vec3& c, const osg::Vec3& h) {
  const float x0 = c.x() - h.x(), x1 = c.x() + h.x();
  const float y0 = c.y() - h.y(), y1 = c.y() + h.y();
  const float z0 = c.z() - h.z(), z1 = c.z() + h.z();
  using V = osg::Vec3;
  addQuad(V(x1, y0, z0), V(x1, y1, z0), V(x1, y1, z1), V(x1, y0, z1), V(1, 0, 0));
  addQuad(V(x0, y1, z0), V(x0, y0, z0), V(x0, y0, z1), V(x0, y1, z1), V(-1, 0, 0));
  addQuad(V(x1, y1, z0), V(x0, y1, z0), V(x0, y1, z1), V(x1, y1, z1), V(0, 1, 0));
  addQuad(V(x0, y0, z0), V(x1, y0, z0), V(x1, y0, z1), V(x0, y0, z1), V(0, -1, 0));
  addQuad(V(x0, y0, z1), V(x1, y0, z1), V(x1, y1, z1), V(x0, y1, z1), V(0, 0, 1));
  addQuad(V(x0, y1, z0), V(x1, y1, z0), V(x1, y0, z0), V(x0, y0, z0), V(0, 0, -1));
}

void MeshBuilder::addRing(const osg::Vec3& center, float inner_radius, float outer_radius,
                          int segments) {
  const osg::Vec3 up(0, 0, 1), u(1, 0, 0), v(0, 1, 0);
  for (int i = 0; i < segments; ++i) {
    const osg::Vec3 d0 = onCircle(u, v, i, segments);
    const osg::Vec3 d1 = onCircle(u, v, i + 1, segments);
    addQuad(center + d0 * inner_radius, center + d0 * outer_radius, center + d1 * outer_radius,
            center + d1 * inner_radius, up);
  }
}

osg::ref_ptr<osg::Geometry> MeshBuilder::build() const {
  osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
  geometry->setVertexArray(new osg::Vec3Array(*vertices_));
  geometry->setNormalArray(new osg::Vec3Array(*normals_), osg::Array::BIND_PER_VERTEX);
  geometry->addPrimitiveSet(
      new osg::DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices_->size())));
  return geometry;
}

osg::ref_ptr<osg::Geometry> makeLines(const osg::ref_ptr<osg::Vec3Array>& endpoints) {
  osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
  geometry->setVertexArray(endpoints.get());
  geometry->addPrimitiveSet(
      new osg::DrawArrays(GL_LINES, 0, static_cast<GLsizei>(endpoints->size())));
  return geometry;
}

}  // namespace cranelab::ui::view3d
