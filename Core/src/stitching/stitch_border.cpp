// The border of an assembled mesh against S's border (DESIGN §22): the mesh's border
// vertices in order, where one slides to along S's border, and those that are not on it
// put there.
#include "stitching/stitch_detail.h"

#include "cvt/border_cvt.h"
#include "stitching/surface_normals.h"

#include <algorithm>
#include <cmath>

namespace kcvt::stitch_detail
{

MeshBorder mesh_border(const std::vector<Triangle>& triangles, std::size_t n_points)
{
  std::vector<std::uint64_t> directed;
  for (const Triangle& t : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      directed.push_back(detail::directed_edge_key(t[k], t[(k + 1) % 3]));
    }
  }
  std::sort(directed.begin(), directed.end());
  MeshBorder mb;
  mb.prev.assign(n_points, kNone);
  mb.next.assign(n_points, kNone);
  std::vector<std::uint8_t> irregular(n_points, 0);
  for (std::size_t i = 0; i < directed.size(); ++i)
  {
    const std::uint32_t a = detail::edge_key_first(directed[i]);
    const std::uint32_t b = detail::edge_key_second(directed[i]);
    const bool twice = (i > 0 && directed[i - 1] == directed[i]) ||
      (i + 1 < directed.size() && directed[i + 1] == directed[i]);
    if (twice ||
      std::binary_search(directed.begin(), directed.end(), detail::directed_edge_key(b, a)))
    {
      continue; // an inner edge (or a non-manifold one)
    }
    irregular[a] |= mb.next[a] != kNone ? 1 : 0;
    irregular[b] |= mb.prev[b] != kNone ? 1 : 0;
    mb.next[a] = b;
    mb.prev[b] = a;
  }
  for (std::size_t v = 0; v < n_points; ++v)
  {
    if (irregular[v])
    {
      mb.prev[v] = mb.next[v] = kNone;
    }
  }
  return mb;
}

namespace
{

// The point half way (in arc length) between u and w on their chain; on a loop, of the two
// ways round, the middle nearer to x.
detail::ChainPosition chain_middle(const detail::BorderChains& chains,
  const detail::ChainPosition& u,
  const detail::ChainPosition& w,
  const Vec3& x)
{
  if (!chains.closed(u.chain))
  {
    return { u.chain, 0.5 * (u.s + w.s) };
  }
  const double L = chains.length(u.chain);
  const double forward = std::fmod(w.s - u.s + 2 * L, L);
  const detail::ChainPosition a = chains.moved(u, 0.5 * forward);
  const detail::ChainPosition b = chains.moved(a, 0.5 * L);
  return squared_distance(chains.point(a), x) <= squared_distance(chains.point(b), x) ? a : b;
}

} // namespace

detail::ChainPosition slide_target(const detail::BorderChains& border,
  const MeshBorder& mb,
  const std::vector<detail::ChainPosition>& at,
  const std::vector<Vec3>& points,
  std::uint32_t v)
{
  if (!mb.on(v))
  {
    return {};
  }
  const detail::ChainPosition &u = at[mb.prev[v]], &w = at[mb.next[v]];
  if (!u.valid() || !w.valid() || u.chain != w.chain || (at[v].valid() && at[v].chain != u.chain))
  {
    return {};
  }
  return chain_middle(border, u, w, points[v]);
}

namespace
{

// Moving v to x turns none of its faces by kMinNormalCos or more (nor makes one degenerate).
bool keeps_faces(const std::vector<Vec3>& points,
  const std::vector<Triangle>& triangles,
  const VertexFaces& vf,
  std::uint32_t v,
  const Vec3& x)
{
  for (std::uint32_t i = vf.offsets[v]; i < vf.offsets[v + 1]; ++i)
  {
    const Triangle& t = triangles[vf.faces[i]];
    const auto at = [&](std::uint32_t c) { return c == v ? x : points[c]; };
    const Vec3 before = cross(points[t[1]] - points[t[0]], points[t[2]] - points[t[0]]);
    const Vec3 after = cross(at(t[1]) - at(t[0]), at(t[2]) - at(t[0]));
    if (!(dot(before, after) > kMinNormalCos * norm(before) * norm(after)))
    {
      return false;
    }
  }
  return true;
}

} // namespace

std::size_t move_border_vertices_onto_border(const detail::BorderChains& border,
  std::vector<Vec3>& points,
  const std::vector<Triangle>& triangles)
{
  if (border.empty())
  {
    return 0;
  }
  const MeshBorder mb = mesh_border(triangles, points.size());
  const VertexFaces vf = compute_vertex_faces(TriangleMesh{ points, triangles });
  const std::vector<detail::ChainPosition> at = detail::locate_seeds(border, points);
  std::vector<std::uint32_t> on_s; // border vertices already on S's border
  for (std::uint32_t v = 0; v < points.size(); ++v)
  {
    if (mb.on(v) && at[v].valid())
    {
      on_s.push_back(v);
    }
  }
  const double tol = 1e-6 * border.diagonal();
  std::size_t n = 0;
  for (std::uint32_t v = 0; v < points.size(); ++v)
  {
    if (!mb.on(v) || at[v].valid())
    {
      continue;
    }
    detail::ChainPosition p = slide_target(border, mb, at, points, v);
    if (!p.valid())
    {
      p = border.closest(points[v]);
    }
    const Vec3 x = border.point(p);
    const bool taken = std::any_of(on_s.begin(),
      on_s.end(),
      [&](std::uint32_t u) { return squared_distance(points[u], x) <= tol * tol; });
    if (!taken && keeps_faces(points, triangles, vf, v, x))
    {
      points[v] = x;
      on_s.push_back(v);
      ++n;
    }
  }
  return n;
}

