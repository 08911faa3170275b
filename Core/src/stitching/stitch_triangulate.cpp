// Stitcher, the triangulation kernels (paper section 4, DESIGN §8.2-8.4): the triangle cost (paper
// eq. 6), the min-cost polygon triangulation, the strip between two chains (optimal DP of
// Fuchs-Kedem-Uselton, or the paper's greedy zipper), the greedy look-ahead that scores
// connectors, and the cyclic zipper between two loops.
#include "stitching/stitch_detail.h"

#include "kcvt/metrics.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace kcvt
{

namespace
{
//! stitch_triangle_cost(): the area is floored at this fraction of the squared longest
//! edge, and Q at kMinCostQuality.
constexpr double kMinAreaFraction = 0.01;
constexpr double kMinCostQuality = 1e-6;
} // namespace

double stitch_triangle_cost(const Vec3& a, const Vec3& b, const Vec3& c, double gamma)
{
  // Paper eq. 6 is area * Q^-gamma, which gives a zero-area sliver zero cost; the area is
  // floored at 1% of the squared longest edge so that slivers are penalised instead.
  const double h2 = std::max({ squared_norm(b - a), squared_norm(c - b), squared_norm(a - c) });
  const double area = std::max(0.5 * norm(cross(b - a, c - a)), kMinAreaFraction * h2);
  const double q = std::max(triangle_quality(a, b, c), kMinCostQuality);
  return area * std::pow(q, -gamma);
}

std::vector<Triangle> triangulate_polygon_min_cost(const std::vector<Vec3>& points,
  const std::vector<std::uint32_t>& polygon,
  double gamma)
{
  return stitch_detail::triangulate_polygon(points, polygon, gamma, {});
}

namespace stitch_detail
{

namespace
{

//! Steps of a strip: 0 = A-step (along chain a), 1 = B-step (along chain b), in order.
using StripSteps = std::vector<std::uint8_t>;

//! The paper's greedy zipper: at each rung the cheaper of the two next triangles.
template <class CostA, class CostB>
double greedy_steps(std::size_t m,
  std::size_t n,
  const CostA& cost_a,
  const CostB& cost_b,
  StripSteps& steps)
{
  double total = 0;
  std::size_t s = 0, t = 0;
  while (s < m || t < n)
  {
    const double ca = (s < m) ? cost_a(s + 1, t) : std::numeric_limits<double>::infinity();
    const double cb = (t < n) ? cost_b(s, t + 1) : std::numeric_limits<double>::infinity();
    if (ca <= cb)
    {
      steps.push_back(0);
      total += ca;
      ++s;
    }
    else
    {
      steps.push_back(1);
      total += cb;
      ++t;
    }
  }
  return total;
}

//! The min-cost strip (Fuchs-Kedem-Uselton DP over the (m+1) x (n+1) rungs).
template <class CostA, class CostB>
double optimal_steps(std::size_t m,
  std::size_t n,
  const CostA& cost_a,
  const CostB& cost_b,
  StripSteps& steps)
{
  const double inf = std::numeric_limits<double>::infinity();
  const std::size_t w = n + 1;
  std::vector<double> c((m + 1) * w, inf);
  std::vector<std::uint8_t> from((m + 1) * w, 0);
  c[0] = 0;
  for (std::size_t s = 0; s <= m; ++s)
  {
    for (std::size_t t = 0; t <= n; ++t)
    {
      if (s == 0 && t == 0)
      {
        continue;
      }
      double best = inf;
      std::uint8_t arg = 0;
      if (s > 0)
      {
        best = c[(s - 1) * w + t] + cost_a(s, t);
      }
      if (t > 0)
      {
        const double cb = c[s * w + t - 1] + cost_b(s, t);
        if (cb < best)
        {
          best = cb;
          arg = 1;
        }
      }
      c[s * w + t] = best;
      from[s * w + t] = arg;
    }
  }
  std::size_t s = m, t = n;
  while (s > 0 || t > 0)
  {
    const std::uint8_t f = from[s * w + t];
    steps.push_back(f);
    if (f == 0)
    {
      --s;
    }
    else
    {
      --t;
    }
  }
  std::reverse(steps.begin(), steps.end());
  return c[m * w + n];
}

//! Loop \p l as a closed chain starting at \p v0 (v0 repeated at the end).
std::vector<std::uint32_t> rotated_closed(const std::vector<std::uint32_t>& l, std::uint32_t v0)
{
  const std::size_t i0 = static_cast<std::size_t>(std::find(l.begin(), l.end(), v0) - l.begin());
  std::vector<std::uint32_t> r;
  for (std::size_t k = 0; k <= l.size(); ++k)
  {
    r.push_back(l[(i0 + k) % l.size()]);
  }
  return r;
}

} // namespace

std::vector<Triangle> triangulate_polygon(const std::vector<Vec3>& points,
  const std::vector<std::uint32_t>& polygon,
  double gamma,
  const std::function<bool(std::uint32_t, std::uint32_t)>& edge_exists)
{
  const std::size_t n = polygon.size();
  std::vector<Triangle> out;
  if (n < 3)
  {
    return out;
  }
  if (n == 3)
  {
    out.push_back({ polygon[0], polygon[1], polygon[2] });
    return out;
  }
  // C[i][j]: best triangulation of the sub-polygon i..j (j - i >= 2); O(n^3).
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> cost(n * n, 0.0);
  std::vector<std::uint32_t> split(n * n, 0);
  for (std::size_t len = 2; len < n; ++len)
  {
    for (std::size_t i = 0; i + len < n; ++i)
    {
      const std::size_t j = i + len;
      double best = inf;
      std::uint32_t arg = static_cast<std::uint32_t>(i + 1);
      // A chord that already is an edge elsewhere (or joins two copies of one vertex)
      // would make a non-manifold edge: forbidden when edge_exists is given.
      const bool bad_ij = edge_exists && len + 1 < n &&
        (polygon[i] == polygon[j] || edge_exists(polygon[i], polygon[j]));
      for (std::size_t k = i + 1; k < j && !bad_ij; ++k)
      {
        const std::uint32_t pi = polygon[i], pk = polygon[k], pj = polygon[j];
        if (edge_exists && (pi == pk || pk == pj))
        {
          continue;
        }
        const double c = cost[i * n + k] + cost[k * n + j] +
          stitch_triangle_cost(points[pi], points[pk], points[pj], gamma);
        if (c < best)
        {
          best = c;
          arg = static_cast<std::uint32_t>(k);
        }
      }
      cost[i * n + j] = best;
      split[i * n + j] = arg;
    }
  }
  if (!(cost[n - 1] < inf))
  {
    return out; // no admissible triangulation
  }
  std::vector<std::pair<std::size_t, std::size_t>> stack{ { 0, n - 1 } };
  while (!stack.empty())
  {
    const auto [i, j] = stack.back();
    stack.pop_back();
    if (j < i + 2)
    {
      continue;
    }
    const std::size_t k = split[i * n + j];
    out.push_back({ polygon[i], polygon[k], polygon[j] });
    stack.emplace_back(i, k);
    stack.emplace_back(k, j);
  }
  return out;
}

double tri_cost(const Vec3& a, const Vec3& b, const Vec3& c, double gamma)
{
  return stitch_triangle_cost(a, b, c, gamma);
}

std::vector<std::uint32_t> nearest_vertices(const std::vector<Vec3>& p,
  const std::vector<std::uint32_t>& candidates,
  const Vec3& x,
  std::size_t k)
{
  std::vector<std::pair<double, std::uint32_t>> d;
  d.reserve(candidates.size());
  for (std::uint32_t v : candidates)
  {
    d.emplace_back(distance(p[v], x), v);
  }
  k = std::min(k, d.size());
  std::partial_sort(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(k), d.end());
  std::vector<std::uint32_t> r;
  for (std::size_t i = 0; i < k; ++i)
  {
    r.push_back(d[i].second);
  }
  return r;
}

double zip_strip(const std::vector<Vec3>& p,
  const std::vector<std::uint32_t>& a,
  const std::vector<std::uint32_t>& b,
  double gamma,
  ZipMethod method,
  std::vector<Triangle>* tris)
{
  // Chains a_0..a_m, b_0..b_n; A-step (s-1,t)->(s,t) emits (a_s, a_{s-1}, b_t), B-step
  // (s,t-1)->(s,t) emits (b_{t-1}, b_t, a_s): both traverse their chain edge against the
  // W boundary direction (a runs with its loop, b against it).
  if (a.empty() || b.empty())
  {
    return 0;
  }
  const std::size_t m = a.size() - 1, n = b.size() - 1;
  auto cost_a = [&](std::size_t s, std::size_t t)
  { return tri_cost(p[a[s - 1]], p[a[s]], p[b[t]], gamma); };
  auto cost_b = [&](std::size_t s, std::size_t t)
  { return tri_cost(p[a[s]], p[b[t - 1]], p[b[t]], gamma); };
  StripSteps steps;
  const double total = method == ZipMethod::Greedy ? greedy_steps(m, n, cost_a, cost_b, steps)
                                                   : optimal_steps(m, n, cost_a, cost_b, steps);
  if (tris)
  {
    std::size_t s = 0, t = 0;
    for (std::uint8_t f : steps)
    {
      if (f == 0)
      {
        ++s;
        tris->push_back({ a[s], a[s - 1], b[t] });
      }
      else
      {
        ++t;
        tris->push_back({ b[t - 1], b[t], a[s] });
      }
    }
  }
  return total;
}

double greedy_lookahead(const std::vector<Vec3>& p,
  const std::vector<std::uint32_t>& x,
  const std::vector<std::uint32_t>& y,
  int n_beta,
  double gamma)
{
  std::size_t s = 0, t = 0;
  double total = 0;
  for (int k = 0; k < n_beta; ++k)
  {
    const bool can_x = s + 1 < x.size(), can_y = t + 1 < y.size();
    if (!can_x && !can_y)
    {
      break;
    }
    const double cx = can_x ? tri_cost(p[x[s]], p[x[s + 1]], p[y[t]], gamma)
                            : std::numeric_limits<double>::infinity();
    const double cy = can_y ? tri_cost(p[x[s]], p[y[t + 1]], p[y[t]], gamma)
                            : std::numeric_limits<double>::infinity();
    if (cx <= cy)
    {
      total += cx;
      ++s;
    }
    else
    {
      total += cy;
      ++t;
    }
  }
  return total;
}

double cyclic_zip(const std::vector<Vec3>& p,
  const std::vector<std::uint32_t>& loop_a,
  const std::vector<std::uint32_t>& loop_b,
  const StitchParams& params,
  std::vector<Triangle>* tris)
{
  if (loop_a.empty() || loop_b.empty())
  {
    return std::numeric_limits<double>::infinity();
  }
  const std::vector<std::uint32_t> rb(loop_b.rbegin(), loop_b.rend());
  // Point of minimal gap, then start rungs near it, each scored by its whole zipper.
  double dmin = std::numeric_limits<double>::infinity();
  std::uint32_t astar = loop_a[0];
  for (std::uint32_t a : loop_a)
  {
    for (std::uint32_t b : rb)
    {
      const double d = distance(p[a], p[b]);
      if (d < dmin)
      {
        dmin = d;
        astar = a;
      }
    }
  }
  const auto n_first = static_cast<std::size_t>(std::max(1, params.n_first));
  const auto n_alpha = static_cast<std::size_t>(std::max(1, params.n_alpha));
  double best = std::numeric_limits<double>::infinity();
  std::vector<std::uint32_t> besta, bestb;
  for (std::uint32_t a0 : nearest_vertices(p, loop_a, p[astar], n_first))
  {
    for (std::uint32_t b0 : nearest_vertices(p, rb, p[a0], n_alpha))
    {
      auto ra = rotated_closed(loop_a, a0), rbb = rotated_closed(rb, b0);
      const double c = zip_strip(p, ra, rbb, params.gamma, params.zip, nullptr);
      if (c < best)
      {
        best = c;
        besta = std::move(ra);
        bestb = std::move(rbb);
      }
    }
  }
  zip_strip(p, besta, bestb, params.gamma, params.zip, tris);
  return best;
}

} // namespace stitch_detail
} // namespace kcvt
