// Stitcher, part 5: the fallback for gaps the strips did not close (pairs of leftover
// loops zipped cyclically, the rest filled by the min-cost polygon DP without creating an
// existing edge again) and the explicit validation of the result (DESIGN §8.6-8.7).
#include "stitching/stitch_detail.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <unordered_set>

namespace kcvt::stitch_detail
{

namespace
{
std::uint64_t ukey(std::uint32_t u, std::uint32_t v)
{
  return (static_cast<std::uint64_t>(std::min(u, v)) << 32) | std::max(u, v);
}
} // namespace

void fill_remaining_gaps(Assembly& A,
  const std::set<std::uint64_t>& border_edges,
  const StitchParams& P,
  StitchResult& R)
{
  const Boundaries rest = boundary_loops(A);
  std::unordered_set<std::uint64_t> edges;
  for (const Triangle& t : A.triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      edges.insert(ukey(t[k], t[(k + 1) % 3]));
    }
  }
  auto exists = [&](std::uint32_t u, std::uint32_t v) { return edges.count(ukey(u, v)) > 0; };
  std::vector<std::size_t> gaps;
  for (std::size_t li = 0; li < rest.loops.size(); ++li)
  {
    const auto& loop = rest.loops[li];
    bool on_border = false;
    for (std::size_t i = 0; i < loop.size() && !on_border; ++i)
    {
      on_border = border_edges.count(ukey(loop[i], loop[(i + 1) % loop.size()])) > 0;
    }
    if (!on_border)
    {
      gaps.push_back(li);
    }
  }
  // Two leftover loops facing each other across a gap of about one edge (a closed arc
  // whose loops did not match one to one): zip them cyclically, then fill the rest.
  std::vector<std::uint8_t> done(rest.loops.size(), 0);
  if (gaps.size() >= 2 && gaps.size() <= 200)
  {
    const std::size_t g = gaps.size();
    auto mean_edge = [&](const std::vector<std::uint32_t>& l)
    {
      double s = 0;
      for (std::size_t i = 0; i < l.size(); ++i)
      {
        s += distance(A.points[l[i]], A.points[l[(i + 1) % l.size()]]);
      }
      return s / static_cast<double>(l.size());
    };
    auto one_way = [&](const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b)
    {
      double s = 0;
      for (std::uint32_t u : a)
      {
        double d = std::numeric_limits<double>::infinity();
        for (std::uint32_t v : b)
        {
          d = std::min(d, distance(A.points[u], A.points[v]));
        }
        s += d;
      }
      return s / static_cast<double>(a.size());
    };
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
        const double d = std::max(one_way(a, b), one_way(b, a));
        if (d < 1.5 * std::max(mean_edge(a), mean_edge(b)))
        {
          gap[i * g + j] = gap[j * g + i] = d;
        }
      }
    }
    for (std::size_t i = 0; i < g; ++i)
    {
      const std::size_t j =
        static_cast<std::size_t>(std::min_element(gap.begin() + static_cast<std::ptrdiff_t>(i * g),
                                   gap.begin() + static_cast<std::ptrdiff_t>((i + 1) * g)) -
          (gap.begin() + static_cast<std::ptrdiff_t>(i * g)));
      if (j <= i || !(gap[i * g + j] < std::numeric_limits<double>::infinity()) || done[gaps[i]] ||
        done[gaps[j]])
      {
        continue;
      }
      const std::size_t jj =
        static_cast<std::size_t>(std::min_element(gap.begin() + static_cast<std::ptrdiff_t>(j * g),
                                   gap.begin() + static_cast<std::ptrdiff_t>((j + 1) * g)) -
          (gap.begin() + static_cast<std::ptrdiff_t>(j * g)));
      if (jj != i)
      {
        continue; // not mutual nearest
      }
      std::vector<Triangle> tris;
      cyclic_zip(A.points, rest.loops[gaps[i]], rest.loops[gaps[j]], P, &tris);
      for (const Triangle& t : tris)
      {
        for (int k = 0; k < 3; ++k)
        {
          edges.insert(ukey(t[k], t[(k + 1) % 3]));
        }
        A.triangles.push_back(t);
        A.face_label.push_back(A.vertex_piece[t[0]]);
        A.face_kind.push_back(StitchFaceKind::Fallback);
      }
      done[gaps[i]] = done[gaps[j]] = 1;
      ++R.n_fallback_zips;
    }
  }
  for (std::size_t li : gaps)
  {
    const auto& loop = rest.loops[li];
    if (done[li])
    {
      continue;
    }
    if (loop.size() > 600)
    {
      R.validation.messages.push_back(
        "gap of " + std::to_string(loop.size()) + " edges too large to fill");
      continue;
    }
    std::vector<std::uint32_t> rev(loop.rbegin(), loop.rend());
    const std::vector<Triangle> fill = triangulate_polygon(A.points, rev, P.gamma, exists);
    if (fill.empty())
    {
      R.validation.messages.push_back(
        "gap of " + std::to_string(loop.size()) + " edges has no admissible fill");
      continue;
    }
    for (const Triangle& t : fill)
    {
      for (int k = 0; k < 3; ++k)
      {
        edges.insert(ukey(t[k], t[(k + 1) % 3]));
      }
      A.triangles.push_back(t);
      A.face_label.push_back(A.vertex_piece[t[0]]);
      A.face_kind.push_back(StitchFaceKind::Fallback);
    }
    ++R.n_fallback_holes;
  }
}

