// The border chains of a mesh (DESIGN §22): S's border edges joined head to tail, with
// arc-length positions and closest-point queries (a kd-tree over the edges' midpoints).
#include "cvt/border_chains.h"

#include "util/edge_key.h"

#include "util/vec3_cloud.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace kcvt::detail
{

namespace
{

// A border edge a -> b as facet f runs it (local edge k).
struct DirectedEdge
{
  std::uint32_t a, b, f;
  int k;
};

} // namespace

// On the heap with its own copy of the midpoints, so that moving a BorderChains keeps the
// tree's data where the tree expects it.
struct BorderChains::Index
{
  std::vector<Vec3> points;
  Vec3Cloud cloud;
  Vec3Tree tree;
  explicit Index(std::vector<Vec3> pts)
    : points(std::move(pts))
    , cloud{ &points }
    , tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16))
  {
    tree.buildIndex();
  }
};

BorderChains::BorderChains() = default;
BorderChains::~BorderChains() = default;
BorderChains::BorderChains(BorderChains&&) noexcept = default;
BorderChains& BorderChains::operator=(BorderChains&&) noexcept = default;

BorderChains::BorderChains(const TriangleMesh& mesh,
  const std::vector<std::array<std::uint32_t, 2>>& free_edges)
  : BorderChains(mesh, ChainInput{ free_edges, {}, {}, true })
{
}

BorderChains::BorderChains(const TriangleMesh& mesh, const ChainInput& input)
{
  diagonal_ = bounding_box(mesh).diagonal();
  facet_edge_slot_.assign(3 * mesh.n_faces(), Slot{});
  add_corners(mesh, input.corners); // first: a seed at a corner is located on its corner
  if (input.border)
  {
    add_border(mesh, input);
  }
  add_features(mesh, input);
  build_index();
}

void BorderChains::add_corners(const TriangleMesh& mesh, const std::vector<std::uint32_t>& corners)
{
  std::vector<std::uint32_t> sorted = corners;
  std::sort(sorted.begin(), sorted.end());
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  for (std::uint32_t v : sorted)
  {
    Chain c; // one edge of length 0: every position is the corner
    c.vertices = { v, v };
    c.points = { mesh.points[v], mesh.points[v] };
    c.s = { 0.0, 0.0 };
    c.kind = Kind::Corner;
    chains_.push_back(std::move(c));
  }
}

void BorderChains::add_border(const TriangleMesh& mesh, const ChainInput& input)
{
  std::vector<std::uint64_t> skip_keys; // free edges, and feature edges (chained as lines)
  for (const auto& e : input.free_edges)
  {
    skip_keys.push_back(edge_key(e[0], e[1]));
  }
  for (const auto& e : input.feature_edges)
  {
    skip_keys.push_back(edge_key(e[0], e[1]));
  }
  std::sort(skip_keys.begin(), skip_keys.end());
  const FaceAdjacency adj = compute_face_adjacency(mesh);
  std::vector<DirectedEdge> edges;
  for (std::uint32_t f = 0; f < mesh.n_faces(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      const std::uint32_t a = mesh.triangles[f][k], b = mesh.triangles[f][(k + 1) % 3];
      if (adj.across(f, k) == kNone && a != b &&
        !std::binary_search(skip_keys.begin(), skip_keys.end(), edge_key(a, b)))
      {
        edges.push_back({ a, b, f, k });
      }
    }
  }
  // Edges by their start vertex (then by index: deterministic), and the vertices that some
  // edge ends at (an open chain starts where none does).
  std::vector<std::pair<std::uint32_t, std::uint32_t>> from; // (a, edge)
  std::vector<std::uint32_t> ends;
  for (std::uint32_t e = 0; e < edges.size(); ++e)
  {
    from.push_back({ edges[e].a, e });
    ends.push_back(edges[e].b);
  }
  std::sort(from.begin(), from.end());
  std::sort(ends.begin(), ends.end());
  std::vector<std::uint8_t> used(edges.size(), 0);
  const auto next_from = [&](std::uint32_t v) -> std::uint32_t
  {
    for (auto it = std::lower_bound(from.begin(), from.end(), std::make_pair(v, std::uint32_t(0)));
         it != from.end() && it->first == v;
         ++it)
    {
      if (!used[it->second])
      {
        return it->second;
      }
    }
    return kNone;
  };
  const auto walk = [&](std::uint32_t e)
  {
    Chain c;
    const auto id = static_cast<std::uint32_t>(chains_.size());
    c.vertices.push_back(edges[e].a);
    c.points.push_back(mesh.points[edges[e].a]);
    c.s.push_back(0.0);
    while (e != kNone)
    {
      used[e] = 1;
      const DirectedEdge& d = edges[e];
      facet_edge_slot_[3 * d.f + static_cast<std::uint32_t>(d.k)] = {
        id, static_cast<std::uint32_t>(c.vertices.size() - 1), false
      };
      c.vertices.push_back(d.b);
      c.points.push_back(mesh.points[d.b]);
      c.s.push_back(c.s.back() + distance(c.points[c.points.size() - 2], c.points.back()));
      e = d.b == c.vertices.front() ? kNone : next_from(d.b);
    }
    c.closed = c.vertices.back() == c.vertices.front() && c.vertices.size() > 2;
    chains_.push_back(std::move(c));
  };
  for (std::uint32_t e = 0; e < edges.size(); ++e) // open chains first, from their start
  {
    if (!used[e] && !std::binary_search(ends.begin(), ends.end(), edges[e].a))
    {
      walk(e);
    }
  }
  for (std::uint32_t e = 0; e < edges.size(); ++e)
  {
    if (!used[e])
    {
      walk(e);
    }
  }
}

