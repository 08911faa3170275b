// Stitcher, the connectors (DESIGN §8.2): at every junction, one polygon over a vertex of
// each piece around it, chosen among the candidates near the junction by its min-cost
// triangulation plus the greedy look-ahead of the strips that will leave it along the arcs.
#include "stitching/stitch_detail.h"
#include "util/edge_key.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kcvt::stitch_detail
{

namespace
{

//! Up to \p len vertices of v's loop starting at v, forward or backward.
std::vector<std::uint32_t> walk(const Boundaries& b, std::uint32_t v, std::size_t len, bool forward)
{
  const auto& loop = b.loops[b.loop_of[v]];
  const std::size_t n = loop.size();
  std::size_t i = b.pos_in_loop[v];
  std::vector<std::uint32_t> r;
  for (std::size_t k = 0; k < std::min(len, n); ++k)
  {
    r.push_back(loop[i]);
    i = forward ? (i + 1) % n : (i + n - 1) % n;
  }
  return r;
}

//! The arcs every boundary loop runs along (sorted).
class LoopArcs
{
public:
  explicit LoopArcs(const Boundaries& b)
    : arcs_(b.loops.size())
  {
    for (std::size_t li = 0; li < b.loops.size(); ++li)
    {
      for (std::uint32_t v : b.loops[li])
      {
        arcs_[li].push_back(b.arc_of[v]);
      }
      std::sort(arcs_[li].begin(), arcs_[li].end());
      arcs_[li].erase(std::unique(arcs_[li].begin(), arcs_[li].end()), arcs_[li].end());
    }
  }
  bool has(std::uint32_t li, std::uint32_t arc) const
  {
    return std::binary_search(arcs_[li].begin(), arcs_[li].end(), arc);
  }

private:
  std::vector<std::vector<std::uint32_t>> arcs_;
};

//! The wedges of one junction that have candidate vertices, with their candidates.
struct ConnectorCandidates
{
  std::vector<Wedge> wedges;
  std::vector<std::vector<std::uint32_t>> vertices;
};

//! Boundary vertices of w's piece labelled with either arc of the wedge, sorted; those on
//! loops that run along both arcs when there are any.
std::vector<std::uint32_t> wedge_candidates(const StitchState& s,
  const LoopArcs& loop_arcs,
  const Wedge& w)
{
  const Boundaries& B = s.boundaries;
  std::vector<std::uint32_t> c;
  for (std::uint32_t arc : { w.arc_cw, w.arc_ccw })
  {
    if (arc == kNone)
    {
      continue;
    }
    const auto& av = B.arc_vertices[2 * arc + arc_side(s.segments, arc, w.label)];
    for (std::uint32_t v : av)
    {
      if (s.assembly.vertex_piece[v] == w.label)
      {
        c.push_back(v);
      }
    }
  }
  std::sort(c.begin(), c.end());
  c.erase(std::unique(c.begin(), c.end()), c.end());
  // Prefer loops that run along both arcs of the wedge (the loop turning around J):
  // a tiny spurious loop near J would cut the main loop inconsistently.
  if (w.arc_cw != kNone && w.arc_ccw != kNone && w.arc_cw != w.arc_ccw)
  {
    std::vector<std::uint32_t> both;
    for (std::uint32_t v : c)
    {
      if (loop_arcs.has(B.loop_of[v], w.arc_cw) && loop_arcs.has(B.loop_of[v], w.arc_ccw))
      {
        both.push_back(v);
      }
    }
    if (!both.empty())
    {
      c = std::move(both);
    }
  }
  return c;
}

ConnectorCandidates junction_candidates(const StitchState& s,
  const LoopArcs& loop_arcs,
  const JunctionWedges& jw)
{
  ConnectorCandidates cc;
  for (const Wedge& w : jw.wedges)
  {
    std::vector<std::uint32_t> c = wedge_candidates(s, loop_arcs, w);
    if (!c.empty())
    {
      cc.wedges.push_back(w);
      cc.vertices.push_back(std::move(c));
    }
  }
  return cc;
}

//! Candidates per further region: n_alpha, lowered while the polygons to score
//! (n_alpha^(n-1) * n_first) exceed connector_max_candidates.
std::size_t candidates_per_region(const StitchParams& P, std::size_t n)
{
  std::size_t n_alpha = static_cast<std::size_t>(std::max(1, P.n_alpha));
  while (n > 2 &&
    std::pow(static_cast<double>(n_alpha), static_cast<double>(n - 1)) * P.n_first >
      P.connector_max_candidates &&
    n_alpha > 1)
  {
    --n_alpha;
  }
  return n_alpha;
}

//! Cost of connector polygon \p poly: its min-cost triangulation plus, for every pair of
//! consecutive wedges across an interior arc, the greedy look-ahead of the strip along it
//! (stopped once the cost reaches \p best).
double connector_cost(const StitchState& s,
  const std::vector<Wedge>& ws,
  const std::vector<std::uint32_t>& poly,
  bool border,
  double best)
{
  const StitchParams& P = s.params;
  const std::vector<Vec3>& points = s.assembly.points;
  const std::size_t n = poly.size();
  double c = 0;
  for (const Triangle& t : triangulate_polygon_min_cost(points, poly, P.gamma))
  {
    c += tri_cost(points[t[0]], points[t[1]], points[t[2]], P.gamma);
  }
  const std::size_t n_pairs = border ? n - 1 : n;
  for (std::size_t k = 0; k < n_pairs && c < best; ++k)
  {
    const std::size_t k1 = (k + 1) % n;
    if (ws[k].arc_ccw != ws[k1].arc_cw || !is_interior_arc(s.segments, ws[k].arc_ccw))
    {
      continue;
    }
    const std::size_t len = static_cast<std::size_t>(P.n_beta) + 1;
    c += greedy_lookahead(points,
      walk(s.boundaries, poly[k], len, false),
      walk(s.boundaries, poly[k1], len, true),
      P.n_beta,
      P.gamma);
  }
  return c;
}

//! Advances the odometer \p idx over the candidate lists near[1..n-1]; false when done.
bool next_combination(std::vector<std::size_t>& idx,
  const std::vector<std::vector<std::uint32_t>>& near)
{
  const std::size_t n = idx.size();
  std::size_t k = 1;
  while (k < n && ++idx[k] == near[k].size())
  {
    idx[k] = 0;
    ++k;
  }
  return k < n;
}

//! The cheapest connector polygon: for each of the n_first candidates of the first wedge
//! nearest to J, every combination of the candidates of the other wedges nearest to it
//! (polygons with a repeated vertex skipped). Empty when none.
std::vector<std::uint32_t> best_connector(const StitchState& s,
  const ConnectorCandidates& cc,
  const Vec3& J,
  bool border)
{
  const StitchParams& P = s.params;
  const std::vector<Vec3>& points = s.assembly.points;
  const std::size_t n = cc.wedges.size();
  const std::size_t n_alpha = candidates_per_region(P, n);
  double best = std::numeric_limits<double>::infinity();
  std::vector<std::uint32_t> best_poly;
  for (std::uint32_t p0 :
    nearest_vertices(points, cc.vertices[0], J, static_cast<std::size_t>(std::max(1, P.n_first))))
  {
    std::vector<std::vector<std::uint32_t>> near(n);
    near[0] = { p0 };
    for (std::size_t k = 1; k < n; ++k)
    {
      near[k] = nearest_vertices(points, cc.vertices[k], points[p0], n_alpha);
    }
    std::vector<std::size_t> idx(n, 0);
    do
    {
      std::vector<std::uint32_t> poly(n);
      for (std::size_t k = 0; k < n; ++k)
      {
        poly[k] = near[k][idx[k]];
      }
      std::vector<std::uint32_t> sorted = poly;
      std::sort(sorted.begin(), sorted.end());
      if (std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end())
      {
        const double c = connector_cost(s, cc.wedges, poly, border, best);
        if (c < best)
        {
          best = c;
          best_poly = poly;
        }
      }
    } while (next_combination(idx, near));
  }
  return best_poly;
}

} // namespace

void build_connectors(StitchState& s)
{
  report_progress(s.params.progress, 0.2, "stitch: connectors");
  Assembly& A = s.assembly;
  const Boundaries& B = s.boundaries;
  s.marks.assign(B.loops.size(), {});
  const LoopArcs loop_arcs(B);
  for (std::size_t ji = 0; ji < s.wedges.size(); ++ji)
  {
    const ConnectorCandidates cc = junction_candidates(s, loop_arcs, s.wedges[ji]);
    const std::size_t n = cc.wedges.size();
    const bool border = s.wedges[ji].on_border;
    if (n < 2 || (n == 2 && !border))
    {
      continue;
    }
    const std::vector<std::uint32_t> poly =
      best_connector(s, cc, s.segments.junctions[ji].position, border);
    if (poly.empty())
    {
      continue;
    }
    ++s.result.n_connectors;
    for (std::size_t k = 0; k < n; ++k)
    {
      const std::uint32_t v = poly[k];
      s.marks[B.loop_of[v]].push_back(
        { B.pos_in_loop[v], cc.wedges[k].arc_ccw, cc.wedges[k].arc_cw });
    }
    for (const Triangle& t : triangulate_polygon_min_cost(A.points, poly, s.params.gamma))
    {
      A.add_face(t, cc.wedges[0].label, StitchFaceKind::Connector);
    }
    if (border)
    {
      s.border_edges.insert(detail::edge_key(poly[n - 1], poly[0]));
    }
  }
}

} // namespace kcvt::stitch_detail
