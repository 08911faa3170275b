// Edge splits of the dual's clean-up. Those that bring the dual to the vertex count asked
// for (DESIGN §20.8): the longest interior edges, at most one per triangle in a pass, are
// split at their midpoints projected onto S; the flips and the relaxation that follow even
// the new triangles out. Those of the poor triangles left at the end (DESIGN §20.8.3): the
// longest edge of each, where the halves are better. A split never changes the topology
// (V - E + F: +1 - 3 + 2), so the certificate of the dual still holds.
#include "stitching/stitch_detail.h"
#include "util/edge_key.h"

#include "stitching/stitch_relax_mesh.h"
#include "stitching/surface_normals.h"

#include "cvt/border_cvt.h"
#include "kcvt/metrics.h"

#include <algorithm>
#include <array>
#include <optional>
#include <unordered_map>

namespace kcvt::stitch_detail
{

namespace
{

//! The faces of every undirected edge.
std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> edge_faces(
  const std::vector<Triangle>& triangles)
{
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> faces;
  for (std::uint32_t f = 0; f < triangles.size(); ++f)
  {
    const Triangle& t = triangles[f];
    for (int k = 0; k < 3; ++k)
    {
      faces[detail::edge_key(t[k], t[(k + 1) % 3])].push_back(f);
    }
  }
  return faces;
}

//! Per vertex, 1 when it is on an edge with other than two faces.
std::vector<std::uint8_t> border_vertices(
  const std::unordered_map<std::uint64_t, std::vector<std::uint32_t>>& faces,
  std::size_t n_points)
{
  std::vector<std::uint8_t> on_border(n_points, 0);
  for (const auto& [e, f] : faces)
  {
    if (f.size() != 2)
    {
      on_border[detail::edge_key_first(e)] = on_border[detail::edge_key_second(e)] = 1;
    }
  }
  return on_border;
}

//! Face g = (a, b, x) (up to rotation and direction) as its two halves at m, each in g's
//! orientation: (a, m, x) and (m, b, x).
std::array<Triangle, 2> halves(const Triangle& t, std::uint32_t a, std::uint32_t b, std::uint32_t m)
{
  const int ka = t[0] == a ? 0 : t[1] == a ? 1 : 2;
  const bool forward = t[(ka + 1) % 3] == b;
  const std::uint32_t x = t[forward ? (ka + 2) % 3 : (ka + 1) % 3];
  return forward ? std::array<Triangle, 2>{ Triangle{ a, m, x }, Triangle{ m, b, x } }
                 : std::array<Triangle, 2>{ Triangle{ m, a, x }, Triangle{ b, m, x } };
}

//! The point of the feature line through line vertices a and b nearest to a + t (b - a),
//! when a and b both lie on its chain within the edge's length of it (else nullopt: the
//! edge is not split there).
std::optional<Vec3> line_point(const detail::BorderChains& lines,
  const Vec3& a,
  const Vec3& b,
  double t)
{
  const double tol = detail::kOnBorderTolerance * lines.diagonal();
  const double window = 2 * distance(a, b);
  const detail::ChainPosition m = lines.closest(a + t * (b - a));
  if (!m.valid() || lines.kind(m.chain) != detail::BorderChains::Kind::Feature)
  {
    return std::nullopt;
  }
  for (const Vec3& end : { a, b })
  {
    if (squared_distance(lines.point(lines.closest_near(m, end, window)), end) > tol * tol)
    {
      return std::nullopt;
    }
  }
  return lines.point(m);
}

//! Where an edge may be split, as a fraction of its length from its first vertex: the
//! midpoint first, then points nearer either end (the best place for the pair is where the
//! altitudes of the two faces fall, which a fifth of the length either side covers).
constexpr std::array<double, 5> kSplitFractions{ 0.5, 0.4, 0.6, 0.3, 0.7 };
//! A split may cost the pair this much of its smallest angle (degrees) where it raises the
//! worst Q: on a curved S the new vertex, projected, leaves the edge's line, which alone
//! turns the angles at the edge's ends by a fraction of a degree.
constexpr double kSplitAngleSlackDeg = 1.0;

//! The four halves of faces pair = (a, b, x) and (b, a, y) at point m (the last point):
//! their worst Q and smallest angle, or nullopt when one has no area or turned by 60
//! degrees or more from its face.
struct SplitScore
{
  double q = 1, angle = 180;
};
std::optional<SplitScore> score_split(const std::vector<Vec3>& points,
  const std::vector<Triangle>& triangles,
  const std::vector<std::uint32_t>& pair,
  std::uint32_t a,
  std::uint32_t b)
{
  const auto m = static_cast<std::uint32_t>(points.size() - 1);
  SplitScore s;
  for (const std::uint32_t g : pair)
  {
    for (const Triangle& h : halves(triangles[g], a, b, m))
    {
      const Vec3 n = area_vector(points, h);
      if (!(norm(n) > 0) || !keeps_orientation(area_vector(points, triangles[g]), n))
      {
        return std::nullopt;
      }
      s.q = std::min(s.q, triangle_quality(points[h[0]], points[h[1]], points[h[2]]));
      s.angle = std::min(s.angle, triangle_min_angle_deg(points[h[0]], points[h[1]], points[h[2]]));
    }
  }
  return s;
}

//! Splits edge (a, b) of its two faces \p pair at point p: the new vertex (in a's piece,
//! locked as \p lock when the assembly has locks) is returned; each face becomes its two
//! halves in its own orientation, the second one added, both marked in \p used.
std::uint32_t split_edge(Assembly& out,
  const std::vector<std::uint32_t>& pair,
  std::uint32_t a,
  std::uint32_t b,
  const Vec3& p,
  std::uint8_t lock,
  std::vector<std::uint8_t>& used)
{
  const auto m = static_cast<std::uint32_t>(out.points.size());
  out.points.push_back(p);
  out.vertex_piece.push_back(out.vertex_piece[a]);
  if (!out.locked.empty())
  {
    out.locked.push_back(lock);
  }
  for (const std::uint32_t g : pair)
  {
    const std::array<Triangle, 2> h = halves(out.triangles[g], a, b, m);
    used[g] = 1;
    out.triangles[g] = h[0];
    out.add_face(h[1], out.face_label[g], out.face_kind[g]);
    used.push_back(1);
  }
  return m;
}

} // namespace

std::size_t split_long_edges(Assembly& out, const SurfaceNormals& surface, std::size_t count)
{
  if (count == 0 || out.triangles.empty())
  {
    return 0;
  }
  // The faces of every edge; only edges with exactly two are split.
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> faces = edge_faces(out.triangles);
  struct Candidate
  {
    double length;
    std::uint64_t edge;
  };
  std::vector<Candidate> edges;
  const std::vector<std::uint8_t> on_border = border_vertices(faces, out.points.size());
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
    const std::uint32_t a = detail::edge_key_first(c.edge), b = detail::edge_key_second(c.edge);
    split_edge(out, f, a, b, surface.closest_point(0.5 * (out.points[a] + out.points[b])), 0, used);
    ++n;
  }
  return n;
}