void BorderChains::add_features(const TriangleMesh& mesh, const ChainInput& input)
{
  if (input.feature_edges.empty())
  {
    return;
  }
  // The facet edges on each feature edge (one or two), by edge key.
  std::vector<std::pair<std::uint64_t, std::uint32_t>> facet_edges; // (key, 3 f + k)
  for (std::uint32_t f = 0; f < mesh.n_faces(); ++f)
  {
    for (std::uint32_t k = 0; k < 3; ++k)
    {
      const std::uint32_t a = mesh.triangles[f][k], b = mesh.triangles[f][(k + 1) % 3];
      if (a != b)
      {
        facet_edges.push_back({ edge_key(a, b), 3 * f + k });
      }
    }
  }
  std::sort(facet_edges.begin(), facet_edges.end());
  // Undirected feature edges, and per vertex its feature edges (sorted: deterministic).
  std::vector<std::array<std::uint32_t, 2>> edges;
  for (const auto& e : input.feature_edges)
  {
    if (e[0] != e[1])
    {
      edges.push_back({ std::min(e[0], e[1]), std::max(e[0], e[1]) });
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  std::vector<std::pair<std::uint32_t, std::uint32_t>> at; // (vertex, edge)
  for (std::uint32_t e = 0; e < edges.size(); ++e)
  {
    at.push_back({ edges[e][0], e });
    at.push_back({ edges[e][1], e });
  }
  std::sort(at.begin(), at.end());
  const auto degree = [&](std::uint32_t v)
  {
    const auto lo = std::lower_bound(at.begin(), at.end(), std::make_pair(v, std::uint32_t(0)));
    const auto hi = std::lower_bound(at.begin(), at.end(), std::make_pair(v + 1, std::uint32_t(0)));
    return std::make_pair(lo, hi);
  };
  std::vector<std::uint32_t> corners = input.corners;
  std::sort(corners.begin(), corners.end());
  const auto is_corner = [&](std::uint32_t v)
  { return std::binary_search(corners.begin(), corners.end(), v); };
  const auto is_end = [&](std::uint32_t v)
  {
    const auto [lo, hi] = degree(v);
    return is_corner(v) || hi - lo != 2;
  };
  std::vector<std::uint8_t> used(edges.size(), 0);
  const auto next_edge = [&](std::uint32_t v) -> std::uint32_t
  {
    const auto [lo, hi] = degree(v);
    for (auto it = lo; it != hi; ++it)
    {
      if (!used[it->second])
      {
        return it->second;
      }
    }
    return kNone;
  };
  const auto walk = [&](std::uint32_t v, std::uint32_t e)
  {
    Chain c;
    c.kind = Kind::Feature;
    const auto id = static_cast<std::uint32_t>(chains_.size());
    c.vertices.push_back(v);
    c.points.push_back(mesh.points[v]);
    c.s.push_back(0.0);
    c.corner_ends = is_corner(v) ? 1 : 0;
    while (e != kNone)
    {
      used[e] = 1;
      const std::uint32_t w = edges[e][0] == v ? edges[e][1] : edges[e][0];
      const auto edge_index = static_cast<std::uint32_t>(c.vertices.size() - 1);
      const std::uint64_t key = edge_key(v, w);
      for (auto it = std::lower_bound(
             facet_edges.begin(), facet_edges.end(), std::make_pair(key, std::uint32_t(0)));
           it != facet_edges.end() && it->first == key;
           ++it)
      {
        const std::uint32_t f = it->second / 3, k = it->second % 3;
        facet_edge_slot_[it->second] = { id, edge_index, mesh.triangles[f][k] != v };
      }
      c.vertices.push_back(w);
      c.points.push_back(mesh.points[w]);
      c.s.push_back(c.s.back() + distance(c.points[c.points.size() - 2], c.points.back()));
      v = w;
      e = w == c.vertices.front() || is_end(w) ? kNone : next_edge(w);
    }
    c.closed = c.vertices.back() == c.vertices.front() && c.vertices.size() > 2 &&
      !is_corner(c.vertices.front());
    c.corner_ends += c.vertices.size() > 1 && is_corner(c.vertices.back()) ? 1 : 0;
    chains_.push_back(std::move(c));
  };
  // Lines from their ends first (ascending), then the loops from their lowest vertex.
  for (const auto& [v, e] : at)
  {
    if (!used[e] && is_end(v))
    {
      walk(v, e);
    }
  }
  for (const auto& [v, e] : at)
  {
    if (!used[e])
    {
      walk(v, e);
    }
  }
}

void BorderChains::build_index()
{
  std::vector<Vec3> midpoints;
  for (std::uint32_t c = 0; c < chains_.size(); ++c)
  {
    for (std::uint32_t e = 0; e + 1 < chains_[c].points.size(); ++e)
    {
      edge_ids_.push_back({ c, e });
      midpoints.push_back(0.5 * (chains_[c].points[e] + chains_[c].points[e + 1]));
      half_max_edge_ = std::max(half_max_edge_, 0.5 * (chains_[c].s[e + 1] - chains_[c].s[e]));
    }
  }
  if (!midpoints.empty())
  {
    index_ = std::make_unique<Index>(std::move(midpoints));
  }
}

std::size_t BorderChains::edge_at(const Chain& c, double s) const
{
  const auto it = std::upper_bound(c.s.begin(), c.s.end(), s);
  const auto e = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - c.s.begin() - 1, 0));
  return std::min(e, c.s.size() - 2);
}

