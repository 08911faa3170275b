// Edge splits that bring the dual to the vertex count asked for (DESIGN §20.8): the longest
// interior edges, at most one per triangle in a pass, are split at their midpoints
// projected onto S. A split never changes the topology (V - E + F: +1 - 3 + 2), so the
// certificate of the dual still holds; the flips and the relaxation that follow even the
// new triangles out.
#include "stitching/stitch_detail.h"
#include "util/edge_key.h"

#include "stitching/surface_normals.h"

#include <algorithm>
#include <unordered_map>

namespace kcvt::stitch_detail
{

std::size_t split_long_edges(Assembly& out, const SurfaceNormals& surface, std::size_t count)
{
  if (count == 0 || out.triangles.empty())
  {
    return 0;
  }
  // The faces of every edge; only edges with exactly two are split.
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> faces;
  for (std::uint32_t f = 0; f < out.triangles.size(); ++f)
  {
    const Triangle& t = out.triangles[f];
    for (int k = 0; k < 3; ++k)
    {
      faces[detail::edge_key(t[k], t[(k + 1) % 3])].push_back(f);
    }
  }
  struct Candidate
  {
    double length;
    std::uint64_t edge;
  };
  std::vector<Candidate> edges;
  std::vector<std::uint8_t> on_border(out.points.size(), 0);
  for (const auto& [e, f] : faces)
  {
    if (f.size() != 2)
    {
      on_border[detail::edge_key_first(e)] = on_border[detail::edge_key_second(e)] = 1;
    }
  }
  for (const auto& [e, f] : faces)
  {
    const std::uint32_t a = detail::edge_key_first(e), b = detail::edge_key_second(e);
    // A border vertex's position is the border's: keep its edges out (their midpoints
    // would be projected off the border line).
    // Nor an edge along a feature line (its midpoint would leave the line).
    if (f.size() == 2 && !on_border[a] && !on_border[b] && !out.is_line_edge(a, b))
    {
      edges.push_back({ distance(out.points[a], out.points[b]), e });
    }
  }
  // Longest first; ties by edge key (unordered_map order must not matter).
  std::sort(edges.begin(),
    edges.end(),
    [](const Candidate& x, const Candidate& y)
    { return x.length != y.length ? x.length > y.length : x.edge < y.edge; });
  std::vector<std::uint8_t> used(out.triangles.size(), 0);
  std::size_t n = 0;
  for (const Candidate& c : edges)
  {
    if (n == count)
    {
      break;
    }
    const std::vector<std::uint32_t>& f = faces[c.edge];
    if (used[f[0]] || used[f[1]])
    {
      continue;
    }
    used[f[0]] = used[f[1]] = 1;
    const std::uint32_t a = detail::edge_key_first(c.edge), b = detail::edge_key_second(c.edge);
    const auto m = static_cast<std::uint32_t>(out.points.size());
    out.points.push_back(surface.closest_point(0.5 * (out.points[a] + out.points[b])));
    out.vertex_piece.push_back(out.vertex_piece[a]);
    if (!out.locked.empty())
    {
      out.locked.push_back(0);
    }
    for (std::uint32_t g : f)
    {
      // g = (a, b, x) up to rotation and direction: replace it by (a, m, x) and (m, b, x)
      // in its own orientation.
      Triangle t = out.triangles[g];
      const int ka = t[0] == a ? 0 : t[1] == a ? 1 : 2;
      const bool forward = t[(ka + 1) % 3] == b;
      const std::uint32_t x = t[forward ? (ka + 2) % 3 : (ka + 1) % 3];
      const Triangle first = forward ? Triangle{ a, m, x } : Triangle{ m, a, x };
      const Triangle second = forward ? Triangle{ m, b, x } : Triangle{ b, m, x };
      out.triangles[g] = first;
      out.add_face(second, out.face_label[g], out.face_kind[g]);
      used.push_back(1);
    }
    ++n;
  }
  return n;
}

} // namespace kcvt::stitch_detail
