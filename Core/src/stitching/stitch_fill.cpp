// Stitcher, the fallback for the gaps the connectors and strips did not close (DESIGN
// §8.6): pairs of leftover loops facing each other zipped cyclically, every other gap filled
// by the min-cost polygon DP without creating an existing edge again.
#include "stitching/stitch_detail.h"
#include "util/edge_key.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace kcvt::stitch_detail
{

namespace
{

//! The loops of \p rest that carry no edge of \p border_edges: the gaps to close.
std::vector<std::size_t> gap_loops(const Boundaries& rest,
  const std::set<std::uint64_t>& border_edges)
{
  std::vector<std::size_t> gaps;
  for (std::size_t li = 0; li < rest.loops.size(); ++li)
  {
    const auto& loop = rest.loops[li];
    bool on_border = false;
    for (std::size_t i = 0; i < loop.size() && !on_border; ++i)
    {
      on_border = border_edges.count(detail::edge_key(loop[i], loop[(i + 1) % loop.size()])) > 0;
    }
    if (!on_border)
    {
      gaps.push_back(li);
    }
  }
  return gaps;
}

//! Mean edge length of closed loop \p l.
double mean_edge(const std::vector<Vec3>& p, const std::vector<std::uint32_t>& l)
{
  double s = 0;
  for (std::size_t i = 0; i < l.size(); ++i)
  {
    s += distance(p[l[i]], p[l[(i + 1) % l.size()]]);
  }
  return s / static_cast<double>(l.size());
}

//! Mean over the vertices of \p a of the distance to the nearest vertex of \p b.
double one_way_gap(const std::vector<Vec3>& p,
  const std::vector<std::uint32_t>& a,
  const std::vector<std::uint32_t>& b)
{
  double s = 0;
  for (std::uint32_t u : a)
  {
    double d = std::numeric_limits<double>::infinity();
    for (std::uint32_t v : b)
    {
      d = std::min(d, distance(p[u], p[v]));
    }
    s += d;
  }
  return s / static_cast<double>(a.size());
}

//! gap[i * g + j]: symmetric mean gap between gap loops i and j when below
//! fallback_zip_gap times the larger mean edge (and both have 3 vertices or more),
//! infinity otherwise.
std::vector<double> gap_matrix(const std::vector<Vec3>& p,
  const Boundaries& rest,
  const std::vector<std::size_t>& gaps,
  double max_gap_in_edges)
{
  const std::size_t g = gaps.size();
  std::vector<double> gap(g * g, std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < g; ++i)
  {
    for (std::size_t j = i + 1; j < g; ++j)
    {
      const auto &a = rest.loops[gaps[i]], &b = rest.loops[gaps[j]];
      if (a.size() < 3 || b.size() < 3)
      {
        continue;
      }
      const double d = std::max(one_way_gap(p, a, b), one_way_gap(p, b, a));
      if (d < max_gap_in_edges * std::max(mean_edge(p, a), mean_edge(p, b)))
      {
        gap[i * g + j] = gap[j * g + i] = d;
      }
    }
  }
  return gap;
}

//! Index of the (first) smallest entry of row i of the g x g matrix \p gap.
std::size_t row_argmin(const std::vector<double>& gap, std::size_t g, std::size_t i)
{
  return static_cast<std::size_t>(std::min_element(gap.begin() + static_cast<std::ptrdiff_t>(i * g),
                                    gap.begin() + static_cast<std::ptrdiff_t>((i + 1) * g)) -
    (gap.begin() + static_cast<std::ptrdiff_t>(i * g)));
}

//! Two leftover loops facing each other across a gap of about one edge (a closed arc whose
//! loops did not match one to one): mutually nearest pairs are zipped cyclically (done[]).
void zip_facing_loops(StitchState& s,
  const Boundaries& rest,
  const std::vector<std::size_t>& gaps,
  EdgeSet& edges,
  std::vector<std::uint8_t>& done)
{
  Assembly& A = s.assembly;
  const std::size_t g = gaps.size();
  const std::vector<double> gap = gap_matrix(A.points, rest, gaps, s.params.fallback_zip_gap);
  for (std::size_t i = 0; i < g; ++i)
  {
    const std::size_t j = row_argmin(gap, g, i);
    if (j <= i || !(gap[i * g + j] < std::numeric_limits<double>::infinity()) || done[gaps[i]] ||
      done[gaps[j]])
    {
      continue;
    }
    if (row_argmin(gap, g, j) != i)
    {
      continue; // not mutual nearest
    }
    std::vector<Triangle> tris;
    cyclic_zip(A.points, rest.loops[gaps[i]], rest.loops[gaps[j]], s.params, &tris);
    for (const Triangle& t : tris)
    {
      edges.insert(t);
      A.add_face(t, A.vertex_piece[t[0]], StitchFaceKind::Fallback);
    }
    done[gaps[i]] = done[gaps[j]] = 1;
    ++s.result.n_fallback_zips;
  }
}

//! Fills gap loop \p loop by the polygon DP (reported when too large or impossible).
void fill_gap(StitchState& s, const std::vector<std::uint32_t>& loop, EdgeSet& edges)
{
  Assembly& A = s.assembly;
  StitchResult& R = s.result;
  if (loop.size() > s.params.fill_max_loop_size)
  {
    R.validation.messages.push_back(
      "gap of " + std::to_string(loop.size()) + " edges too large to fill");
    return;
  }
  auto exists = [&](std::uint32_t u, std::uint32_t v) { return edges.contains(u, v); };
  std::vector<std::uint32_t> rev(loop.rbegin(), loop.rend());
  const std::vector<Triangle> fill = triangulate_polygon(A.points, rev, s.params.gamma, exists);
  if (fill.empty())
  {
    R.validation.messages.push_back(
      "gap of " + std::to_string(loop.size()) + " edges has no admissible fill");
    return;
  }
  for (const Triangle& t : fill)
  {
    edges.insert(t);
    A.add_face(t, A.vertex_piece[t[0]], StitchFaceKind::Fallback);
  }
  ++R.n_fallback_holes;
}

} // namespace

void fill_remaining_gaps(StitchState& s)
{
  if (!s.params.fill_remaining_holes)
  {
    return;
  }
  report_progress(s.params.progress, 0.6, "stitch: fallback fill");
  const Boundaries rest = boundary_loops(s.assembly);
  EdgeSet edges(s.assembly.triangles);
  const std::vector<std::size_t> gaps = gap_loops(rest, s.border_edges);
  std::vector<std::uint8_t> done(rest.loops.size(), 0);
  if (gaps.size() >= 2 && gaps.size() <= s.params.fallback_zip_max_gaps)
  {
    zip_facing_loops(s, rest, gaps, edges, done);
  }
  for (std::size_t li : gaps)
  {
    if (!done[li])
    {
      fill_gap(s, rest.loops[li], edges);
    }
  }
}

} // namespace kcvt::stitch_detail