Vec3 BorderChains::point(const ChainPosition& p) const
{
  const Chain& c = chains_[p.chain];
  const std::size_t e = edge_at(c, p.s);
  const double len = c.s[e + 1] - c.s[e];
  const double t = len > 0 ? std::clamp((p.s - c.s[e]) / len, 0.0, 1.0) : 0.0;
  return c.points[e] + t * (c.points[e + 1] - c.points[e]);
}

std::array<std::uint32_t, 2> BorderChains::edge_vertices(const ChainPosition& p) const
{
  const Chain& c = chains_[p.chain];
  const std::size_t e = edge_at(c, p.s);
  return { c.vertices[e], c.vertices[e + 1] };
}

Vec3 BorderChains::tangent(const ChainPosition& p) const
{
  const Chain& c = chains_[p.chain];
  const std::size_t e = edge_at(c, p.s);
  return normalized(c.points[e + 1] - c.points[e]);
}

ChainPosition BorderChains::on_facet_edge(std::uint32_t f, int k, double t) const
{
  const Slot& slot = facet_edge_slot_[3 * f + static_cast<std::uint32_t>(k)];
  if (slot.chain == kNone)
  {
    return {};
  }
  const Chain& c = chains_[slot.chain];
  const double u = std::clamp(slot.reversed ? 1.0 - t : t, 0.0, 1.0);
  return clamped({ slot.chain, c.s[slot.edge] + u * (c.s[slot.edge + 1] - c.s[slot.edge]) });
}

ChainPosition BorderChains::clamped(ChainPosition p) const
{
  if (p.valid() && !closed(p.chain) && end_margin_ > 0)
  {
    const double L = length(p.chain);
    const double m = std::min(end_margin_, 0.5 * L);
    p.s = std::clamp(p.s, m, L - m);
  }
  return p;
}

std::pair<double, double> BorderChains::closest_on_edge(const Chain& c,
  std::size_t e,
  const Vec3& x) const
{
  const Vec3 d = c.points[e + 1] - c.points[e];
  const double l2 = dot(d, d);
  const double t = l2 > 0 ? std::clamp(dot(x - c.points[e], d) / l2, 0.0, 1.0) : 0.0;
  return { squared_distance(x, c.points[e] + t * d), c.s[e] + t * (c.s[e + 1] - c.s[e]) };
}