std::size_t split_poor_triangles(Assembly& out,
  const SurfaceNormals& surface,
  const detail::BorderChains& lines,
  std::size_t count)
{
  std::size_t n = 0;
  // Passes until the budget is spent or nothing splits: a split changes the faces around.
  for (int pass = 0; pass < 3 && n < count; ++pass)
  {
    std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> faces = edge_faces(out.triangles);
    const std::vector<std::uint8_t> on_border = border_vertices(faces, out.points.size());
    // The poor triangles, worst first (ties by index).
    std::vector<std::pair<double, std::uint32_t>> poor;
    for (std::uint32_t f = 0; f < out.triangles.size(); ++f)
    {
      const Triangle& t = out.triangles[f];
      const double q = triangle_quality(out.points[t[0]], out.points[t[1]], out.points[t[2]]);
      if (q < kPoorFanQuality)
      {
        poor.emplace_back(q, f);
      }
    }
    std::sort(poor.begin(), poor.end());
    std::vector<std::uint8_t> used(out.triangles.size(), 0);
    const std::size_t n_before = n;
    for (const auto& [q, f] : poor)
    {
      if (n == count)
      {
        break;
      }
      if (used[f])
      {
        continue;
      }
      // Its longest edge.
      const Triangle& t = out.triangles[f];
      int k = 0;
      for (int j = 1; j < 3; ++j)
      {
        if (squared_distance(out.points[t[j]], out.points[t[(j + 1) % 3]]) >
          squared_distance(out.points[t[k]], out.points[t[(k + 1) % 3]]))
        {
          k = j;
        }
      }
      const std::uint32_t a = t[k], b = t[(k + 1) % 3];
      const std::uint64_t key = detail::edge_key(a, b);
      const std::vector<std::uint32_t>& pair = faces[key];
      if (pair.size() != 2 || used[pair[0]] || used[pair[1]] || on_border[a] || on_border[b])
      {
        continue;
      }
      const bool line_edge = out.is_line_edge(a, b);
      // The pair as it is, then each place along the edge: the best that raises the worst
      // Q, its smallest angle lowered by kSplitAngleSlackDeg at most, wins.
      double old_q = 1, old_angle = 180;
      for (const std::uint32_t g : pair)
      {
        const Triangle& h = out.triangles[g];
        old_q =
          std::min(old_q, triangle_quality(out.points[h[0]], out.points[h[1]], out.points[h[2]]));
        old_angle = std::min(
          old_angle, triangle_min_angle_deg(out.points[h[0]], out.points[h[1]], out.points[h[2]]));
      }
      std::optional<Vec3> best;
      double best_q = old_q;
      const Vec3 pa = out.points[a], pb = out.points[b];
      for (const double fraction : kSplitFractions)
      {
        const std::optional<Vec3> at = line_edge
          ? line_point(lines, pa, pb, fraction)
          : std::optional<Vec3>(surface.closest_point(pa + fraction * (pb - pa)));
        if (!at)
        {
          continue;
        }
        out.points.push_back(*at);
        const std::optional<SplitScore> score = score_split(out.points, out.triangles, pair, a, b);
        out.points.pop_back();
        if (score && score->q > best_q && score->angle >= old_angle - kSplitAngleSlackDeg)
        {
          best = at;
          best_q = score->q;
        }
      }
      if (!best)
      {
        continue;
      }
      const std::uint32_t m =
        split_edge(out, pair, a, b, *best, line_edge ? Assembly::kOnLine : 0, used);
      if (line_edge)
      {
        out.line_edges.erase(key);
        out.line_edges.insert(detail::edge_key(a, m));
        out.line_edges.insert(detail::edge_key(m, b));
      }
      ++n;
    }
    if (n == n_before)
    {
      break;
    }
  }
  return n;
}

} // namespace kcvt::stitch_detail
