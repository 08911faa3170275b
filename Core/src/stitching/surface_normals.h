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

#include <algorithm>
#include <cmath>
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
    boxes_.reserve(triangles_.size());
    for (const detail::CgalTriangle& t : triangles_)
    {
      boxes_.push_back(Box::of(t));
    }
  }
  using Tree = CGAL::AABB_tree<detail::BaseTraits>;

  //! The tree of S's triangles (closest points).
  const Tree& tree() const { return tree_; }
  //! The point of S nearest to p: the same point as tree().closest_point(p).
  Vec3 closest_point(const Vec3& p) const
  {
    const detail::CgalPoint q = detail::to_cgal(p);
    const auto hint = tree_.best_hint(q);
    FilteredProjection f(
      hint.first, triangles_.cbegin(), tree_.traits(), boxes_, triangles_.cbegin());
    tree_.traversal(q, f);
    const detail::CgalPoint c = f.closest_point();
    return { c.x(), c.y(), c.z() };
  }
  //! The unit normal of the triangle of S nearest to p (zero for a degenerate triangle): the
  //! triangle of tree().closest_point_and_primitive(p).
  Vec3 at(const Vec3& p) const
  {
    const detail::CgalPoint q = detail::to_cgal(p);
    const auto hint = tree_.best_hint(q);
    FilteredProjection f(hint.first, hint.second, tree_.traits(), boxes_, triangles_.cbegin());
    tree_.traversal(q, f);
    const detail::CgalTriangle& t = *f.closest_primitive();
    const auto n = CGAL::cross_product(t[1] - t[0], t[2] - t[0]);
    return normalized(Vec3{ n.x(), n.y(), n.z() });
  }

private:
  //! A triangle's bounding box, grown by a rounding allowance (see FilteredProjection).
  struct Box
  {
    double lo[3], hi[3];
    static Box of(const detail::CgalTriangle& t)
    {
      Box b;
      double extent = 0, magnitude = 0;
      for (int i = 0; i < 3; ++i)
      {
        b.lo[i] = std::min({ t[0][i], t[1][i], t[2][i] });
        b.hi[i] = std::max({ t[0][i], t[1][i], t[2][i] });
        extent = std::max(extent, b.hi[i] - b.lo[i]);
        magnitude = std::max({ magnitude, std::fabs(b.lo[i]), std::fabs(b.hi[i]) });
      }
      const double grow = kBoxGrowth * extent + kBoxGrowthAbsolute * magnitude;
      for (int i = 0; i < 3; ++i)
      {
        b.lo[i] -= grow;
        b.hi[i] += grow;
      }
      return b;
    }
    double squared_distance(const detail::CgalPoint& p) const
    {
      double d2 = 0;
      for (int i = 0; i < 3; ++i)
      {
        const double g = p[i] < lo[i] ? lo[i] - p[i] : p[i] > hi[i] ? p[i] - hi[i] : 0.0;
        d2 += g * g;
      }
      return d2;
    }
  };
  // The rounding allowance of a box: CGAL's projection onto a triangle lies in the
  // triangle's box up to a few ulps of its coordinates; the allowance is orders above that.
  static constexpr double kBoxGrowth = 1e-9, kBoxGrowthAbsolute = 1e-12;
  // A primitive is skipped when its box is farther than the current closest point by more
  // than this relative margin (the rounding of the two squared distances).
  static constexpr double kSkipMargin = 1e-9;

  //! CGAL's Projection_traits (AABB_tree/internal/AABB_traversal_traits.h), the traversal
  //! of closest_point() and closest_point_and_primitive(), with one test more: a triangle
  //! whose (grown) box is farther from the query than the current closest point cannot
  //! replace it (CGAL keeps the current point unless the projection is not farther), so its
  //! projection, the costly part, is skipped. The nodes visited and every replacement are
  //! CGAL's: the same point and primitive come out (DESIGN §20.8, costs).
  class FilteredProjection
  {
  public:
    using Traits = detail::BaseTraits;
    using Point = detail::CgalPoint;
    using Id = detail::TriangleIterator;
    FilteredProjection(const Point& hint,
      Id hint_primitive,
      const Traits& traits,
      const std::vector<Box>& boxes,
      Id first)
      : closest_(hint)
      , primitive_(hint_primitive)
      , traits_(traits)
      , boxes_(boxes)
      , first_(first)
      , bound2_(-1)
    {
    }
    constexpr bool go_further() const { return true; }
    void intersection(const Point& query, const detail::Primitive& primitive)
    {
      const Box& b = boxes_[static_cast<std::size_t>(primitive.id() - first_)];
      if (b.squared_distance(query) > bound2(query) * (1.0 + kSkipMargin))
      {
        return;
      }
      const Point p = traits_.closest_point_object()(query, primitive, closest_);
      if (!traits_.equal_3_object()(p, closest_))
      {
        primitive_ = primitive.id();
        closest_ = p;
        bound2_ = -1;
      }
    }
    //! CGAL's Compare_distance (AABB_traits.h) of the node's box and the sphere through the
    //! closest point, do_intersect_sphere_box_3's sums in its order, with the sphere's
    //! squared radius computed once per closest point instead of once per node.
    bool do_intersect(const Point& query, const CGAL::AABB_node<Traits>& node)
    {
      const CGAL::Bbox_3& b = node.bbox();
      const double lo[3] = { b.xmin(), b.ymin(), b.zmin() },
                   hi[3] = { b.xmax(), b.ymax(), b.zmax() };
      double d2 = 0;
      for (int i = 0; i < 3; ++i)
      {
        const double c = query[i];
        const double g = c < lo[i] ? lo[i] - c : c > hi[i] ? c - hi[i] : 0.0;
        d2 += g * g;
      }
      return d2 <= bound2(query);
    }
    Point closest_point() const { return closest_; }
    Id closest_primitive() const { return primitive_; }

  private:
    //! The squared distance from the query to the closest point as CGAL computes it.
    double bound2(const Point& query)
    {
      if (bound2_ < 0)
      {
        bound2_ = detail::K().compute_squared_distance_3_object()(query, closest_);
      }
      return bound2_;
    }

    Point closest_;
    Id primitive_;
    const Traits& traits_;
    const std::vector<Box>& boxes_;
    Id first_;
    double bound2_; //!< squared distance to closest_ (-1: not computed yet)
  };

  std::vector<detail::CgalTriangle> triangles_;
  Tree tree_;
  std::vector<Box> boxes_;
};

} // namespace kcvt::stitch_detail

#endif
