// Stitcher, part 5 (beyond the paper): edge flips and needle collapses over the stitched
// surface, after the relaxation.
//
// Flips: an interior edge (of a stitch triangle or not) is flipped when the two new triangles have
// a better worst quality Q than the two old ones, the new edge does not exist yet (the mesh stays
// manifold; V, E and F, hence the topology, do not change), the new triangles keep the orientation
// and they fold no more than 25 degrees or than the old pair did. Strips are triangulated chain by
// chain (optimal for their own cost, eq. 6), so the best diagonal of a quad that straddles a strip
// and its neighbour is often the other one. Sequential sweeps in edge order: deterministic.
//
// Collapses: a needle (a triangle with an angle below 20 degrees whose shortest edge is
// under 0.6 times its next one) loses its shortest edge when the link condition holds (the
// two ends share exactly the two opposite vertices: the collapse keeps the surface a
// manifold of the same topology, V - E + F drops by 1 - 3 + 2 = 0), no face around turns
// over and the worst Q around gets better. The kept vertex goes to whichever of the two
// ends or their midpoint gives the best fan.
#include "stitching/stitch_detail.h"

#include "kcvt/metrics.h"

#include <algorithm>
#include <map>
#include <set>
#include <unordered_map>

namespace kcvt::stitch_detail
{
namespace
{

double worst_quality(const Vec3& a,
  const Vec3& b,
  const Vec3& c,
  const Vec3& d,
  const Vec3& e,
  const Vec3& f)
{
  return std::min(triangle_quality(a, b, c), triangle_quality(d, e, f));
}

Vec3 unit_normal(const Vec3& a, const Vec3& b, const Vec3& c)
{
  return normalized(cross(b - a, c - a));
}

} // namespace

std::size_t flip_stitch_edges(Assembly& out, int max_sweeps)
{
  // The new pair may fold by this much (or as much as the old pair did).
  const double cos_limit = std::cos(25.0 * 3.14159265358979323846 / 180.0);
  // Only edges of a triangle worse than this are tried: better pairs gain little.
  constexpr double kCandidateQ = 0.7;
  const auto key = [](std::uint32_t a, std::uint32_t b)
  { return (static_cast<std::uint64_t>(a) << 32) | b; };
  // Directed edge -> its face; kNone when two faces run the same way (a non-manifold or
  // inconsistently oriented edge: never flipped).
  std::unordered_map<std::uint64_t, std::uint32_t> directed;
  directed.reserve(4 * out.triangles.size());
  for (std::uint32_t f = 0; f < out.triangles.size(); ++f)
  {
    const Triangle& t = out.triangles[f];
    for (int k = 0; k < 3; ++k)
    {
      const auto [it, fresh] = directed.emplace(key(t[k], t[(k + 1) % 3]), f);
      if (!fresh)
      {
        it->second = kNone;
      }
    }
  }
  const auto quality = [&](std::uint32_t f)
  {
    const Triangle& t = out.triangles[f];
    return triangle_quality(out.points[t[0]], out.points[t[1]], out.points[t[2]]);
  };
  std::vector<std::uint64_t> candidates;
  const auto add_edges = [&](std::uint32_t f)
  {
    if (quality(f) < kCandidateQ)
    {
      const Triangle& t = out.triangles[f];
      for (int k = 0; k < 3; ++k)
      {
        const std::uint32_t a = t[k], b = t[(k + 1) % 3];
        candidates.push_back(key(std::min(a, b), std::max(a, b)));
      }
    }
  };
  for (std::uint32_t f = 0; f < out.triangles.size(); ++f)
  {
    add_edges(f);
  }
  std::size_t n_flips = 0;
  for (int sweep = 0; sweep < max_sweeps && !candidates.empty(); ++sweep)
  {
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    const std::vector<std::uint64_t> todo = std::move(candidates);
    candidates.clear();
    std::size_t flips = 0;
    for (const std::uint64_t e : todo)
    {
      const auto a = static_cast<std::uint32_t>(e >> 32), b = static_cast<std::uint32_t>(e);
      const auto i0 = directed.find(key(a, b)), i1 = directed.find(key(b, a));
      if (i0 == directed.end() || i1 == directed.end() || i0->second == kNone ||
        i1->second == kNone)
      {
        continue; // a border edge, or one that is not a clean two-face edge
      }
      const std::uint32_t f0 = i0->second, f1 = i1->second;
      // f0 = (a, b, c), f1 = (b, a, d) up to rotation.
      const auto opposite = [&](std::uint32_t f)
      {
        for (std::uint32_t v : out.triangles[f])
        {
          if (v != a && v != b)
          {
            return v;
          }
        }
        return kNone;
      };
      const std::uint32_t cv = opposite(f0), dv = opposite(f1);
      if (cv == kNone || dv == kNone || cv == dv || directed.count(key(cv, dv)) ||
        directed.count(key(dv, cv)))
      {
        continue;
      }
      const Vec3 &pa = out.points[a], &pb = out.points[b], &pc = out.points[cv],
                 &pd = out.points[dv];
      const double old_q = worst_quality(pa, pb, pc, pb, pa, pd);
      const double new_q = worst_quality(pa, pd, pc, pd, pb, pc);
      if (!(new_q > old_q + 1e-9))
      {
        continue;
      }
      // No turnover, and no fold sharper than the old pair's or than 25 degrees.
      const Vec3 n0 = unit_normal(pa, pb, pc), n1 = unit_normal(pb, pa, pd);
      const Vec3 m0 = unit_normal(pa, pd, pc), m1 = unit_normal(pd, pb, pc);
      const Vec3 mean = normalized(n0 + n1);
      if (!(dot(m0, mean) > 0.5) || !(dot(m1, mean) > 0.5) ||
        !(dot(m0, m1) >= std::min(dot(n0, n1), cos_limit)))
      {
        continue;
      }
      const StitchFaceKind kind =
        out.face_kind[f0] != StitchFaceKind::Piece ? out.face_kind[f0] : out.face_kind[f1];
      out.triangles[f0] = { a, dv, cv };
      out.triangles[f1] = { dv, b, cv };
      out.face_kind[f0] = out.face_kind[f1] = kind;
      // f0 now runs a->d, d->c, c->a; f1 runs d->b, b->c, c->d.
      directed.erase(key(a, b));
      directed.erase(key(b, a));
      directed[key(a, dv)] = f0;
      directed[key(dv, cv)] = f0;
      directed[key(b, cv)] = f1;
      directed[key(cv, dv)] = f1;
      add_edges(f0);
      add_edges(f1);
      ++flips;
    }
    n_flips += flips;
    if (flips == 0)
    {
      break;
    }
  }
  return n_flips;
}

} // namespace kcvt::stitch_detail

