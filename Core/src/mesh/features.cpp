// Sharp creases, corners and feature polylines (features.h, DESIGN §21).
#include "kcvt/features.h"

#include "kcvt/errors.h"
#include "kcvt/topology.h"
#include "mesh/half_edges.h"
#include "util/constants.h"
#include "util/edge_key.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <map>
#include <string>

namespace kcvt
{

namespace
{

using detail::HalfEdge;
using detail::same_edge;

// Angle between u and v in degrees; atan2 stays accurate near 0 and 180.
double angle_deg(const Vec3& u, const Vec3& v)
{
  return std::atan2(norm(cross(u, v)), dot(u, v)) * detail::kDegreesPerRadian;
}

// Unit normal of face f, zero when the face is degenerate (half_edges.h): such a face's
// normal is noise, so it makes no edge sharp.
Vec3 reliable_normal(const TriangleMesh& mesh, std::size_t f)
{
  return detail::is_degenerate_face(mesh, f) ? Vec3{} : face_normal(mesh, f);
}

// Step 1: border and sharp edges, from runs of equal edges in the sorted half-edges.
void classify_edges(const TriangleMesh& mesh, double angle, FeatureSet& out)
{
  const std::vector<HalfEdge> half = detail::sorted_half_edges(mesh);
  std::vector<Vec3> normals(mesh.n_faces());
  for (std::size_t f = 0; f < mesh.n_faces(); ++f)
  {
    normals[f] = reliable_normal(mesh, f);
  }
  for (std::size_t i = 0; i < half.size();)
  {
    std::size_t j = i + 1;
    while (j < half.size() && same_edge(half[j], half[i]))
    {
      ++j;
    }
    if (j - i == 1)
    {
      out.border_edges.push_back({ half[i].lo, half[i].hi });
    }
    else if (j - i == 2 && angle > 0)
    {
      const Vec3& n0 = normals[half[i].face];
      // Consistently oriented faces traverse the edge in opposite directions.
      const Vec3 n1 = half[i].forward != half[i + 1].forward ? normals[half[i + 1].face]
                                                             : -normals[half[i + 1].face];
      if (squared_norm(n0) > 0 && squared_norm(n1) > 0 && angle_deg(n0, n1) > angle)
      {
        out.sharp_edges.push_back({ half[i].lo, half[i].hi });
      }
    }
    i = j;
  }
}

// Sharp-edge adjacency: the other end of each sharp edge, per vertex, ascending.
struct FeatureGraph
{
  std::vector<std::uint32_t> offsets; // per vertex, into ends / edge_of
  std::vector<std::uint32_t> ends;    // neighbour along a sharp edge
  std::vector<std::uint32_t> edge_of; // index into sharp_edges
  std::uint32_t begin(std::uint32_t v) const { return offsets[v]; }
  std::uint32_t end(std::uint32_t v) const { return offsets[v + 1]; }
};

FeatureGraph build_graph(std::size_t n_vertices, const std::vector<MeshEdge>& edges)
{
  FeatureGraph g;
  g.offsets.assign(n_vertices + 1, 0);
  for (const MeshEdge& e : edges)
  {
    ++g.offsets[e[0] + 1];
    ++g.offsets[e[1] + 1];
  }
  for (std::size_t v = 0; v < n_vertices; ++v)
  {
    g.offsets[v + 1] += g.offsets[v];
  }
  g.ends.resize(2 * edges.size());
  g.edge_of.resize(2 * edges.size());
  std::vector<std::uint32_t> fill(g.offsets.begin(), g.offsets.end() - 1);
  // Edges are sorted, so each vertex's entries come out with ascending neighbours: the
  // entries of v are first the edges (u, v), u < v, in order of u, then (v, w) by w.
  for (std::uint32_t e = 0; e < edges.size(); ++e)
  {
    for (int s = 0; s < 2; ++s)
    {
      const std::uint32_t v = edges[e][s], w = edges[e][1 - s];
      g.ends[fill[v]] = w;
      g.edge_of[fill[v]++] = e;
    }
  }
  return g;
}

// Step 2: corners, from the feature valence and the turn of the line.
void find_corners(const TriangleMesh& mesh, const FeatureGraph& g, double angle, FeatureSet& out)
{
  const auto nv = static_cast<std::uint32_t>(mesh.n_vertices());
  out.valence.assign(nv, 0);
  for (std::uint32_t v = 0; v < nv; ++v)
  {
    const std::uint32_t valence = g.end(v) - g.begin(v);
    out.valence[v] = valence;
    if (valence == 0)
    {
      continue;
    }
    bool corner = valence != 2;
    if (!corner)
    {
      const Vec3 in = mesh.points[v] - mesh.points[g.ends[g.begin(v)]];
      const Vec3 on = mesh.points[g.ends[g.begin(v) + 1]] - mesh.points[v];
      corner = angle_deg(in, on) > angle;
    }
    if (corner)
    {
      out.corners.push_back(v);
    }
  }
}

// Step 3: chains. From vertex `start` along the sharp edge at graph slot `slot`, until a
// corner (or back at the start of a loop).
FeaturePolyline walk(const FeatureGraph& g,
  const std::vector<char>& is_corner,
  std::vector<char>& visited,
  std::uint32_t start,
  std::uint32_t slot)
{
  FeaturePolyline line;
  line.vertices.push_back(start);
  while (true)
  {
    visited[g.edge_of[slot]] = 1;
    const std::uint32_t w = g.ends[slot];
    line.vertices.push_back(w);
    if (is_corner[w] || w == start)
    {
      break;
    }
    // w has valence 2 and is not a corner: leave by its other edge.
    const std::uint32_t s0 = g.begin(w);
    const std::uint32_t came = g.edge_of[slot];
    slot = g.edge_of[s0] == came ? s0 + 1 : s0;
    if (visited[g.edge_of[slot]])
    {
      break; // cannot happen on a valence-2 chain; kept as a guard
    }
  }
  return line;
}

void chain_polylines(std::size_t n_vertices, const FeatureGraph& g, FeatureSet& out)
{
  std::vector<char> is_corner(n_vertices, 0), visited(out.sharp_edges.size(), 0);
  for (std::uint32_t c : out.corners)
  {
    is_corner[c] = 1;
  }
  for (std::uint32_t c : out.corners)
  {
    for (std::uint32_t s = g.begin(c); s < g.end(c); ++s)
    {
      if (!visited[g.edge_of[s]])
      {
        out.polylines.push_back(walk(g, is_corner, visited, c, s));
      }
    }
  }
  // What is left are loops of valence-2 vertices; sharp_edges is sorted by its lower
  // vertex, so the first unvisited edge starts at the loop's lowest vertex and goes to
  // its lower neighbour.
  for (std::uint32_t e = 0; e < out.sharp_edges.size(); ++e)
  {
    if (visited[e])
    {
      continue;
    }
    const std::uint32_t v = out.sharp_edges[e][0];
    const std::uint32_t slot =
      g.ends[g.begin(v)] == out.sharp_edges[e][1] ? g.begin(v) : g.begin(v) + 1;
    FeaturePolyline loop = walk(g, is_corner, visited, v, slot);
    loop.closed = true;
    out.polylines.push_back(std::move(loop));
  }
}

} // namespace

FeatureSet features_from_edges(const TriangleMesh& mesh,
  std::vector<MeshEdge> edges,
  double turn_angle_deg)
{
  require_valid_input(mesh, "features_from_edges");
  require_feature_indices(mesh, edges, {}, "features_from_edges");
  for (MeshEdge& e : edges)
  {
    e = { std::min(e[0], e[1]), std::max(e[0], e[1]) };
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  edges.erase(
    std::remove_if(edges.begin(), edges.end(), [](const MeshEdge& e) { return e[0] == e[1]; }),
    edges.end());
  FeatureSet out;
  classify_edges(mesh, 180, out); // the border edges (and no sharp edge at 180 degrees)
  out.sharp_edges = std::move(edges);
  const FeatureGraph graph = build_graph(mesh.n_vertices(), out.sharp_edges);
  find_corners(mesh, graph, turn_angle_deg, out);
  chain_polylines(mesh.n_vertices(), graph, out);
  return out;
}

FeatureSet detect_features(const TriangleMesh& mesh, const FeatureParams& params)
{
  require_valid_input(mesh, "detect_features");
  const double angle = params.feature_angle_deg;
  if (!(angle >= 0 && angle <= 180))
  {
    throw InvalidInput(
      "detect_features: feature_angle_deg must be in [0, 180], not " + std::to_string(angle));
  }
  FeatureSet out;
  classify_edges(mesh, angle, out);
  const FeatureGraph graph = build_graph(mesh.n_vertices(), out.sharp_edges);
  find_corners(mesh, graph, angle, out);
  chain_polylines(mesh.n_vertices(), graph, out);
  return out;
}

namespace
{

// Items by the grid cell of a point (cells as large as the largest search radius, so what
// is within it of a point is in the 27 cells around).
template <class T>
class CellGrid
{
public:
  explicit CellGrid(double cell)
    : cell_(cell)
  {
  }
  void insert(const Vec3& p, const T& item) { cells_[key(p)].push_back(item); }
  //! Whether \p pred holds for an item of the 27 cells around p.
  template <class Pred>
  bool any_near(const Vec3& p, Pred&& pred) const
  {
    const std::array<std::int64_t, 3> c = key(p);
    for (std::int64_t dx = -1; dx <= 1; ++dx)
    {
      for (std::int64_t dy = -1; dy <= 1; ++dy)
      {
        for (std::int64_t dz = -1; dz <= 1; ++dz)
        {
          const auto it = cells_.find({ c[0] + dx, c[1] + dy, c[2] + dz });
          if (it != cells_.end() && std::any_of(it->second.begin(), it->second.end(), pred))
          {
            return true;
          }
        }
      }
    }
    return false;
  }

private:
  std::array<std::int64_t, 3> key(const Vec3& p) const
  {
    return { static_cast<std::int64_t>(std::floor(p.x / cell_)),
      static_cast<std::int64_t>(std::floor(p.y / cell_)),
      static_cast<std::int64_t>(std::floor(p.z / cell_)) };
  }
  double cell_;
  std::map<std::array<std::int64_t, 3>, std::vector<T>> cells_;
};

double segment_distance(const Vec3& p, const Vec3& a, const Vec3& b)
{
  const Vec3 d = b - a;
  const double l2 = dot(d, d);
  const double t = l2 > 0 ? std::clamp(dot(p - a, d) / l2, 0.0, 1.0) : 0.0;
  return distance(p, a + t * d);
}

} // namespace

std::vector<MeshEdge> thin_feature_lines(const TriangleMesh& mesh,
  const FeatureSet& features,
  const std::vector<double>& spacing,
  double factor,
  double end_factor)
{
  end_factor = std::max(end_factor, factor);
  const std::vector<FeaturePolyline>& lines = features.polylines;
  std::vector<double> length(lines.size(), 0.0);
  double cell = 0;
  for (std::size_t l = 0; l < lines.size(); ++l)
  {
    const std::vector<std::uint32_t>& v = lines[l].vertices;
    for (std::size_t k = 0; k + 1 < v.size(); ++k)
    {
      const double e = distance(mesh.points[v[k]], mesh.points[v[k + 1]]);
      length[l] += e;
      cell = std::max(cell, end_factor * std::max(spacing[v[k]], spacing[v[k + 1]]) + e);
    }
  }
  std::vector<std::size_t> order(lines.size());
  for (std::size_t l = 0; l < order.size(); ++l)
  {
    order[l] = l;
  }
  std::stable_sort(order.begin(),
    order.end(),
    [&](std::size_t a, std::size_t b) { return length[a] > length[b]; });
  if (!(cell > 0))
  {
    return features.sharp_edges;
  }
  // The kept edges by the grid cell of their midpoint (cells as large as a search radius
  // plus an edge).
  struct Kept
  {
    std::uint32_t a, b;
    std::size_t line;
  };
  CellGrid<Kept> grid(cell);
  const auto shared_vertex_near = [&](std::size_t l0, std::size_t l1, const Vec3& p, double r)
  {
    for (std::uint32_t u : lines[l0].vertices)
    {
      if (squared_distance(mesh.points[u], p) < r * r &&
        std::find(lines[l1].vertices.begin(), lines[l1].vertices.end(), u) !=
          lines[l1].vertices.end())
      {
        return true;
      }
    }
    return false;
  };
  // Whether p is closer than r to an edge kept before of another line than l, other than
  // near a vertex the two share.
  const auto near_kept = [&](std::size_t l, const Vec3& p, double r)
  {
    return grid.any_near(p,
      [&](const Kept& e)
      {
        return segment_distance(p, mesh.points[e.a], mesh.points[e.b]) < r &&
          !shared_vertex_near(l, e.line, p, r);
      });
  };
  std::vector<MeshEdge> kept;
  for (std::size_t l : order)
  {
    const std::vector<std::uint32_t>& v = lines[l].vertices;
    const std::size_t n = v.size() > 0 ? v.size() - 1 : 0;
    std::vector<char> keep(n, 0);
    for (std::size_t k = 0; k < n; ++k)
    {
      const Vec3 mid = 0.5 * (mesh.points[v[k]] + mesh.points[v[k + 1]]);
      keep[k] = near_kept(l, mid, factor * std::min(spacing[v[k]], spacing[v[k + 1]])) ? 0 : 1;
    }
    // An end the thinning made (a kept edge next to a dropped one) is a new line end: it goes
    // back until its vertex is end_factor spacings from the other lines.
    for (bool changed = true; changed;)
    {
      changed = false;
      for (std::size_t k = 0; k < n; ++k)
      {
        if (!keep[k])
        {
          continue;
        }
        const bool cut_before = k > 0 ? !keep[k - 1] : lines[l].closed && !keep[n - 1];
        const bool cut_after = k + 1 < n ? !keep[k + 1] : lines[l].closed && !keep[0];
        const auto too_close = [&](std::uint32_t u)
        { return near_kept(l, mesh.points[u], end_factor * spacing[u]); };
        if ((cut_before && too_close(v[k])) || (cut_after && too_close(v[k + 1])))
        {
          keep[k] = 0;
          changed = true;
        }
      }
    }
    std::vector<Kept> mine; // into the grid after the whole line: a line never meets itself
    for (std::size_t k = 0; k < n; ++k)
    {
      if (keep[k])
      {
        mine.push_back({ v[k], v[k + 1], l });
      }
    }
    for (const Kept& e : mine)
    {
      grid.insert(0.5 * (mesh.points[e.a] + mesh.points[e.b]), e);
      kept.push_back({ std::min(e.a, e.b), std::max(e.a, e.b) });
    }
  }
  std::sort(kept.begin(), kept.end());
  return kept;
}

FeatureSet drop_short_lines(const TriangleMesh& mesh,
  const FeatureSet& features,
  const std::vector<double>& spacing,
  double min_spacings,
  double turn_angle_deg)
{
  std::vector<MeshEdge> kept;
  for (const FeaturePolyline& line : features.polylines)
  {
    const std::vector<std::uint32_t>& v = line.vertices;
    double length = 0, h = 0;
    for (std::size_t k = 0; k < v.size(); ++k)
    {
      h += spacing[v[k]];
      length += k + 1 < v.size() ? distance(mesh.points[v[k]], mesh.points[v[k + 1]]) : 0.0;
    }
    h /= static_cast<double>(std::max<std::size_t>(v.size(), 1));
    if (length < min_spacings * h)
    {
      continue;
    }
    for (std::size_t k = 0; k + 1 < v.size(); ++k)
    {
      kept.push_back({ std::min(v[k], v[k + 1]), std::max(v[k], v[k + 1]) });
    }
  }
  FeatureSet out = features_from_edges(mesh, std::move(kept), turn_angle_deg);
  add_corners(out, features.corners);
  return out;
}

void add_corners(FeatureSet& f, const std::vector<std::uint32_t>& corners)
{
  for (std::uint32_t c : corners)
  {
    if (f.valence[c] > 0)
    {
      f.corners.push_back(c);
    }
  }
  std::sort(f.corners.begin(), f.corners.end());
  f.corners.erase(std::unique(f.corners.begin(), f.corners.end()), f.corners.end());
}

namespace
{

// Greedy thinning: \p order is taken in turn, a vertex kept unless one kept before it (the
// vertices of \p kept first) is closer than \p factor times the smaller spacing of the two.
// Returns kept plus the vertices of order kept, ascending.
std::vector<std::uint32_t> thin_in_order(const TriangleMesh& mesh,
  std::vector<std::uint32_t> kept,
  const std::vector<std::uint32_t>& order,
  const std::vector<double>& spacing,
  double factor)
{
  double cell = 0;
  for (std::uint32_t v : kept)
  {
    cell = std::max(cell, factor * spacing[v]);
  }
  for (std::uint32_t v : order)
  {
    cell = std::max(cell, factor * spacing[v]);
  }
  if (!(cell > 0))
  {
    kept.insert(kept.end(), order.begin(), order.end());
    std::sort(kept.begin(), kept.end());
    return kept;
  }
  // The kept vertices in a grid of cells of the largest radius.
  CellGrid<std::uint32_t> grid(cell);
  for (std::uint32_t v : kept)
  {
    grid.insert(mesh.points[v], v);
  }
  for (std::uint32_t v : order)
  {
    const Vec3& p = mesh.points[v];
    const bool close = grid.any_near(p,
      [&](std::uint32_t w)
      {
        const double r = factor * std::min(spacing[v], spacing[w]);
        return squared_distance(p, mesh.points[w]) < r * r;
      });
    if (!close)
    {
      kept.push_back(v);
      grid.insert(p, v);
    }
  }
  std::sort(kept.begin(), kept.end());
  return kept;
}

} // namespace

std::vector<std::uint32_t> thin_corners(const TriangleMesh& mesh,
  const FeatureSet& features,
  const std::vector<double>& spacing,
  double factor)
{
  std::vector<std::uint32_t> order = features.corners;
  std::stable_sort(order.begin(),
    order.end(),
    [&](std::uint32_t a, std::uint32_t b) { return features.valence[a] > features.valence[b]; });
  return thin_in_order(mesh, {}, order, spacing, factor);
}

std::vector<std::uint32_t> add_line_knots(const TriangleMesh& mesh,
  const FeatureSet& features,
  const std::vector<double>& spacing,
  double factor,
  double min_turn_deg,
  const std::vector<MeshEdge>& other_creases)
{
  struct Knot
  {
    double turn;
    std::uint32_t vertex;
    int line;
  };
  std::vector<Knot> knots;
  for (std::size_t l = 0; l < features.polylines.size(); ++l)
  {
    const FeaturePolyline& line = features.polylines[l];
    const std::vector<std::uint32_t>& v = line.vertices;
    const std::size_t n = v.size();
    if (n < 3)
    {
      continue;
    }
    // Arc length along the line, and its bends: the vertices where it turns, other than the
    // ends of an open line (corners, whose vertices the output has too).
    std::vector<double> at(n, 0.0);
    for (std::size_t i = 1; i < n; ++i)
    {
      at[i] = at[i - 1] + distance(mesh.points[v[i - 1]], mesh.points[v[i]]);
    }
    const double length = at[n - 1];
    std::vector<std::pair<std::size_t, double>> bends; // (index, turn)
    for (std::size_t i = line.closed ? 0 : 1; i + 1 < n; ++i)
    {
      const std::uint32_t prev = i == 0 ? v[n - 2] : v[i - 1];
      const double turn =
        angle_deg(mesh.points[v[i]] - mesh.points[prev], mesh.points[v[i + 1]] - mesh.points[v[i]]);
      if (turn > min_turn_deg)
      {
        bends.push_back({ i, turn });
      }
    }
    // A bend is a knot when the bends (or ends) next to it along the line are at least the
    // radius away: the output's spacing resolves it. Where the line bends more often (a
    // finely tessellated arc, a scan's noise), its bends are the arc's own sampling, which
    // the 1D CVT of the line follows with the arc's own chord error.
    for (std::size_t k = 0; k < bends.size(); ++k)
    {
      const std::size_t i = bends[k].first;
      const double r = factor * spacing[v[i]];
      double before = 0, after = 0;
      if (line.closed)
      {
        const std::size_t m = bends.size();
        const double a = at[bends[(k + m - 1) % m].first], b = at[bends[(k + 1) % m].first];
        before = m == 1 ? length : std::fmod(at[i] - a + length, length);
        after = m == 1 ? length : std::fmod(b - at[i] + length, length);
      }
      else
      {
        before = at[i] - (k > 0 ? at[bends[k - 1].first] : 0.0);
        after = (k + 1 < bends.size() ? at[bends[k + 1].first] : length) - at[i];
      }
      if (before >= r && after >= r)
      {
        knots.push_back({ bends[k].second, v[i], static_cast<int>(l) });
      }
    }
  }
  // A knot closer than the radius to another line, or to another of other_creases, is none:
  // the seeds of two lines that close must be free to stagger along them (two fixed vertices
  // facing each other across the strip make a needle, which the clean-up collapses, taking
  // one line's vertex), and creases that close together are facets finer than the spacing.
  double cell = 0;
  std::vector<std::pair<MeshEdge, int>> edges; // (edge, line; -1: of no kept line)
  const auto add_edge = [&](std::uint32_t a, std::uint32_t b, int line)
  {
    edges.push_back({ { a, b }, line });
    cell = std::max(
      cell, factor * std::max(spacing[a], spacing[b]) + distance(mesh.points[a], mesh.points[b]));
  };
  std::vector<std::uint64_t> kept_keys;
  for (std::size_t l = 0; l < features.polylines.size(); ++l)
  {
    const std::vector<std::uint32_t>& v = features.polylines[l].vertices;
    for (std::size_t k = 0; k + 1 < v.size(); ++k)
    {
      add_edge(v[k], v[k + 1], static_cast<int>(l));
      kept_keys.push_back(detail::edge_key(v[k], v[k + 1]));
    }
  }
  std::sort(kept_keys.begin(), kept_keys.end());
  for (const MeshEdge& e : other_creases)
  {
    if (!std::binary_search(kept_keys.begin(), kept_keys.end(), detail::edge_key(e[0], e[1])))
    {
      add_edge(e[0], e[1], -1);
    }
  }
  if (cell > 0)
  {
    CellGrid<std::size_t> grid(cell); // edges by their midpoint
    for (std::size_t e = 0; e < edges.size(); ++e)
    {
      const MeshEdge& ab = edges[e].first;
      grid.insert(0.5 * (mesh.points[ab[0]] + mesh.points[ab[1]]), e);
    }
    knots.erase(std::remove_if(knots.begin(),
                  knots.end(),
                  [&](const Knot& k)
                  {
                    const Vec3& p = mesh.points[k.vertex];
                    return grid.any_near(p,
                      [&](std::size_t e)
                      {
                        const MeshEdge& ab = edges[e].first;
                        return edges[e].second != k.line &&
                          segment_distance(p, mesh.points[ab[0]], mesh.points[ab[1]]) <
                          factor * spacing[k.vertex];
                      });
                  }),
      knots.end());
  }
  std::sort(knots.begin(),
    knots.end(),
    [](const Knot& a, const Knot& b)
    { return a.turn != b.turn ? a.turn > b.turn : a.vertex < b.vertex; });
  std::vector<std::uint32_t> order;
  for (const Knot& k : knots)
  {
    order.push_back(k.vertex);
  }
  // Thinned against the corners and each other: only knots of one line (where it comes back
  // near itself) can still be that close, a knot near another line being none already.
  const std::vector<std::uint32_t> all =
    thin_in_order(mesh, features.corners, order, spacing, factor);
  std::vector<std::uint32_t> kept;
  std::set_difference(all.begin(),
    all.end(),
    features.corners.begin(),
    features.corners.end(),
    std::back_inserter(kept));
  return kept;
}

void require_feature_indices(const TriangleMesh& mesh,
  const std::vector<MeshEdge>& edges,
  const std::vector<std::uint32_t>& corners,
  const std::string& what)
{
  const std::size_t n = mesh.n_vertices();
  const auto refuse = [&](const char* kind, std::size_t i, std::uint32_t v)
  {
    throw InvalidInput(what + ": " + kind + " " + std::to_string(i) + " refers to vertex " +
      std::to_string(v) + ", the mesh has " + std::to_string(n) + " vertices");
  };
  for (std::size_t i = 0; i < edges.size(); ++i)
  {
    for (std::uint32_t v : edges[i])
    {
      if (v >= n)
      {
        refuse("feature edge", i, v);
      }
    }
  }
  for (std::size_t i = 0; i < corners.size(); ++i)
  {
    if (corners[i] >= n)
    {
      refuse("corner", i, corners[i]);
    }
  }
}

} // namespace kcvt