namespace
{

//! How many points along a chord are measured against S's border (ends excluded).
constexpr int kChordSamples = 8;

//! The largest distance from S's border of the chord from a to b.
double chord_distance(const detail::BorderChains& border, const Vec3& a, const Vec3& b)
{
  double d = 0;
  for (int k = 1; k <= kChordSamples; ++k)
  {
    const Vec3 x = a + (static_cast<double>(k) / (kChordSamples + 1)) * (b - a);
    d = std::max(d, distance(x, border.point(border.closest(x))));
  }
  return d;
}

//! The face of \p vf's vertex that runs the directed edge (from, to), kNone if none.
std::uint32_t face_running(const std::vector<Triangle>& triangles,
  const VertexFaces& vf,
  std::uint32_t v,
  std::uint32_t from,
  std::uint32_t to)
{
  for (std::uint32_t i = vf.offsets[v]; i < vf.offsets[v + 1]; ++i)
  {
    const Triangle& t = triangles[vf.faces[i]];
    for (int k = 0; k < 3; ++k)
    {
      if (t[k] == from && t[(k + 1) % 3] == to)
      {
        return vf.faces[i];
      }
    }
  }
  return kNone;
}

} // namespace

std::size_t fill_border_notches(const detail::BorderChains& border,
  const SurfaceNormals& normals,
  Assembly& out)
{
  if (border.empty())
  {
    return 0;
  }
  const MeshBorder mb = mesh_border(out.triangles, out.points.size());
  const VertexFaces vf = compute_vertex_faces(TriangleMesh{ out.points, out.triangles });
  const std::vector<detail::ChainPosition> at = detail::locate_seeds(border, out.points);
  EdgeSet edges(out.triangles);
  const auto normal = [&](const Triangle& t) { return area_vector(out.points, t); };
  std::vector<std::uint8_t> touched(out.points.size(), 0);
  std::size_t n = 0;
  for (std::uint32_t v = 0; v < out.points.size(); ++v)
  {
    if (!mb.on(v) || at[v].valid())
    {
      continue;
    }
    const std::uint32_t a = mb.prev[v], b = mb.next[v];
    // Its border neighbours on S's border, not joined yet (a loop of three edges, a hole
    // smaller than the spacing, stays), none of the three in a notch filled in this pass.
    if (!at[a].valid() || !at[b].valid() || touched[v] || touched[a] || touched[b] ||
      edges.contains(a, b))
    {
      continue;
    }
    const Vec3& pv = out.points[v];
    if (!(chord_distance(border, out.points[a], out.points[b]) <
          distance(pv, border.point(border.closest(pv)))))
    {
      continue;
    }
    // (v, a, b) runs (a, v) and (v, b) the other way than their faces: it faces as they do,
    // and must not turn from either by kMinNormalCos or more.
    const Triangle t{ v, a, b };
    const Vec3 n_new = normal(t);
    const std::uint32_t fa = face_running(out.triangles, vf, v, a, v);
    const std::uint32_t fb = face_running(out.triangles, vf, v, v, b);
    if (fa == kNone || fb == kNone || !(norm(n_new) > 0))
    {
      continue;
    }
    // It agrees with S where it is, and folds onto neither neighbour.
    const Vec3 centre = (1.0 / 3.0) * (pv + out.points[a] + out.points[b]);
    const Vec3 s_normal = normals.at(centre);
    const auto folds_onto = [&](std::uint32_t f)
    { return !(dot(normal(out.triangles[f]), n_new) > 0); };
    if (!(dot(s_normal, n_new) > kMinNormalCos * norm(n_new)) || folds_onto(fa) || folds_onto(fb))
    {
      continue;
    }
    out.add_face(t, out.face_label[fa], StitchFaceKind::Strip);
    edges.insert(t);
    touched[v] = touched[a] = touched[b] = 1;
    ++n;
  }
  return n;
}

