#ifndef KCVT_SRC_SEGMENTATION_DETAIL_H
#define KCVT_SRC_SEGMENTATION_DETAIL_H
// Private helpers of the segmentation files: closed-form squared distances and edge ids.

#include "kcvt/mesh.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace kcvt
{
namespace detail
{

// Squared distance from p to segment [a, b].
inline double sq_dist_point_segment(const Vec3& p, const Vec3& a, const Vec3& b)
{
  const Vec3 ab = b - a, ap = p - a;
  const double l2 = dot(ab, ab);
  double t = l2 > 0 ? dot(ap, ab) / l2 : 0.0;
  t = std::min(1.0, std::max(0.0, t));
  return squared_norm(ap - ab * t);
}

// Squared distance from p to triangle (a, b, c): the Voronoi-region walk of Ericson,
// "Real-Time Collision Detection", 5.1.5 (ClosestPtPointTriangle), rewritten here with
// guards so that degenerate triangles fall back to their edges.
inline double sq_dist_point_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0)
  {
    return squared_norm(ap);
  }
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3)
  {
    return squared_norm(bp);
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0)
  {
    const double den = d1 - d3;
    const double v = den > 0 ? d1 / den : 0.0;
    return squared_norm(ap - ab * v);
  }
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6)
  {
    return squared_norm(cp);
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0)
  {
    const double den = d2 - d6;
    const double w = den > 0 ? d2 / den : 0.0;
    return squared_norm(ap - ac * w);
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
  {
    const double den = (d4 - d3) + (d5 - d6);
    const double w = den > 0 ? (d4 - d3) / den : 0.0;
    return squared_norm(bp - (c - b) * w);
  }
  const double sum = va + vb + vc;
  if (!(sum > 0))
  {
    return std::min({ sq_dist_point_segment(p, a, b),
      sq_dist_point_segment(p, b, c),
      sq_dist_point_segment(p, c, a) });
  }
  const double v = vb / sum, w = vc / sum;
  return squared_norm(ap - ab * v - ac * w);
}

// Undirected edge ids: edge_of[3f+k] is the id of edge (T[f][k], T[f][(k+1)%3]); the two
// faces of an interior edge share the id. Ids follow the first face (lowest 3f+k).
struct EdgeIds
{
  std::vector<std::uint32_t> edge_of;
  std::size_t n_edges = 0;
};

inline EdgeIds compute_edge_ids(const TriangleMesh& mesh, const FaceAdjacency& adj)
{
  EdgeIds e;
  const std::size_t nf = mesh.n_faces();
  e.edge_of.assign(3 * nf, kNone);
  std::uint32_t next = 0;
  for (std::size_t f = 0; f < nf; ++f)
  {
    const Triangle& t = mesh.triangles[f];
    for (int k = 0; k < 3; ++k)
    {
      if (e.edge_of[3 * f + k] != kNone)
      {
        continue;
      }
      e.edge_of[3 * f + k] = next;
      const std::uint32_t g = adj.adjacent[3 * f + k];
      if (g != kNone)
      {
        const std::uint32_t u = t[k], v = t[(k + 1) % 3];
        const Triangle& s = mesh.triangles[g];
        for (int j = 0; j < 3; ++j)
        {
          const std::uint32_t a = s[j], b = s[(j + 1) % 3];
          if (adj.adjacent[3 * g + j] == f && ((a == u && b == v) || (a == v && b == u)) &&
            (g != f || j != k))
          {
            e.edge_of[3 * g + j] = next;
            break;
          }
        }
      }
      ++next;
    }
  }
  e.n_edges = next;
  return e;
}

} // namespace detail
} // namespace kcvt

#endif
