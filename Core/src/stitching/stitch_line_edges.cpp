// The dual's edges along S's feature lines (DESIGN §23.9): after the clean-up, two
// consecutive vertices of a line that no edge joins get their edge by a flip of the edge
// that crosses the line between them.
#include "stitching/stitch_detail.h"
#include "stitching/surface_normals.h"
#include "util/edge_key.h"

#include "kcvt/metrics.h"

#include <algorithm>
#include <unordered_map>
#include <vector>

namespace kcvt::stitch_detail
{

namespace
{

// A triangle's unit normal (zero when degenerate).
Vec3 unit_normal(const Vec3& a, const Vec3& b, const Vec3& c)
{
  return normalized(cross(b - a, c - a));
}

// Whether triangle (a, b, c) is good enough to be made for a line edge: Q and smallest angle
// at least the thresholds, and facing like S at its centroid (within 60 degrees).
bool acceptable(const Vec3& a, const Vec3& b, const Vec3& c, const SurfaceNormals& normals)
{
  if (triangle_quality(a, b, c) < kLineEdgeMinQuality ||
    triangle_min_angle_deg(a, b, c) < kLineEdgeMinAngleDeg)
  {
    return false;
  }
  const Vec3 n = unit_normal(a, b, c);
  return dot(n, normals.at((a + b + c) / 3.0)) >= kMinNormalCos;
}

// The corner of triangle t that is neither u nor w.
std::uint32_t third(const Triangle& t, std::uint32_t u, std::uint32_t w)
{
  for (std::uint32_t v : t)
  {
    if (v != u && v != w)
    {
      return v;
    }
  }
  return kNone;
}

} // namespace

std::size_t restore_line_edges(Assembly& out, const SurfaceNormals& normals)
{
  if (out.line_edges.empty())
  {
    return 0;
  }
  // The line edges in a fixed order (the set's own order depends on its hashing).
  std::vector<std::uint64_t> wanted(out.line_edges.begin(), out.line_edges.end());
  std::sort(wanted.begin(), wanted.end());
  std::size_t flips = 0;
  for (int pass = 0; pass < kLineEdgePasses; ++pass)
  {
    // The faces of every edge.
    std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> faces;
    for (std::uint32_t f = 0; f < out.triangles.size(); ++f)
    {
      const Triangle& t = out.triangles[f];
      for (int k = 0; k < 3; ++k)
      {
        faces[detail::edge_key(t[k], t[(k + 1) % 3])].push_back(f);
      }
    }
    std::vector<char> touched(out.triangles.size(), 0);
    std::size_t pass_flips = 0;
    for (std::uint64_t key : wanted)
    {
      if (faces.count(key) > 0)
      {
        continue; // the edge is there
      }
      const auto a = detail::edge_key_first(key);
      const auto b = detail::edge_key_second(key);
      // A triangle (a, x, y) whose edge (x, y) has exactly one other triangle, (b, y, x).
      for (std::uint32_t f0 = 0; f0 < out.triangles.size(); ++f0)
      {
        const Triangle& t0 = out.triangles[f0];
        const auto at = std::find(t0.begin(), t0.end(), a);
        if (touched[f0] || at == t0.end())
        {
          continue;
        }
        const auto i = static_cast<std::size_t>(at - t0.begin());
        const std::uint32_t x = t0[(i + 1) % 3], y = t0[(i + 2) % 3];
        const std::uint64_t xy = detail::edge_key(x, y);
        const std::vector<std::uint32_t>& across = faces[xy];
        if (across.size() != 2 || out.is_line_edge(x, y))
        {
          continue;
        }
        const std::uint32_t f1 = across[0] == f0 ? across[1] : across[0];
        if (touched[f1] || third(out.triangles[f1], x, y) != b)
        {
          continue;
        }
        const Vec3 &pa = out.points[a], &pb = out.points[b];
        const Vec3 &px = out.points[x], &py = out.points[y];
        if (!acceptable(pa, px, pb, normals) || !acceptable(pb, py, pa, normals))
        {
          continue;
        }
        // (a, x, y) and (b, y, x) become (a, x, b) and (b, y, a): the same orientation.
        out.triangles[f0] = { a, x, b };
        out.triangles[f1] = { b, y, a };
        touched[f0] = touched[f1] = 1;
        ++pass_flips;
        break;
      }
    }
    flips += pass_flips;
    if (pass_flips == 0)
    {
      break;
    }
  }
  return flips;
}

} // namespace kcvt::stitch_detail