std::size_t lock_feature_vertices(const detail::BorderChains& lines, Assembly& out)
{
  // By position: a seed projected onto a crease is a vertex of the line too (left out of
  // the line's order, the edge between its neighbours would pass for a line edge, and the
  // flat triangle of the three could not be flipped).
  out.locked.clear();
  out.line_edges.clear();
  if (lines.empty())
  {
    return 0;
  }
  using Kind = detail::BorderChains::Kind;
  const std::vector<detail::ChainPosition> at = detail::locate_seeds(lines, out.points);
  out.locked.assign(out.points.size(), 0);
  // Per chain, its vertices by arc length; a corner chain's vertex per S vertex.
  std::vector<std::vector<std::pair<double, std::uint32_t>>> along(lines.n_chains());
  std::vector<std::pair<std::uint32_t, std::uint32_t>> corner_at; // (S vertex, vertex)
  std::size_t n = 0;
  for (std::uint32_t v = 0; v < at.size(); ++v)
  {
    if (!at[v].valid())
    {
      continue;
    }
    const bool corner = lines.kind(at[v].chain) == Kind::Corner;
    const bool knot = corner &&
      std::binary_search(
        out.s_knots.begin(), out.s_knots.end(), lines.vertices(at[v].chain).front());
    out.locked[v] = knot ? Assembly::kKnot : corner ? Assembly::kCorner : Assembly::kOnLine;
    ++n;
    along[at[v].chain].push_back({ at[v].s, v });
    if (corner)
    {
      corner_at.push_back({ lines.vertices(at[v].chain).front(), v });
    }
  }
  std::sort(corner_at.begin(), corner_at.end());
  const auto corner_vertex = [&](std::uint32_t s_vertex)
  {
    const auto it = std::lower_bound(
      corner_at.begin(), corner_at.end(), std::make_pair(s_vertex, std::uint32_t(0)));
    return it != corner_at.end() && it->first == s_vertex ? it->second : kNone;
  };
  for (std::uint32_t c = 0; c < lines.n_chains(); ++c)
  {
    if (lines.kind(c) != Kind::Feature)
    {
      continue;
    }
    std::vector<std::pair<double, std::uint32_t>>& list = along[c];
    std::sort(list.begin(), list.end());
    std::vector<std::uint32_t> order;
    if (!lines.closed(c))
    { // the corners at its ends, if the dual has them
      const std::uint32_t first = corner_vertex(lines.vertices(c).front());
      const std::uint32_t last = corner_vertex(lines.vertices(c).back());
      order.push_back(first);
      for (const auto& [s, v] : list)
      {
        order.push_back(v);
      }
      order.push_back(last);
    }
    else
    {
      for (const auto& [s, v] : list)
      {
        order.push_back(v);
      }
      if (order.size() > 2)
      {
        order.push_back(order.front());
      }
    }
    for (std::size_t k = 0; k + 1 < order.size(); ++k)
    {
      if (order[k] != kNone && order[k + 1] != kNone && order[k] != order[k + 1])
      {
        out.line_edges.insert(detail::edge_key(order[k], order[k + 1]));
      }
    }
  }
  return n;
}

LineNeighbours line_neighbours(const Assembly& out)
{
  LineNeighbours ln;
  ln.prev.assign(out.points.size(), kNone);
  ln.next.assign(out.points.size(), kNone);
  std::vector<std::uint8_t> count(out.points.size(), 0);
  std::vector<std::uint64_t> keys(out.line_edges.begin(), out.line_edges.end());
  std::sort(keys.begin(), keys.end()); // a fixed order (the set's is not)
  for (std::uint64_t key : keys)
  {
    const std::uint32_t a = detail::edge_key_first(key), b = detail::edge_key_second(key);
    for (const auto [v, w] : { std::pair{ a, b }, std::pair{ b, a } })
    {
      (count[v] == 0 ? ln.prev[v] : ln.next[v]) = w;
      count[v] = static_cast<std::uint8_t>(std::min(count[v] + 1, 3));
    }
  }
  for (std::size_t v = 0; v < count.size(); ++v)
  {
    if (count[v] != 2)
    {
      ln.prev[v] = ln.next[v] = kNone;
    }
  }
  return ln;
}

detail::ChainPosition line_slide_target(const detail::BorderChains& lines,
  const LineNeighbours& ln,
  const std::vector<detail::ChainPosition>& at,
  const std::vector<Vec3>& points,
  std::uint32_t v)
{
  using Kind = detail::BorderChains::Kind;
  if (ln.prev[v] == kNone || !at[v].valid() || lines.kind(at[v].chain) != Kind::Feature)
  {
    return {};
  }
  const std::uint32_t c = at[v].chain;
  // A neighbour's position on v's line: its own, or the line's end at a corner.
  const auto on_line = [&](std::uint32_t w) -> detail::ChainPosition
  {
    const detail::ChainPosition& p = at[w];
    if (p.valid() && p.chain == c)
    {
      return p;
    }
    if (p.valid() && lines.kind(p.chain) == Kind::Corner && !lines.closed(c))
    {
      const std::uint32_t corner = lines.vertices(p.chain).front();
      if (lines.vertices(c).front() == corner)
      {
        return { c, 0.0 };
      }
      if (lines.vertices(c).back() == corner)
      {
        return { c, lines.length(c) };
      }
    }
    return {};
  };
  const detail::ChainPosition u = on_line(ln.prev[v]), w = on_line(ln.next[v]);
  if (!u.valid() || !w.valid())
  {
    return {};
  }
  return chain_middle(lines, u, w, points[v]);
}

} // namespace kcvt::stitch_detail