namespace kcvt::stitch_detail
{

std::size_t collapse_needles(Assembly& out, int max_sweeps)
{
  constexpr double kNeedleAngleDeg = 20.0, kShortRatio = 0.6;
  std::size_t n_collapses = 0;
  for (int sweep = 0; sweep < max_sweeps; ++sweep)
  {
    const std::size_t nv = out.points.size();
    std::vector<std::vector<std::uint32_t>> vfaces(nv);
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> edge_count;
    for (std::uint32_t f = 0; f < out.triangles.size(); ++f)
    {
      for (int k = 0; k < 3; ++k)
      {
        const std::uint32_t a = out.triangles[f][k], b = out.triangles[f][(k + 1) % 3];
        vfaces[a].push_back(f);
        ++edge_count[{ std::min(a, b), std::max(a, b) }];
      }
    }
    std::vector<std::uint8_t> border(nv, 0);
    for (const auto& [e, c] : edge_count)
    {
      if (c != 2)
      {
        border[e.first] = border[e.second] = 1; // border or non-manifold: never collapsed
      }
    }
    const auto neighbours = [&](std::uint32_t v)
    {
      std::set<std::uint32_t> n;
      for (std::uint32_t f : vfaces[v])
      {
        for (std::uint32_t w : out.triangles[f])
        {
          if (w != v)
          {
            n.insert(w);
          }
        }
      }
      return n;
    };
    std::vector<std::uint8_t> touched(out.triangles.size(), 0), removed(out.triangles.size(), 0);
    std::size_t collapses = 0;
    for (std::uint32_t f = 0; f < out.triangles.size(); ++f)
    {
      if (touched[f])
      {
        continue;
      }
      const Triangle& t = out.triangles[f];
      const Vec3 &p0 = out.points[t[0]], &p1 = out.points[t[1]], &p2 = out.points[t[2]];
      if (!(triangle_min_angle_deg(p0, p1, p2) < kNeedleAngleDeg))
      {
        continue;
      }
      double len[3];
      for (int k = 0; k < 3; ++k)
      {
        len[k] = distance(out.points[t[k]], out.points[t[(k + 1) % 3]]);
      }
      const int k = static_cast<int>(std::min_element(len, len + 3) - len);
      const double next = std::min(len[(k + 1) % 3], len[(k + 2) % 3]);
      if (!(len[k] < kShortRatio * next))
      {
        continue;
      }
      const std::uint32_t a = t[k], b = t[(k + 1) % 3];
      if (border[a] || border[b])
      {
        continue;
      }
      // Link condition.
      std::vector<std::uint32_t> shared_faces, opposite;
      for (std::uint32_t g : vfaces[a])
      {
        const Triangle& u = out.triangles[g];
        if (u[0] == b || u[1] == b || u[2] == b)
        {
          shared_faces.push_back(g);
          for (std::uint32_t w : u)
          {
            if (w != a && w != b)
            {
              opposite.push_back(w);
            }
          }
        }
      }
      if (shared_faces.size() != 2 || opposite[0] == opposite[1])
      {
        continue;
      }
      const std::set<std::uint32_t> na = neighbours(a), nb = neighbours(b);
      std::vector<std::uint32_t> common;
      std::set_intersection(na.begin(), na.end(), nb.begin(), nb.end(), std::back_inserter(common));
      std::sort(opposite.begin(), opposite.end());
      if (common != opposite)
      {
        continue;
      }
      std::set<std::uint32_t> fan(vfaces[a].begin(), vfaces[a].end());
      fan.insert(vfaces[b].begin(), vfaces[b].end());
      bool busy = false;
      double old_worst = 2;
      for (std::uint32_t g : fan)
      {
        busy = busy || touched[g];
        const Triangle& u = out.triangles[g];
        old_worst = std::min(
          old_worst, triangle_quality(out.points[u[0]], out.points[u[1]], out.points[u[2]]));
      }
      if (busy)
      {
        continue;
      }
      const Vec3 candidates[3] = {
        out.points[a], out.points[b], (out.points[a] + out.points[b]) * 0.5
      };
      double best_worst = old_worst;
      int best = -1;
      for (int c = 0; c < 3; ++c)
      {
        double worst = 2;
        bool ok = true;
        for (std::uint32_t g : fan)
        {
          if (g == shared_faces[0] || g == shared_faces[1])
          {
            continue;
          }
          Vec3 q[3];
          for (int j = 0; j < 3; ++j)
          {
            const std::uint32_t w = out.triangles[g][j];
            q[j] = (w == a || w == b) ? candidates[c] : out.points[w];
          }
          const Triangle& u = out.triangles[g];
          const Vec3 before = unit_normal(out.points[u[0]], out.points[u[1]], out.points[u[2]]);
          const Vec3 after = unit_normal(q[0], q[1], q[2]);
          if (!(dot(before, after) > 0.5))
          {
            ok = false;
            break;
          }
          worst = std::min(worst, triangle_quality(q[0], q[1], q[2]));
        }
        if (ok && worst > best_worst + 1e-9)
        {
          best_worst = worst;
          best = c;
        }
      }
      if (best < 0)
      {
        continue;
      }
      out.points[a] = candidates[best];
      for (std::uint32_t g : fan)
      {
        touched[g] = 1;
        for (std::uint32_t& w : out.triangles[g])
        {
          w = w == b ? a : w;
        }
      }
      removed[shared_faces[0]] = removed[shared_faces[1]] = 1;
      ++collapses;
    }
    if (collapses == 0)
    {
      break;
    }
    n_collapses += collapses;
    std::size_t kept = 0;
    for (std::size_t f = 0; f < out.triangles.size(); ++f)
    {
      if (!removed[f])
      {
        out.triangles[kept] = out.triangles[f];
        out.face_kind[kept] = out.face_kind[f];
        out.face_label[kept] = out.face_label[f];
        ++kept;
      }
    }
    out.triangles.resize(kept);
    out.face_kind.resize(kept);
    out.face_label.resize(kept);
  }
  if (n_collapses > 0)
  {
    // Drop the vertices the collapses left unreferenced.
    std::vector<std::uint32_t> map(out.points.size(), kNone);
    for (const Triangle& t : out.triangles)
    {
      for (std::uint32_t v : t)
      {
        map[v] = 0;
      }
    }
    std::uint32_t next = 0;
    for (std::size_t v = 0; v < map.size(); ++v)
    {
      if (map[v] == 0)
      {
        map[v] = next;
        out.points[next] = out.points[v];
        out.vertex_piece[next] = out.vertex_piece[v];
        ++next;
      }
    }
    out.points.resize(next);
    out.vertex_piece.resize(next);
    for (Triangle& t : out.triangles)
    {
      for (std::uint32_t& v : t)
      {
        v = map[v];
      }
    }
  }
  return n_collapses;
}

} // namespace kcvt::stitch_detail