void BorderChains::edges_near(const Vec3& x, double r, std::vector<std::uint32_t>& out) const
{
  out.clear();
  if (!index_)
  {
    return;
  }
  const double q[3] = { x.x, x.y, x.z };
  std::vector<std::pair<std::uint32_t, double>> hits;
  index_->tree.radiusSearch(q, r * r, hits, nanoflann::SearchParams(32, 0, false));
  for (const auto& h : hits)
  {
    out.push_back(h.first);
  }
  std::sort(out.begin(), out.end()); // a fixed order: ties go to the lowest edge
}

ChainPosition BorderChains::locate(const Vec3& x, double tol) const
{
  std::vector<std::uint32_t> near;
  edges_near(x, half_max_edge_ + tol, near);
  ChainPosition best;
  double best_d2 = tol * tol;
  for (std::uint32_t g : near)
  {
    const auto [d2, s] = closest_on_edge(chains_[edge_ids_[g][0]], edge_ids_[g][1], x);
    if (d2 <= best_d2 && (!best.valid() || d2 < best_d2))
    {
      best = { edge_ids_[g][0], s };
      best_d2 = d2;
    }
  }
  return best;
}

ChainPosition BorderChains::closest(const Vec3& x) const
{
  if (!index_)
  {
    return {};
  }
  const double q[3] = { x.x, x.y, x.z };
  std::uint32_t idx = 0;
  double d2 = 0;
  index_->tree.knnSearch(q, 1, &idx, &d2);
  return locate(x, std::sqrt(d2) + half_max_edge_);
}

ChainPosition BorderChains::closest_near(const ChainPosition& p,
  const Vec3& target,
  double window) const
{
  const Chain& c = chains_[p.chain];
  const std::size_t n = c.s.size() - 1; // edges
  const std::size_t e0 = edge_at(c, p.s);
  ChainPosition best = p;
  double best_d2 = squared_distance(point(p), target);
  const auto test = [&](std::size_t e)
  {
    const auto [d2, s] = closest_on_edge(c, e, target);
    if (d2 < best_d2)
    {
      best_d2 = d2;
      best.s = s;
    }
  };
  test(e0);
  // Forward, then backward, until the window is covered (at most once around a loop).
  double run = c.s[e0 + 1] - p.s;
  for (std::size_t k = 1, e = e0; k < n && run < window; ++k)
  {
    if (e + 1 == n && !c.closed)
    {
      break;
    }
    e = (e + 1) % n;
    test(e);
    run += c.s[e + 1] - c.s[e];
  }
  run = p.s - c.s[e0];
  for (std::size_t k = 1, e = e0; k < n && run < window; ++k)
  {
    if (e == 0 && !c.closed)
    {
      break;
    }
    e = (e + n - 1) % n;
    test(e);
    run += c.s[e + 1] - c.s[e];
  }
  return clamped(best);
}

ChainPosition BorderChains::moved(ChainPosition p, double ds) const
{
  const double L = length(p.chain);
  p.s += ds;
  if (closed(p.chain) && L > 0)
  {
    p.s = std::fmod(std::fmod(p.s, L) + L, L);
  }
  else
  {
    p.s = std::clamp(p.s, 0.0, L);
  }
  return clamped(p);
}

std::vector<std::uint64_t> border_edge_keys(const TriangleMesh& mesh)
{
  const FaceAdjacency adj = compute_face_adjacency(mesh);
  std::vector<std::uint64_t> keys;
  for (std::uint32_t f = 0; f < mesh.n_faces(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (adj.across(f, k) == kNone)
      {
        keys.push_back(edge_key(mesh.triangles[f][k], mesh.triangles[f][(k + 1) % 3]));
      }
    }
  }
  std::sort(keys.begin(), keys.end());
  return keys;
}

std::vector<std::array<std::uint32_t, 2>> free_border_edges(const TriangleMesh& piece_mesh,
  const std::vector<std::uint32_t>& vertex_to_parent,
  const std::vector<std::uint64_t>& s_border_keys)
{
  std::vector<std::array<std::uint32_t, 2>> out;
  for (std::uint64_t key : border_edge_keys(piece_mesh))
  {
    const std::uint32_t a = edge_key_first(key), b = edge_key_second(key);
    if (!std::binary_search(s_border_keys.begin(),
          s_border_keys.end(),
          edge_key(vertex_to_parent[a], vertex_to_parent[b])))
    {
      out.push_back({ a, b });
    }
  }
  return out;
}

} // namespace kcvt::detail
