// Private to Core/src/stitching: S's AABB tree (CGAL, over its triangles, CGAL's own distance
// functors) with the unit normal of S at the point of S nearest to a query point, the
// reference the clean-up of the dual's triangles compares an edge flip with (DESIGN §20.8).
// A pair of triangles folded onto each other has no meaningful mean normal of its own, S's
// normal tells which way is out. The clean-up's relaxation and splits take their closest
// points from the same tree, built once.
#ifndef KCVT_SURFACE_NORMALS_H
#define KCVT_SURFACE_NORMALS_H

#include "mesh/triangle_distance_tree.h"

#include "kcvt/mesh.h"

#include <vector>

namespace kcvt::stitch_detail
{

class SurfaceNormals
{
public:
  explicit SurfaceNormals(const TriangleMesh& surface)
    : triangles_(detail::cgal_triangles(surface))
    , tree_(triangles_.cbegin(), triangles_.cend())
  {
    tree_.accelerate_distance_queries();
  }
  using Tree = CGAL::AABB_tree<detail::BaseTraits>;

  //! The tree of S's triangles (closest points).
  const Tree& tree() const { return tree_; }
  //! The point of S nearest to p.
  Vec3 closest_point(const Vec3& p) const
  {
    const auto q = tree_.closest_point(detail::to_cgal(p));
    return { q.x(), q.y(), q.z() };
  }
  //! The unit normal of the triangle of S nearest to p (zero for a degenerate triangle).
  Vec3 at(const Vec3& p) const
  {
    const auto hit = tree_.closest_point_and_primitive(detail::to_cgal(p));
    const detail::CgalTriangle& t = *hit.second;
    const auto n = CGAL::cross_product(t[1] - t[0], t[2] - t[0]);
    return normalized(Vec3{ n.x(), n.y(), n.z() });
  }

private:
  std::vector<detail::CgalTriangle> triangles_;
  Tree tree_;
};

} // namespace kcvt::stitch_detail

#endif
