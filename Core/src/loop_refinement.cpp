#include "loop_refinement.h"

#include "union_find.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

namespace kcvt {
namespace detail {
namespace {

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
    sum += face_area(m, f) * (std::sqrt(rho[t[0]]) + std::sqrt(rho[t[1]]) + std::sqrt(rho[t[2]])) / 3.0;
  }
  return sum;
}

} // namespace

LoopRefinement refine_short_loops(const TriangleMesh& piece, const std::vector<double>& rho,
  std::size_t n_seeds, double cells_per_loop, double cells_across_band, double gradation,
  double max_seed_factor)
{
  LoopRefinement R;
  R.density = rho;
  R.n_seeds = n_seeds;
  const double I = integral_sqrt(piece, rho);
  if (n_seeds == 0 || !(I > 0))
  {
    return R;
  }
  // Spacing of the CVT at vertex v for density rho and n seeds.
  const auto spacing = [&](double r) {
    return std::sqrt(2.0 * I / (std::sqrt(3.0) * static_cast<double>(n_seeds) * std::sqrt(r)));
  };
  std::vector<double> boost(piece.n_vertices(), 1.0);
  // Raises the boost around a point that wants the spacing `wanted` there.
  const auto refine_around = [&](const Vec3& at, double wanted) {
    for (std::size_t v = 0; v < piece.n_vertices(); ++v)
    {
      const double h = spacing(rho[v]);
      const double d = distance(piece.points[v], at);
      if (d < (h - wanted) / gradation)
      {
        boost[v] = std::max(boost[v], std::pow(h / (wanted + gradation * d), 4.0));
      }
    }
  };
  const std::vector<std::vector<Edge>> loops = boundary_loops(piece);
  for (const std::vector<Edge>& loop : loops)
  {
    double length = 0, rho_loop = 0;
    for (const Edge& e : loop)
    {
      const double l = distance(piece.points[e.first], piece.points[e.second]);
      length += l;
      rho_loop += l * 0.5 * (rho[e.first] + rho[e.second]);
    }
    rho_loop /= length > 0 ? length : 1.0;
    if (!(length > 0) || length >= cells_per_loop * spacing(rho_loop))
    {
      continue;
    }
    ++R.n_short_loops;
    const double wanted = length / cells_per_loop;
    for (std::size_t v = 0; v < piece.n_vertices(); ++v)
    {
      const double h = spacing(rho[v]);
      // Beyond (h - wanted) / gradation the graded spacing reaches h: no boost there.
      const double reach = (h - wanted) / gradation;
      double d = std::numeric_limits<double>::max();
      for (const Edge& e : loop)
      {
        d = std::min(d, point_segment_distance(piece.points[v], piece.points[e.first], piece.points[e.second]));
        if (d == 0)
        {
          break;
        }
      }
      if (d < reach)
      {
        boost[v] = std::max(boost[v], std::pow(h / (wanted + gradation * d), 4.0));
      }
    }
  }
  // Narrow bands: a border vertex closer than cells_across_band spacings to another loop
  // of the piece sits where the piece is a band its cells would span from side to side.
  if (cells_across_band > 0 && loops.size() > 1)
  {
    std::vector<std::vector<std::uint32_t>> loop_vertices;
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
      loop_vertices.push_back(std::move(vs));
    }
    for (std::size_t a = 0; a < loop_vertices.size(); ++a)
    {
      for (std::uint32_t v : loop_vertices[a])
      {
        double gap = std::numeric_limits<double>::max();
        for (std::size_t b = 0; b < loop_vertices.size(); ++b)
        {
          for (std::uint32_t w : b == a ? std::vector<std::uint32_t>{} : loop_vertices[b])
          {
            gap = std::min(gap, distance(piece.points[v], piece.points[w]));
          }
        }
        if (gap < cells_across_band * spacing(rho[v]))
        {
          ++R.n_narrow_points;
          refine_around(piece.points[v], gap / cells_across_band);
        }
      }
    }
  }
  if (R.n_short_loops == 0 && R.n_narrow_points == 0)
  {
    return R;
  }
  for (std::size_t v = 0; v < piece.n_vertices(); ++v)
  {
    R.density[v] = rho[v] * boost[v];
  }
  const double factor = std::min(max_seed_factor, integral_sqrt(piece, R.density) / I);
  R.n_seeds = static_cast<std::size_t>(std::ceil(static_cast<double>(n_seeds) * factor));
  return R;
}

LoopRefinement refine_around_points(const TriangleMesh& piece, const std::vector<double>& rho,
  std::size_t n_seeds, const std::vector<Vec3>& points, double factor, double gradation,
  double max_seed_factor)
{
  LoopRefinement R;
  R.density = rho;
  R.n_seeds = n_seeds;
  const double I = integral_sqrt(piece, rho);
  if (n_seeds == 0 || !(I > 0) || points.empty() || piece.n_vertices() == 0)
  {
    return R;
  }
  const auto spacing = [&](double r) {
    return std::sqrt(2.0 * I / (std::sqrt(3.0) * static_cast<double>(n_seeds) * std::sqrt(r)));
  };
  std::vector<double> boost(piece.n_vertices(), 1.0);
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
    const double wanted = spacing(rho[nearest]) / factor;
    for (std::size_t v = 0; v < piece.n_vertices(); ++v)
    {
      const double h = spacing(rho[v]);
      const double d = distance(piece.points[v], p);
      if (d < (h - wanted) / gradation)
      {
        boost[v] = std::max(boost[v], std::pow(h / (wanted + gradation * d), 4.0));
      }
    }
  }
  for (std::size_t v = 0; v < piece.n_vertices(); ++v)
  {
    R.density[v] = rho[v] * boost[v];
  }
  const double grow = std::min(max_seed_factor, integral_sqrt(piece, R.density) / I);
  R.n_seeds = static_cast<std::size_t>(std::ceil(static_cast<double>(n_seeds) * grow));
  return R;
}

} // namespace detail
} // namespace kcvt
