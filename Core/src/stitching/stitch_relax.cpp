// Stitcher, part 4 (beyond the paper): relaxation of the stitch vertices. Gauss-Seidel
// tangential Laplacian, each move projected back onto S (CGAL AABB tree) and kept only if
// it raises the smallest angle of the vertex's fan without lowering its smallest Q or
// flipping a face, so the connectivity (and hence the topology) never changes. Sequential on
// purpose: the sweeps touch a few thousand vertices, and a fixed order keeps the result
// deterministic.
#include "stitching/stitch_detail.h"

#include "kcvt/metrics.h"

#include "mesh/triangle_distance_tree.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>

namespace kcvt::stitch_detail
{

void relax_stitch_vertices(Assembly& out, const TriangleMesh& surface, int iterations)
{
  using K = CGAL::Simple_cartesian<double>;
  using Tri = K::Triangle_3;
  using Iter = std::vector<Tri>::const_iterator;
  using Primitive = CGAL::AABB_triangle_primitive<K, Iter>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
  auto pt = [](const Vec3& p) { return K::Point_3(p.x, p.y, p.z); };

  TriangleMesh m;
  m.points = out.points;
  m.triangles = out.triangles;
  const VertexFaces vf = compute_vertex_faces(m);
  const VertexNeighbors vn = compute_vertex_neighbors(m);
  // Movable: vertices of stitch faces, not on a boundary edge, with a closed fan.
  std::vector<std::uint8_t> movable(m.n_vertices(), 0);
  for (std::size_t f = 0; f < m.n_faces(); ++f)
  {
    if (out.face_kind[f] != StitchFaceKind::Piece)
    {
      for (auto c : m.triangles[f])
      {
        movable[c] = 1;
      }
    }
  }
  {
    std::vector<std::uint64_t> e;
    for (const Triangle& t : m.triangles)
    {
      for (int k = 0; k < 3; ++k)
      {
        const std::uint32_t a = std::min(t[k], t[(k + 1) % 3]), b = std::max(t[k], t[(k + 1) % 3]);
        e.push_back((static_cast<std::uint64_t>(a) << 32) | b);
      }
    }
    std::sort(e.begin(), e.end());
    for (std::size_t i = 0; i < e.size();)
    {
      std::size_t j = i;
      while (j < e.size() && e[j] == e[i])
      {
        ++j;
      }
      if (j - i != 2)
      {
        movable[e[i] >> 32] = 0;
        movable[e[i] & 0xffffffffu] = 0;
      }
      i = j;
    }
  }
  const std::vector<Tri> tris = detail::cgal_triangles(surface);
  Tree tree(tris.cbegin(), tris.cend());
  tree.accelerate_distance_queries();

  // Smallest angle and smallest Q of the fan of v.
  auto fan_quality = [&](std::size_t v)
  {
    std::pair<double, double> r{ 180, 1 };
    for (std::uint32_t i = vf.offsets[v]; i < vf.offsets[v + 1]; ++i)
    {
      const Triangle& t = m.triangles[vf.faces[i]];
      const Vec3 &a = m.points[t[0]], &b = m.points[t[1]], &c = m.points[t[2]];
      r.first = std::min(r.first, triangle_min_angle_deg(a, b, c));
      r.second = std::min(r.second, triangle_quality(a, b, c));
    }
    return r;
  };
  auto normal = [&](std::uint32_t f)
  {
    const Triangle& t = m.triangles[f];
    return cross(m.points[t[1]] - m.points[t[0]], m.points[t[2]] - m.points[t[0]]);
  };
  std::vector<Vec3> old_normals;
  for (int it = 0; it < iterations; ++it)
  {
    for (std::size_t v = 0; v < m.n_vertices(); ++v)
    {
      if (!movable[v] || vn.offsets[v] == vn.offsets[v + 1])
      {
        continue;
      }
      Vec3 c{};
      for (std::uint32_t i = vn.offsets[v]; i < vn.offsets[v + 1]; ++i)
      {
        c += m.points[vn.neighbors[i]];
      }
      c = c / static_cast<double>(vn.offsets[v + 1] - vn.offsets[v]);
      Vec3 n{};
      old_normals.clear();
      for (std::uint32_t i = vf.offsets[v]; i < vf.offsets[v + 1]; ++i)
      {
        old_normals.push_back(normal(vf.faces[i]));
        n += old_normals.back();
      }
      n = normalized(n);
      Vec3 d = c - m.points[v];
      d = d - n * dot(d, n);
      const auto q = tree.closest_point(pt(m.points[v] + d));
      const Vec3 target{ q.x(), q.y(), q.z() };
      const Vec3 saved = m.points[v];
      const auto before = fan_quality(v);
      m.points[v] = target;
      const auto after = fan_quality(v);
      bool ok = after.first > before.first && after.second >= before.second;
      for (std::uint32_t i = vf.offsets[v]; ok && i < vf.offsets[v + 1]; ++i)
      {
        const Vec3 nn = normal(vf.faces[i]);
        const Vec3& no = old_normals[i - vf.offsets[v]];
        ok = dot(nn, no) > 0.5 * norm(nn) * norm(no);
      }
      if (!ok)
      {
        m.points[v] = saved;
      }
    }
  }
  out.points = std::move(m.points);
}

} // namespace kcvt::stitch_detail