void validate_stitch(StitchResult& R, const TriangleMesh& surface, std::size_t n_broken_walks)
{
  StitchValidation& V = R.validation;
  V.topology = analyse_topology(R.mesh);
  V.surface_topology = analyse_topology(surface);
  V.homeomorphic = homeomorphic(V.topology, V.surface_topology);
  V.euler_characteristic = V.topology.euler_characteristic;
  V.surface_euler_characteristic = V.surface_topology.euler_characteristic;
  {
    std::vector<std::uint64_t> e;
    for (const Triangle& t : R.mesh.triangles)
    {
      for (int k = 0; k < 3; ++k)
      {
        e.push_back(ukey(t[k], t[(k + 1) % 3]));
      }
    }
    std::sort(e.begin(), e.end());
    V.edge_valence.assign(5, 0);
    for (std::size_t i = 0; i < e.size();)
    {
      std::size_t j = i;
      while (j < e.size() && e[j] == e[i])
      {
        ++j;
      }
      ++V.edge_valence[std::min<std::size_t>(j - i, 4)];
      i = j;
    }
  }
  if (V.topology.n_boundary_loops > V.surface_topology.n_boundary_loops)
  {
    R.n_open_holes = V.topology.n_boundary_loops - V.surface_topology.n_boundary_loops;
  }
  auto msg = [&](bool bad, const std::string& s)
  {
    if (bad)
    {
      V.messages.push_back(s);
    }
  };
  msg(V.topology.n_nonmanifold_edges > 0,
    std::to_string(V.topology.n_nonmanifold_edges) + " non-manifold edges");
  msg(V.topology.n_nonmanifold_vertices > 0,
    std::to_string(V.topology.n_nonmanifold_vertices) + " non-manifold vertices");
  msg(!V.topology.consistently_oriented, "not consistently oriented");
  msg(R.n_open_holes > 0, std::to_string(R.n_open_holes) + " gaps left open");
  msg(V.topology.n_components != V.surface_topology.n_components,
    std::to_string(V.topology.n_components) + " components, S has " +
      std::to_string(V.surface_topology.n_components));
  msg(V.euler_characteristic != V.surface_euler_characteristic,
    "Euler characteristic " + std::to_string(V.euler_characteristic) + ", S has " +
      std::to_string(V.surface_euler_characteristic));
  msg(
    R.n_unmatched_chains > 0, std::to_string(R.n_unmatched_chains) + " unmatched boundary chains");
  msg(R.n_inconsistent_loops > 0,
    std::to_string(R.n_inconsistent_loops) + " loops with inconsistent connectors");
  msg(R.n_nonmanifold_piece_edges > 0,
    std::to_string(R.n_nonmanifold_piece_edges) + " non-manifold edges in the pieces");
  msg(R.n_prefilled_holes > 0,
    std::to_string(R.n_prefilled_holes) + " spurious holes of the pieces filled");
  msg(R.n_reoriented_piece_faces > 0,
    std::to_string(R.n_reoriented_piece_faces) + " piece faces reoriented");
  msg(n_broken_walks > 0, std::to_string(n_broken_walks) + " broken boundary walks in the pieces");
}

} // namespace kcvt::stitch_detail
