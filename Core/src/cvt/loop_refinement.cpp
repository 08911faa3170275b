#include "cvt/loop_refinement.h"

#include "util/union_find.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

namespace kcvt
{
namespace detail
{
namespace
{

using Edge = std::pair<std::uint32_t, std::uint32_t>;

// The boundary edges of the piece grouped by loop (connected components of the
// boundary-edge graph), in a deterministic order.
std::vector<std::vector<Edge>> boundary_loops(const TriangleMesh& m)
{
  std::map<Edge, int> count;
  for (const Triangle& t : m.triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      const std::uint32_t a = t[k], b = t[(k + 1) % 3];
      ++count[{ std::min(a, b), std::max(a, b) }];
    }
  }
  UnionFind uf(m.n_vertices());
  std::vector<Edge> border;
  for (const auto& [e, c] : count)
  {
    if (c == 1)
    {
      border.push_back(e);
      uf.unite(e.first, e.second);
    }
  }
  std::map<std::uint32_t, std::vector<Edge>> by_root;
  for (const Edge& e : border)
  {
    by_root[uf.find(e.first)].push_back(e);
  }
  std::vector<std::vector<Edge>> loops;
  for (auto& [root, edges] : by_root)
  {
    loops.push_back(std::move(edges));
  }
  return loops;
}

double point_segment_distance(const Vec3& p, const Vec3& a, const Vec3& b)
{
  const Vec3 ab = b - a;
  const double l2 = dot(ab, ab);
  const double t = l2 > 0 ? std::clamp(dot(p - a, ab) / l2, 0.0, 1.0) : 0.0;
  return norm(p - (a + ab * t));
}

// Integral of sqrt(rho) over the piece (per face: area times the mean at its corners).
double integral_sqrt(const TriangleMesh& m, const std::vector<double>& rho)
{
  double sum = 0;
  for (std::size_t f = 0; f < m.n_faces(); ++f)
  {
    const Triangle& t = m.triangles[f];
    sum +=
      face_area(m, f) * (std::sqrt(rho[t[0]]) + std::sqrt(rho[t[1]]) + std::sqrt(rho[t[2]])) / 3.0;
  }
  return sum;
}

// The spacing model of a CVT with density rho and n seeds on the piece, and the boost
// field that the refinements raise.
class Booster
{
public:
  Booster(const TriangleMesh& piece, const std::vector<double>& rho, std::size_t n_seeds)
    : piece_(piece)
    , rho_(rho)
    , n_(n_seeds)
    , integral_(integral_sqrt(piece, rho))
    , boost_(piece.n_vertices(), 1.0)
  {
  }
  bool usable() const { return n_ > 0 && integral_ > 0 && piece_.n_vertices() > 0; }
  //! CVT spacing where the density is r.
  double spacing(double r) const
  {
    return std::sqrt(2.0 * integral_ / (std::sqrt(3.0) * static_cast<double>(n_) * std::sqrt(r)));
  }
  double spacing_at(std::size_t v) const { return spacing(rho_[v]); }
  //! Spacing `wanted` at distance 0 from something, growing by `gradation` per unit of
  //! distance d(v) (given per vertex by distance_to): the boost that makes it so.
  template <typename Distance>
  void raise(double wanted, double gradation, const Distance& distance_to)
  {
    for (std::size_t v = 0; v < piece_.n_vertices(); ++v)
    {
      const double h = spacing_at(v);
      // Beyond (h - wanted) / gradation the graded spacing reaches h: no boost there.
      const double reach = (h - wanted) / gradation;
      if (reach > 0)
      {
        const double d = distance_to(v, reach);
        if (d < reach)
        {
          boost_[v] = std::max(boost_[v], std::pow(h / (wanted + gradation * d), 4.0));
        }
      }
    }
  }
  void raise_around(const Vec3& at, double wanted, double gradation)
  {
    raise(wanted, gradation, [&](std::size_t v, double) { return distance(piece_.points[v], at); });
  }
  //! The boosted density, and n grown by the ratio of the integrals of sqrt(rho) (capped).
  LoopRefinement result(double max_seed_factor) const
  {
    LoopRefinement R;
    R.density = rho_;
    for (std::size_t v = 0; v < R.density.size(); ++v)
    {
      R.density[v] *= boost_[v];
    }
    const double grow = std::min(max_seed_factor, integral_sqrt(piece_, R.density) / integral_);
    R.n_seeds = static_cast<std::size_t>(std::ceil(static_cast<double>(n_) * grow));
    return R;
  }

private:
  const TriangleMesh& piece_;
  const std::vector<double>& rho_;
  std::size_t n_;
  double integral_;
  std::vector<double> boost_;
};

// Length of a boundary loop and the length-weighted mean density along it.
struct LoopMeasure
{
  double length = 0;
  double rho = 0;
};

LoopMeasure measure_loop(const TriangleMesh& piece,
  const std::vector<double>& rho,
  const std::vector<Edge>& loop)
{
  LoopMeasure M;
  for (const Edge& e : loop)
  {
    const double l = distance(piece.points[e.first], piece.points[e.second]);
    M.length += l;
    M.rho += l * 0.5 * (rho[e.first] + rho[e.second]);
  }
  M.rho /= M.length > 0 ? M.length : 1.0;
  return M;
}

// Distance of p to the nearest edge of loop.
double distance_to_loop(const TriangleMesh& piece, const Vec3& p, const std::vector<Edge>& loop)
{
  double d = std::numeric_limits<double>::max();
  for (const Edge& e : loop)
  {
    d = std::min(d, point_segment_distance(p, piece.points[e.first], piece.points[e.second]));
    if (d == 0)
    {
      break;
    }
  }
  return d;
}

// Phase 1: every loop shorter than cells_per_loop spacings gets the spacing
// length / cells_per_loop around it. Returns the number of such loops.
std::size_t refine_loops(const TriangleMesh& piece,
  const std::vector<double>& rho,
  const std::vector<std::vector<Edge>>& loops,
  const LoopRefinementParams& params,
  Booster& B)
{
  std::size_t n_short = 0;
  for (const std::vector<Edge>& loop : loops)
  {
    const LoopMeasure M = measure_loop(piece, rho, loop);
    if (!(M.length > 0) || M.length >= params.cells_per_loop * B.spacing(M.rho))
    {
      continue;
    }
    ++n_short;
    B.raise(M.length / params.cells_per_loop,
      params.gradation,
      [&](std::size_t v, double) { return distance_to_loop(piece, piece.points[v], loop); });
  }
  return n_short;
}

// The distinct vertices of every loop, sorted.
std::vector<std::vector<std::uint32_t>> loop_vertices(const std::vector<std::vector<Edge>>& loops)
{
  std::vector<std::vector<std::uint32_t>> out;
  for (const std::vector<Edge>& loop : loops)
  {
    std::vector<std::uint32_t> vs;
    for (const Edge& e : loop)
    {
      vs.push_back(e.first);
      vs.push_back(e.second);
    }
    std::sort(vs.begin(), vs.end());
    vs.erase(std::unique(vs.begin(), vs.end()), vs.end());
    out.push_back(std::move(vs));
  }
  return out;
}

// Distance of p to the nearest vertex of every loop but loop `a`.
double gap_to_other_loops(const TriangleMesh& piece,
  const Vec3& p,
  const std::vector<std::vector<std::uint32_t>>& loops,
  std::size_t a)
{
  double gap = std::numeric_limits<double>::max();
  for (std::size_t b = 0; b < loops.size(); ++b)
  {
    if (b == a)
    {
      continue;
    }
    for (std::uint32_t w : loops[b])
    {
      gap = std::min(gap, distance(p, piece.points[w]));
    }
  }
  return gap;
}

// Phase 2, narrow bands: a border vertex closer than cells_across_band spacings to another
// loop of the piece sits where the piece is a band its cells would span from side to side;
// around it the spacing is made gap / cells_across_band. Returns the number of such
// vertices.
std::size_t refine_narrow_bands(const TriangleMesh& piece,
  const std::vector<std::vector<Edge>>& loops,
  const LoopRefinementParams& params,
  Booster& B)
{
  const double cells_across_band = params.cells_across_band;
  if (!(cells_across_band > 0 && loops.size() > 1))
  {
    return 0;
  }
  std::size_t n_narrow = 0;
  const std::vector<std::vector<std::uint32_t>> vertices = loop_vertices(loops);
  for (std::size_t a = 0; a < vertices.size(); ++a)
  {
    for (std::uint32_t v : vertices[a])
    {
      const double gap = gap_to_other_loops(piece, piece.points[v], vertices, a);
      if (gap < cells_across_band * B.spacing_at(v))
      {
        ++n_narrow;
        B.raise_around(piece.points[v], gap / cells_across_band, params.gradation);
      }
    }
  }
  return n_narrow;
}

} // namespace

LoopRefinement refine_short_loops(const TriangleMesh& piece,
  const std::vector<double>& rho,
  std::size_t n_seeds,
  const LoopRefinementParams& params)
{
  Booster B(piece, rho, n_seeds);
  LoopRefinement unchanged;
  unchanged.density = rho;
  unchanged.n_seeds = n_seeds;
  if (!B.usable())
  {
    return unchanged;
  }
  const std::vector<std::vector<Edge>> loops = boundary_loops(piece);
  const std::size_t n_short = refine_loops(piece, rho, loops, params, B);
  const std::size_t n_narrow = refine_narrow_bands(piece, loops, params, B);
  if (n_short == 0 && n_narrow == 0)
  {
    return unchanged;
  }
  LoopRefinement R = B.result(params.max_seed_factor);
  R.n_short_loops = n_short;
  R.n_narrow_points = n_narrow;
  return R;
}

LoopRefinement refine_around_points(const TriangleMesh& piece,
  const std::vector<double>& rho,
  std::size_t n_seeds,
  const std::vector<Vec3>& points,
  double factor,
  const LoopRefinementParams& params)
{
  Booster B(piece, rho, n_seeds);
  if (!B.usable() || points.empty())
  {
    LoopRefinement unchanged;
    unchanged.density = rho;
    unchanged.n_seeds = n_seeds;
    return unchanged;
  }
  for (const Vec3& p : points)
  {
    // The wanted spacing: the one at the nearest vertex, divided by factor.
    std::size_t nearest = 0;
    double best = std::numeric_limits<double>::max();
    for (std::size_t v = 0; v < piece.n_vertices(); ++v)
    {
      const double d = distance(piece.points[v], p);
      if (d < best)
      {
        best = d;
        nearest = v;
      }
    }
    B.raise_around(p, B.spacing_at(nearest) / factor, params.gradation);
  }
  return B.result(params.max_seed_factor);
}

} // namespace detail
} // namespace kcvt
