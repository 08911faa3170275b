#ifndef KCVT_TRIANGLE_DISTANCE_TREE_H
#define KCVT_TRIANGLE_DISTANCE_TREE_H
// Private to Core: a CGAL AABB tree over triangles for closest-point queries, with faster
// distance functors than CGAL's generic ones (DESIGN §9.1).

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include "kcvt/mesh.h"

#include <algorithm>
#include <vector>

namespace kcvt
{
namespace detail
{

using K = CGAL::Simple_cartesian<double>;
using CgalPoint = K::Point_3;
using CgalTriangle = K::Triangle_3;
using TriangleIterator = std::vector<CgalTriangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<K, TriangleIterator>;
using BaseTraits = CGAL::AABB_traits<K, Primitive>;

inline CgalPoint to_cgal(const Vec3& p)
{
  return { p.x, p.y, p.z };
}

// The faces of m as CGAL triangles, for an AABB tree over them (the tree refers to the
// vector: keep it alive as long as the tree).
inline std::vector<CgalTriangle> cgal_triangles(const TriangleMesh& m)
{
  std::vector<CgalTriangle> tris;
  tris.reserve(m.n_faces());
  for (std::size_t f = 0; f < m.n_faces(); ++f)
  {
    tris.emplace_back(to_cgal(m.corner(f, 0)), to_cgal(m.corner(f, 1)), to_cgal(m.corner(f, 2)));
  }
  return tris;
}

inline double sq(double x)
{
  return x * x;
}

inline CgalPoint closest_on_segment(const CgalPoint& p, const CgalPoint& a, const CgalPoint& b)
{
  const K::Vector_3 ab = b - a;
  const double l2 = ab.squared_length();
  if (!(l2 > 0))
  {
    return a;
  }
  return a + ab * std::clamp(((p - a) * ab) / l2, 0.0, 1.0);
}

// Closest point of triangle t to p by Voronoi regions of its vertices, edges and interior
// (Ericson, Real-Time Collision Detection, 5.1.5). Near-degenerate triangles (sin of the
// angle at the first corner below 1e-10) are treated as their three edges.
inline CgalPoint closest_on_triangle(const CgalPoint& p, const CgalTriangle& t)
{
  const CgalPoint &a = t[0], &b = t[1], &c = t[2];
  const K::Vector_3 ab = b - a, ac = c - a, ap = p - a;
  const double nn = CGAL::cross_product(ab, ac).squared_length();
  if (!(nn > 1e-20 * ab.squared_length() * ac.squared_length()))
  {
    const CgalPoint q[3] = {
      closest_on_segment(p, a, b), closest_on_segment(p, b, c), closest_on_segment(p, c, a)
    };
    const double d[3] = { CGAL::squared_distance(p, q[0]),
      CGAL::squared_distance(p, q[1]),
      CGAL::squared_distance(p, q[2]) };
    return q[d[1] < d[0] ? (d[2] < d[1] ? 2 : 1) : (d[2] < d[0] ? 2 : 0)];
  }
  const double d1 = ab * ap, d2 = ac * ap;
  if (d1 <= 0 && d2 <= 0)
    return a;
  const K::Vector_3 bp = p - b;
  const double d3 = ab * bp, d4 = ac * bp;
  if (d3 >= 0 && d4 <= d3)
    return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0)
    return a + ab * (d1 / (d1 - d3));
  const K::Vector_3 cp = p - c;
  const double d5 = ab * cp, d6 = ac * cp;
  if (d6 >= 0 && d5 <= d6)
    return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0)
    return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double inv = 1.0 / (va + vb + vc);
  return a + ab * (vb * inv) + ac * (vc * inv);
}

// CGAL's AABB_traits with two distance functors replaced by specialised ones: the generic
// Construct_projected_point_3 (plane construction, three orientation tests) and the
// sphere/box test took 85% of the time of evaluate_remesh. The tree itself is CGAL's.
class DistanceTraits : public BaseTraits
{
public:
  class Closest_point
  {
  public:
    CgalPoint operator()(const CgalPoint& p, const Primitive& pr, const CgalPoint& bound) const
    {
      const CgalPoint q = closest_on_triangle(p, pr.datum());
      return CGAL::squared_distance(p, q) < CGAL::squared_distance(p, bound) ? q : bound;
    }
  };
  class Compare_distance
  {
  public:
    CGAL::Comparison_result operator()(const CgalPoint& p,
      const CGAL::Bbox_3& box,
      const CgalPoint& bound) const
    {
      double d2 = 0;
      for (int i = 0; i < 3; ++i)
      {
        if (p[i] < box.min(i))
          d2 += sq(box.min(i) - p[i]);
        else if (p[i] > box.max(i))
          d2 += sq(p[i] - box.max(i));
      }
      return d2 < CGAL::squared_distance(p, bound) ? CGAL::SMALLER : CGAL::LARGER;
    }
  };
  Closest_point closest_point_object() const { return {}; }
  Compare_distance compare_distance_object() const { return {}; }
};
using Tree = CGAL::AABB_tree<DistanceTraits>;

} // namespace detail
} // namespace kcvt

#endif
