// The dual's edges along S's feature lines (DESIGN §23.9): after the clean-up, two
// consecutive vertices of a line that no edge joins get their edge by flips of the edges that
// cross the line between them.
#include "stitching/stitch_detail.h"
#include "stitching/surface_normals.h"
#include "util/edge_key.h"

#include "kcvt/metrics.h"

#include <algorithm>
#include <utility>
#include <vector>

namespace kcvt::stitch_detail
{

namespace
{

Vec3 unit_normal(const Vec3& a, const Vec3& b, const Vec3& c)
{
  return normalized(cross(b - a, c - a));
}

// The flips for one line edge, with the faces per vertex kept up to date.
class LineEdgeInserter
{
public:
  LineEdgeInserter(Assembly& out, const SurfaceNormals& normals)
    : out_(out)
    , normals_(normals)
    , faces_of_(out.points.size())
    , min_quality_(1)
    , min_angle_(60)
  {
    for (std::uint32_t f = 0; f < out.triangles.size(); ++f)
    {
      const Triangle& t = out.triangles[f];
      for (std::uint32_t v : t)
      {
        faces_of_[v].push_back(f);
      }
      const Vec3 &p = out.points[t[0]], &q = out.points[t[1]], &r = out.points[t[2]];
      min_quality_ = std::min(min_quality_, triangle_quality(p, q, r));
      min_angle_ = std::min(min_angle_, triangle_min_angle_deg(p, q, r));
    }
    // A flip never lowers the worst triangle of the mesh, nor makes a poor one.
    min_quality_ = std::max(min_quality_, kPoorFanQuality);
  }

  //! Whether an edge joins u and w.
  bool joined(std::uint32_t u, std::uint32_t w) const { return !faces_with(u, w).empty(); }

  //! Flips edges crossing the segment (a, b) until a and b are joined, at most
  //! kLineEdgeMaxFlips; the flips are undone unless the edge is made and every triangle they
  //! made is acceptable(). Returns the flips kept.
  std::size_t insert(std::uint32_t a, std::uint32_t b)
  {
    std::vector<std::pair<std::uint32_t, Triangle>> saved; // face, as it was
    bool made = false;
    for (int step = 0; step < kLineEdgeMaxFlips && !made; ++step)
    {
      if (!flip_towards(a, b, saved))
      {
        break;
      }
      made = joined(a, b);
    }
    bool good = made;
    for (std::size_t i = 0; i < saved.size() && good; ++i)
    {
      const Triangle& t = out_.triangles[saved[i].first];
      good = acceptable(out_.points[t[0]], out_.points[t[1]], out_.points[t[2]]);
    }
    if (!good)
    {
      for (auto it = saved.rbegin(); it != saved.rend(); ++it)
      {
        set_face(it->first, it->second);
      }
      return 0;
    }
    return saved.size() / 2;
  }

private:
  std::vector<std::uint32_t> faces_with(std::uint32_t u, std::uint32_t w) const
  {
    std::vector<std::uint32_t> f;
    for (std::uint32_t g : faces_of_[u])
    {
      const Triangle& t = out_.triangles[g];
      if (std::find(t.begin(), t.end(), w) != t.end())
      {
        f.push_back(g);
      }
    }
    return f;
  }

  // Q and smallest angle at least the mesh's worst before, not poor, facing like S at
  // the centroid (within 60 degrees).
  bool acceptable(const Vec3& p, const Vec3& q, const Vec3& r) const
  {
    return triangle_quality(p, q, r) >= min_quality_ &&
      triangle_min_angle_deg(p, q, r) >= min_angle_ &&
      dot(unit_normal(p, q, r), normals_.at((p + q + r) / 3.0)) >= kMinNormalCos;
  }

