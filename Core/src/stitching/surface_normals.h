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
#include <cstdint>
#include <cstring>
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
    const detail::CgalPoint& c = lookup(p).point;
    return { c.x(), c.y(), c.z() };
  }
  //! The unit normal of the triangle of S nearest to p (zero for a degenerate triangle): the
  //! triangle of tree().closest_point_and_primitive(p).
  Vec3 at(const Vec3& p) const
  {
    const detail::CgalTriangle& t = triangles_[lookup(p).triangle];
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

  //! One answer of the traversal: the closest point and its triangle (an index into
  //! triangles_), for the query whose coordinates' bit patterns are key.
  struct Answer
  {
    std::uint64_t key[3];
    detail::CgalPoint point;
    std::uint32_t triangle = kEmpty;
  };
  static constexpr std::uint32_t kEmpty = ~std::uint32_t{ 0 };
  // Answers kept (a power of two, 4 MB): the clean-up asks again for about one in five of
  // its points (the centroid of a triangle no move changed, checked again by the next
  // round's flips; a relaxation target refused before), mostly many queries later; 2^18
  // slots hit little more and cost as much in cache misses (DESIGN §20.9).
  static constexpr std::size_t kCacheSize = std::size_t{ 1 } << 16;

  //! The answer of closest_point_and_primitive(p) (the point is closest_point(p)'s too: the
  //! traversal's point does not depend on the primitive it starts with). A query asked
  //! before (the same bits, not merely equal coordinates: -0.0 is not 0.0 here) gets the
  //! stored answer, which is the answer of the same traversal: identical by construction.
  //! A direct-mapped cache: a new query replaces the one in its slot (DESIGN §20.9).
  const Answer& lookup(const Vec3& p) const
  {
    std::uint64_t key[3];
    std::memcpy(&key[0], &p.x, sizeof(double));
    std::memcpy(&key[1], &p.y, sizeof(double));
    std::memcpy(&key[2], &p.z, sizeof(double));
    std::uint64_t h = key[0] * 0x9E3779B97F4A7C15ull;
    h = (h ^ (h >> 29) ^ key[1]) * 0xBF58476D1CE4E5B9ull;
    h = (h ^ (h >> 32) ^ key[2]) * 0x94D049BB133111EBull;
    Answer& a = cache_[(h ^ (h >> 31)) & (kCacheSize - 1)];
    if (a.triangle != kEmpty && a.key[0] == key[0] && a.key[1] == key[1] && a.key[2] == key[2])
    {
      return a;
    }
    const detail::CgalPoint q = detail::to_cgal(p);
    const auto hint = tree_.best_hint(q);
    FilteredProjection f(hint.first, hint.second, tree_.traits(), boxes_, triangles_.cbegin());
    tree_.traversal(q, f);
    std::copy(key, key + 3, a.key);
    a.point = f.closest_point();
    a.triangle = static_cast<std::uint32_t>(f.closest_primitive() - triangles_.cbegin());
    return a;
  }

  std::vector<detail::CgalTriangle> triangles_;
  Tree tree_;
  std::vector<Box> boxes_;
  //! Not thread-safe: one SurfaceNormals per thread (the clean-up is serial).
  mutable std::vector<Answer> cache_ = std::vector<Answer>(kCacheSize);
};

} // namespace kcvt::stitch_detail

#endif
