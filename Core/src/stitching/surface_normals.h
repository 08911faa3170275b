// Private to Core/src/stitching: the unit normal of S at the point of S nearest to a query
// point (CGAL AABB tree over S's triangles), the reference the clean-up of the dual's
// triangles compares an edge flip with (DESIGN §20.8). A pair of triangles folded onto each
// other has no meaningful mean normal of its own, S's normal tells which way is out.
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
  CGAL::AABB_tree<detail::BaseTraits> tree_;
};

} // namespace kcvt::stitch_detail

#endif