  void set_face(std::uint32_t f, const Triangle& t)
  {
    for (std::uint32_t v : out_.triangles[f])
    {
      std::vector<std::uint32_t>& list = faces_of_[v];
      list.erase(std::remove(list.begin(), list.end(), f), list.end());
    }
    out_.triangles[f] = t;
    for (std::uint32_t v : t)
    {
      faces_of_[v].push_back(f);
    }
  }

  // One flip: the edge (x, y) of a triangle (a, x, y) that the segment (a, b) crosses (x and
  // y on either side of the plane through a and b along the fan's mean normal, the crossing
  // between a and b), when its other triangle (y, x, z) has z not yet joined to a and the two
  // new triangles (a, x, z), (z, y, a) face like S (not folded).
  bool flip_towards(std::uint32_t a,
    std::uint32_t b,
    std::vector<std::pair<std::uint32_t, Triangle>>& saved)
  {
    const std::vector<Vec3>& P = out_.points;
    Vec3 mean{};
    for (std::uint32_t f : faces_of_[a])
    {
      const Triangle& t = out_.triangles[f];
      mean = mean + cross(P[t[1]] - P[t[0]], P[t[2]] - P[t[0]]);
    }
    const Vec3 ab = P[b] - P[a];
    const Vec3 across = cross(ab, mean);
    if (!(squared_norm(across) > 0))
    {
      return false;
    }
    const auto side = [&](std::uint32_t v) { return dot(P[v] - P[a], across); };
    for (std::uint32_t f0 : faces_of_[a])
    {
      Triangle t0 = out_.triangles[f0];
      while (t0[0] != a)
      {
        t0 = { t0[1], t0[2], t0[0] };
      }
      const std::uint32_t x = t0[1], y = t0[2];
      const double sx = side(x), sy = side(y);
      if (!((sx < 0 && sy > 0) || (sx > 0 && sy < 0)))
      {
        continue;
      }
      const Vec3 c = P[x] + (sx / (sx - sy)) * (P[y] - P[x]);
      const double u = dot(c - P[a], ab) / dot(ab, ab);
      if (!(u > 0 && u < 1 + 1e-9) || out_.is_line_edge(x, y))
      {
        continue;
      }
      const std::vector<std::uint32_t> pair = faces_with(x, y);
      if (pair.size() != 2)
      {
        return false;
      }
      const std::uint32_t f1 = pair[0] == f0 ? pair[1] : pair[0];
      Triangle t1 = out_.triangles[f1];
      while (t1[0] != y)
      {
        t1 = { t1[1], t1[2], t1[0] };
      }
      const std::uint32_t z = t1[2];
      if (t1[1] != x || z == a || joined(a, z))
      {
        return false; // inconsistent orientation, or the flip would double an edge
      }
      const Triangle n0 = { a, x, z }, n1 = { z, y, a };
      for (const Triangle& t : { n0, n1 })
      {
        const Vec3 n = unit_normal(P[t[0]], P[t[1]], P[t[2]]);
        if (!(dot(n, normals_.at((P[t[0]] + P[t[1]] + P[t[2]]) / 3.0)) > 0))
        {
          return false;
        }
      }
      saved.push_back({ f0, out_.triangles[f0] });
      saved.push_back({ f1, out_.triangles[f1] });
      set_face(f0, n0);
      set_face(f1, n1);
      return true;
    }
    return false;
  }

  Assembly& out_;
  const SurfaceNormals& normals_;
  std::vector<std::vector<std::uint32_t>> faces_of_;
  double min_quality_, min_angle_; // what a triangle made must reach
};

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
  LineEdgeInserter inserter(out, normals);
  std::size_t flips = 0;
  for (std::uint64_t key : wanted)
  {
    const std::uint32_t a = detail::edge_key_first(key), b = detail::edge_key_second(key);
    if (!inserter.joined(a, b))
    {
      const std::size_t from_a = inserter.insert(a, b);
      flips += from_a > 0 ? from_a : inserter.insert(b, a);
    }
  }
  return flips;
}

} // namespace kcvt::stitch_detail
