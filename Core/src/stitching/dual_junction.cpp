// The triangulation of a junction polygon of the dual (DESIGN §20.8): where pieces meet at a
// vertex v of S, the cells around v, counter-clockwise, are a polygon of the dual. Any
// triangulation of it gives the same topology; the one kept maximises the worst triangle,
// where a triangle facing away from S at v (its normal against S's normal at v) or using a
// diagonal that is already an edge of the dual counts as worse than any other. A fan from
// the first cell folds on a polygon that is not convex as seen along S's normal.
#include "stitching/dual_partition.h"

#include "kcvt/metrics.h"

#include <limits>

namespace kcvt::dual_detail
{

std::vector<std::array<std::size_t, 3>> triangulate_junction(const std::vector<Vec3>& corners,
  const Vec3& normal,
  const std::function<bool(std::size_t, std::size_t)>& edge_exists)
{
  const std::size_t n = corners.size();
  std::vector<std::array<std::size_t, 3>> out;
  if (n < 3)
  {
    return out;
  }
  // A valid triangle scores its quality Q in [0, 1]; a folded one Q - 2, one on an existing
  // diagonal Q - 4, so the max-min choice avoids them whenever the polygon allows it.
  const auto diagonal = [n](std::size_t i, std::size_t j) { return j - i >= 2 && j - i != n - 1; };
  const auto score = [&](std::size_t i, std::size_t k, std::size_t j)
  {
    const Vec3 &a = corners[i], &b = corners[k], &c = corners[j];
    double s = triangle_quality(a, b, c);
    if (!(dot(cross(b - a, c - a), normal) > 0))
    {
      s -= 2;
    }
    if ((diagonal(i, k) && edge_exists(i, k)) || (diagonal(k, j) && edge_exists(k, j)))
    {
      s -= 4;
    }
    return s;
  };
  // best[i][j]: the best worst triangle of the sub-polygon i..j (j - i >= 2), split[i][j]
  // its apex; bottleneck dynamic programming over the sub-polygons, ties to the lowest apex.
  const double none = std::numeric_limits<double>::infinity();
  std::vector<double> best(n * n, none);
  std::vector<std::size_t> split(n * n, 0);
  for (std::size_t len = 2; len < n; ++len)
  {
    for (std::size_t i = 0; i + len < n; ++i)
    {
      const std::size_t j = i + len;
      double b = -none;
      for (std::size_t k = i + 1; k < j; ++k)
      {
        const double s = std::min({ score(i, k, j), best[i * n + k], best[k * n + j] });
        if (s > b)
        {
          b = s;
          split[i * n + j] = k;
        }
      }
      best[i * n + j] = b;
    }
  }
  // Read the triangles out (counter-clockwise like the polygon).
  std::vector<std::pair<std::size_t, std::size_t>> todo{ { 0, n - 1 } };
  while (!todo.empty())
  {
    const auto [i, j] = todo.back();
    todo.pop_back();
    if (j - i < 2)
    {
      continue;
    }
    const std::size_t k = split[i * n + j];
    out.push_back({ i, k, j });
    todo.push_back({ k, j });
    todo.push_back({ i, k });
  }
  return out;
}

} // namespace kcvt::dual_detail
