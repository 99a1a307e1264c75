#pragma once
// Accumulates solid primitives (tubes, boxes, discs) into one triangle mesh, so that a lattice of
// dozens of members is a single draw call rather than one osg::ShapeDrawable per member
// (llvmpipe pays per draw call on the CPU the control loop shares).
#include <osg/Geometry>
#include <osg/Vec3>
#include <osg/ref_ptr>

namespace cranelab::ui::view3d {

class MeshBuilder {
 public:
  MeshBuilder();

  /// A round tube from a to b; closed ends are only worth it where they can be seen.
  void addTube(const osg::Vec3& a, const osg::Vec3& b, float radius, bool capped = false,
               int segments = 10);
  /// An axis-aligned box.
  void addBox(const osg::Vec3& center, const osg::Vec3& half_extents);
  /// A horizontal ring (annulus) facing up; inner radius 0 gives a disc.
  void addRing(const osg::Vec3& center, float inner_radius, float outer_radius, int segments = 48);

  bool empty() const { return vertices_->empty(); }
  /// A static geometry with per-vertex normals (no colours: the material gives the colour).
  osg::ref_ptr<osg::Geometry> build() const;

 private:
  void addTriangle(const osg::Vec3& a, const osg::Vec3& b, const osg::Vec3& c, const osg::Vec3& na,
                   const osg::Vec3& nb, const osg::Vec3& nc);
  void addQuad(const osg::Vec3& a, const osg::Vec3& b, const osg::Vec3& c, const osg::Vec3& d,
               const osg::Vec3& normal);
  void addCap(const osg::Vec3& center, const osg::Vec3& u, const osg::Vec3& v,
              const osg::Vec3& normal, float radius, int segments);

  osg::ref_ptr<osg::Vec3Array> vertices_;
  osg::ref_ptr<osg::Vec3Array> normals_;
};

/// Line segments (GL_LINES) as a geometry, for grids, dashes and pendant cables.
osg::ref_ptr<osg::Geometry> makeLines(const osg::ref_ptr<osg::Vec3Array>& endpoints);

}  // namespace cranelab::ui::view3d
