// Private to Core/src/stitching: S's AABB tree (CGAL, over its triangles, CGAL's own distance
// functors) with the unit normal of S at the point of S nearest to a query point, the
// reference the clean-up of the dual's triangles compares an edge flip with (DESIGN §20.8).
// A pair of triangles folded onto each other has no meaningful mean normal of its own, S's
// normal tells which way is out. The clean-up's relaxation and splits take their closest
// points from the same tree, built once.
#ifndef KCVT_SURFACE_NORMALS_H
#define KCVT_SURFACE_NORMALS_H

#include "mesh/triangle_distance_tree.h"
#include "util/edge_key.h"

#include "kcvt/mesh.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <vector>

namespace kcvt::stitch_detail
{

class SurfaceNormals
{
public:
  //! \p surface must outlive the object (the pseudo-normals read its triangles).
  explicit SurfaceNormals(const TriangleMesh& surface)
    : surface_(surface)
    , triangles_(detail::cgal_triangles(surface))
    , tree_(triangles_.cbegin(), triangles_.cend())
  {
    tree_.accelerate_distance_queries();
    pseudo_normals();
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
  //! The unit normal of S at the point of S nearest to p: the normal of that triangle when
  //! the point is inside it; when it is on an edge or a vertex of S, where the nearest
  //! triangle is any of those around it (behind a convex crease a chord's centroid is as
  //! near to both faces), the angle-weighted pseudo-normal there (Bærentzen and Aanæs): the
  //! mean of the edge's face normals, the angle-weighted mean of the vertex's. Zero for a
  //! degenerate triangle.
  Vec3 pseudo_at(const Vec3& p) const
  {
    const auto hit = tree_.closest_point_and_primitive(detail::to_cgal(p));
    const auto f = static_cast<std::size_t>(hit.second - triangles_.cbegin());
    const Triangle& t = surface_.triangles[f];
    const Vec3 q{ hit.first.x(), hit.first.y(), hit.first.z() };
    // Barycentric weights of q (areas of the sub-triangles against the whole).
    const Vec3 &a = surface_.points[t[0]], &b = surface_.points[t[1]], &c = surface_.points[t[2]];
    const double whole = norm(cross(b - a, c - a));
    if (!(whole > 0))
    {
      return face_normal_[f];
    }
    const double w[3] = { norm(cross(b - q, c - q)) / whole,
      norm(cross(c - q, a - q)) / whole,
      norm(cross(a - q, b - q)) / whole };
    constexpr double kOn = 1e-9; // a weight this small: q is on the opposite edge
    int zeros = 0, nonzero = 0, zero = 0;
    for (int k = 0; k < 3; ++k)
    {
      if (w[k] < kOn)
      {
        ++zeros;
        zero = k;
      }
      else
      {
        nonzero = k;
      }
    }
    if (zeros >= 2)
    {
      return vertex_normal_[t[static_cast<std::size_t>(nonzero)]];
    }
    if (zeros == 1)
    {
      const auto it = edge_normal_.find(detail::edge_key(t[(zero + 1) % 3], t[(zero + 2) % 3]));
      return it != edge_normal_.end() ? it->second : face_normal_[f];
    }
    return face_normal_[f];
  }

private:
  void pseudo_normals()
  {
    face_normal_.resize(surface_.n_faces());
    vertex_normal_.assign(surface_.n_vertices(), Vec3{});
    for (std::size_t f = 0; f < surface_.n_faces(); ++f)
    {
      const Triangle& t = surface_.triangles[f];
      const Vec3 n = normalized(cross(surface_.points[t[1]] - surface_.points[t[0]],
        surface_.points[t[2]] - surface_.points[t[0]]));
      face_normal_[f] = n;
      for (int k = 0; k < 3; ++k)
      {
        const Vec3& o = surface_.points[t[k]];
        const Vec3 u = normalized(surface_.points[t[(k + 1) % 3]] - o);
        const Vec3 v = normalized(surface_.points[t[(k + 2) % 3]] - o);
        vertex_normal_[t[k]] += std::acos(std::clamp(dot(u, v), -1.0, 1.0)) * n;
        edge_normal_[detail::edge_key(t[k], t[(k + 1) % 3])] += n;
      }
    }
    for (Vec3& n : vertex_normal_)
    {
      n = normalized(n);
    }
    for (auto& [key, n] : edge_normal_)
    {
      n = normalized(n);
    }
  }

  const TriangleMesh& surface_;
  std::vector<detail::CgalTriangle> triangles_;
  Tree tree_;
  std::vector<Vec3> face_normal_, vertex_normal_;
  std::unordered_map<std::uint64_t, Vec3> edge_normal_;
};

} // namespace kcvt::stitch_detail

#endif
