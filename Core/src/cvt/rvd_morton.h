#ifndef KCVT_SRC_RVD_MORTON_H
#define KCVT_SRC_RVD_MORTON_H
// Morton (Z-order) sort of points, private to the RVD/CVT files: facets are traversed and
// seeds are sampled in this order for memory locality (DESIGN §1, "facets in Hilbert or
// Morton order"). The order depends only on the coordinates, so it is deterministic.

#include "kcvt/vec3.h"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

namespace kcvt
{
namespace detail
{

// Spreads the low 21 bits of v so that there are two zero bits between consecutive bits.
inline std::uint64_t morton_spread(std::uint64_t v)
{
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

// Indices of \p pts sorted by Morton code over their bounding box (ties by index).
inline std::vector<std::uint32_t> morton_order(const std::vector<Vec3>& pts)
{
  Vec3 lo = pts.empty() ? Vec3{} : pts[0], hi = lo;
  for (const Vec3& p : pts)
  {
    for (int d = 0; d < 3; ++d)
    {
      lo[d] = std::min(lo[d], p[d]);
      hi[d] = std::max(hi[d], p[d]);
    }
  }
  double ext = std::max({ hi.x - lo.x, hi.y - lo.y, hi.z - lo.z });
  const double scale = ext > 0 ? double((1u << 21) - 1) / ext : 0.0;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keys(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i)
  {
    std::uint64_t c[3];
    for (int d = 0; d < 3; ++d)
    {
      c[d] = static_cast<std::uint64_t>((pts[i][d] - lo[d]) * scale);
    }
    keys[i] = { morton_spread(c[0]) | morton_spread(c[1]) << 1 | morton_spread(c[2]) << 2,
      static_cast<std::uint32_t>(i) };
  }
  std::sort(keys.begin(), keys.end());
  std::vector<std::uint32_t> order(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i)
  {
    order[i] = keys[i].second;
  }
  return order;
}

} // namespace detail
} // namespace kcvt

#endif
