// The dual's clean-up, the poor fans (DESIGN §20.8.1): optimisation-based smoothing in the
// manner of Freitag and Ollivier-Gooch. The Laplacian relaxation (stitch_relax.cpp) moves a
// vertex to the centre of its neighbours, which is the wrong place for an obtuse triangle
// or a fan squeezed on one side; here the vertex of a poor fan moves to where the worst Q
// of its fan is highest instead: a pattern search in its tangent plane (kDirections
// directions, the step halved kLevels times while no direction helps), every trial point
// projected onto S and judged like a relaxation move (no face turned by 60 degrees or
// more, none facing away from S, the fan's smallest angle not lowered). A vertex on a
// feature line (DESIGN §23.4) searches along its line the same way, without passing its
// line neighbours; corners stay. The connectivity, and hence the topology, never changes.
// Sequential, in vertex order: deterministic.
#include "stitching/stitch_detail.h"
#include "stitching/stitch_relax_mesh.h"
#include "stitching/surface_normals.h"

#include "kcvt/metrics.h"

#include <cmath>
#include <tuple>

namespace kcvt::stitch_detail
{

namespace
{

//! Directions of the pattern search, evenly spread in the tangent plane.
constexpr int kDirections = 8;
//! Step halvings once no direction raises the fan's worst Q.
constexpr int kLevels = 4;
//! The first step, a fraction of the mean length of the edges at the vertex.
constexpr double kFirstStep = 0.25;
//! Moves per vertex and sweep, and sweeps over the mesh (a moved vertex changes its
//! neighbours' fans).
constexpr int kMaxSteps = 16;
constexpr int kSweeps = 3;

struct FanScore
{
  bool valid = false;
  double angle = 0; //!< the fan's smallest angle, degrees
  double q = 0;     //!< the fan's smallest Q
};

//! The fan of v with v at p, or invalid when a face turns by kMinNormalCos or more from
//! \p old_normals or faces away from S.
FanScore score_at(RelaxMesh& r, std::size_t v, const Vec3& p, const std::vector<Vec3>& old_normals)
{
  const Vec3 saved = r.m.points[v];
  r.m.points[v] = p;
  FanScore s;
  // The turn test first: it is arithmetic, the facing-away test asks S's tree per face.
  if (r.fan_keeps_orientation(v, old_normals) && r.moved_fan_inverted(v, r.moved) == 0)
  {
    const auto [angle, q] = r.fan_quality(v);
    s = FanScore{ true, angle, q };
  }
  r.m.points[v] = saved;
  return s;
}

//! Two unit vectors spanning the plane orthogonal to the unit vector n.
std::pair<Vec3, Vec3> tangent_frame(const Vec3& n)
{
  const Vec3 axis = std::fabs(n.x) < 0.9 ? Vec3{ 1, 0, 0 } : Vec3{ 0, 1, 0 };
  const Vec3 e1 = normalized(cross(n, axis));
  return { e1, cross(n, e1) };
}

double mean_edge_length(const RelaxMesh& r, std::size_t v)
{
  double sum = 0;
  for (std::uint32_t i = r.vn.offsets[v]; i < r.vn.offsets[v + 1]; ++i)
  {
    sum += norm(r.m.points[r.vn.neighbors[i]] - r.m.points[v]);
  }
  return sum / static_cast<double>(r.vn.offsets[v + 1] - r.vn.offsets[v]);
}

//! The fan of v before a search: its worst angle and Q, and its faces' normals.
struct Fan
{
  double angle = 0, q = 0;
  std::vector<Vec3> normals;
};

//! Fills \p fan for v; false when v's fan is not poor or has a face facing away from S
//! (the relaxation untangles those).
bool poor_fan(RelaxMesh& r, std::size_t v, Fan& fan)
{
  std::tie(fan.angle, fan.q) = r.fan_quality(v);
  if (fan.q >= kPoorFanQuality || r.fan_inverted(v) > 0)
  {
    return false;
  }
  r.fan_normals(v, fan.normals);
  return true;
}

//! The search of the file comment from \p start: trials(at, step, try_point) offers the
//! trial positions around \p at, try_point(position, point) judges one. Returns the best
//! position (\p start when nothing beats v's fan).
template <class Position, class Trials>
Position pattern_search(RelaxMesh& r,
  std::size_t v,
  const Fan& fan,
  Position start,
  double step,
  const Trials& trials)
{
  Position at = start;
  FanScore best{ true, fan.angle, fan.q };
  for (int level = 0, steps = 0; level < kLevels && steps < kMaxSteps; ++steps)
  {
    bool moved = false;
    Position next = at;
    trials(at,
      step,
      [&](const Position& position, const Vec3& point)
      {
        const FanScore s = score_at(r, v, point, fan.normals);
        if (s.valid && s.q > best.q && s.angle >= fan.angle)
        {
          best = s;
          next = position;
          moved = true;
        }
      });
    if (!moved)
    {
      step *= 0.5;
      ++level;
    }
    at = next;
  }
  return at;
}

//! v to x, its fan's facing-away flags stored.
void move_to(RelaxMesh& r, std::size_t v, const Vec3& x)
{
  r.m.points[v] = x;
  r.moved_fan_inverted(v, r.moved);
  r.keep_moved_fan(v, r.moved);
}

//! A free vertex: kDirections directions in its tangent plane, projected onto S.
bool optimize_free_vertex(RelaxMesh& r, const SurfaceNormals& normals, std::size_t v, Fan& fan)
{
  if (!poor_fan(r, v, fan))
  {
    return false;
  }
  const auto [e1, e2] = tangent_frame(r.fan_normal(v));
  const Vec3 best = pattern_search(r,
    v,
    fan,
    r.m.points[v],
    kFirstStep * mean_edge_length(r, v),
    [&](const Vec3& at, double step, const auto& try_point)
    {
      for (int k = 0; k < kDirections; ++k)
      {
        const double phi = 2.0 * M_PI * k / kDirections;
        const Vec3 p = normals.closest_point(at + step * (std::cos(phi) * e1 + std::sin(phi) * e2));
        try_point(p, p);
      }
    });
  if (best == r.m.points[v])
  {
    return false;
  }
  move_to(r, v, best);
  return true;
}

//! A vertex on a feature line: both ways along it, never past a line neighbour (the edge
//! to each keeps its direction).
bool optimize_line_vertex(RelaxMesh& r,
  const detail::BorderChains& lines,
  LinePositions& on_line,
  std::size_t v,
  Fan& fan)
{
  const LineNeighbours& ln = on_line.neighbours;
  const detail::ChainPosition p = on_line.at[v];
  if (ln.prev[v] == kNone || ln.next[v] == kNone || !p.valid() ||
    lines.kind(p.chain) != detail::BorderChains::Kind::Feature || !poor_fan(r, v, fan))
  {
    return false;
  }
  const Vec3 x0 = r.m.points[v];
  const Vec3 &a = r.m.points[ln.prev[v]], &b = r.m.points[ln.next[v]];
  const detail::ChainPosition best = pattern_search(r,
    v,
    fan,
    p,
    kFirstStep * mean_edge_length(r, v),
    [&](const detail::ChainPosition& at, double step, const auto& try_point)
    {
      for (double ds : { -step, step })
      {
        const detail::ChainPosition q = lines.moved(at, ds);
        const Vec3 x = lines.point(q);
        if (dot(x - a, x0 - a) > 0 && dot(x - b, x0 - b) > 0)
        {
          try_point(q, x);
        }
      }
    });
  if (best.chain == p.chain && best.s == p.s)
  {
    return false;
  }
  move_to(r, v, lines.point(best));
  on_line.at[v] = best;
  return true;
}

} // namespace

std::size_t optimize_poor_fans(Assembly& out,
  const SurfaceNormals& normals,
  const detail::BorderChains* lines)
{
  RelaxMesh r = RelaxMesh::of(out, normals, &normals);
  const std::vector<std::uint8_t> movable =
    movable_vertices(r.m, std::vector<StitchFaceKind>(r.m.n_faces(), StitchFaceKind::Strip));
  LinePositions on_line(out, lines, r.m.points);
  Fan fan;
  std::size_t moved = 0;
  for (int sweep = 0; sweep < kSweeps; ++sweep)
  {
    std::size_t moved_now = 0;
    for (std::size_t v = 0; v < r.m.n_vertices(); ++v)
    {
      const auto u = static_cast<std::uint32_t>(v);
      if (!movable[v] || r.vn.offsets[v] == r.vn.offsets[v + 1] || out.is_fixed(u))
      {
        continue;
      }
      const bool ok = !out.is_locked(u) ? optimize_free_vertex(r, normals, v, fan)
        : !on_line.empty()              ? optimize_line_vertex(r, *lines, on_line, v, fan)
                                        : false;
      moved_now += ok ? 1 : 0;
    }
    moved += moved_now;
    if (moved_now == 0)
    {
      break;
    }
  }
  out.points = std::move(r.m.points);
  return moved;
}

} // namespace kcvt::stitch_detail
