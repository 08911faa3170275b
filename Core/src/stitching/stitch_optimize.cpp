// The dual's clean-up, the poor fans (DESIGN §20.8.1): optimisation-based smoothing in the
// manner of Freitag and Ollivier-Gooch. The Laplacian relaxation (stitch_relax.cpp) moves a
// vertex to the centre of its neighbours, which is the wrong place for an obtuse triangle
// or a fan squeezed on one side; here the vertex of a poor fan moves to where the worst Q
// of its fan is highest instead: a pattern search in its tangent plane (kDirections
// directions, the step halved kLevels times while no direction helps), every trial point
// projected onto S and judged like a relaxation move (no face turned by 60 degrees or
// more, none facing away from S, the fan's smallest angle not lowered). The connectivity,
// and hence the topology, never changes. Sequential, in vertex order: deterministic.
#include "stitching/stitch_detail.h"
#include "stitching/stitch_relax_mesh.h"
#include "stitching/surface_normals.h"

#include "kcvt/metrics.h"

#include <cmath>

namespace kcvt::stitch_detail
{

namespace
{

//! Fans whose worst triangle has Q at or above this are left alone (the search only costs).
constexpr double kPoorQuality = 0.5;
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
  bool ok = r.fan_inverted(v) == 0;
  for (std::uint32_t i = r.vf.offsets[v]; ok && i < r.vf.offsets[v + 1]; ++i)
  {
    const Vec3 nn = r.normal(r.vf.faces[i]);
    const Vec3& no = old_normals[i - r.vf.offsets[v]];
    ok = dot(nn, no) > kMinNormalCos * norm(nn) * norm(no);
  }
  if (ok)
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

//! The pattern search of the file comment for v. Returns whether v moved.
bool optimize_vertex(RelaxMesh& r,
  const SurfaceNormals& normals,
  std::size_t v,
  std::vector<Vec3>& old_normals)
{
  const auto [angle0, q0] = r.fan_quality(v);
  if (q0 >= kPoorQuality || r.fan_inverted(v) > 0)
  {
    return false;
  }
  old_normals.clear();
  for (std::uint32_t i = r.vf.offsets[v]; i < r.vf.offsets[v + 1]; ++i)
  {
    old_normals.push_back(r.normal(r.vf.faces[i]));
  }
  const auto [e1, e2] = tangent_frame(r.fan_normal(v));
  double step = kFirstStep * mean_edge_length(r, v);
  Vec3 at = r.m.points[v];
  FanScore best{ true, angle0, q0 };
  for (int level = 0, steps = 0; level < kLevels && steps < kMaxSteps; ++steps)
  {
    Vec3 next = at;
    for (int k = 0; k < kDirections; ++k)
    {
      const double phi = 2.0 * M_PI * k / kDirections;
      const Vec3 p = normals.closest_point(at + step * (std::cos(phi) * e1 + std::sin(phi) * e2));
      const FanScore s = score_at(r, v, p, old_normals);
      if (s.valid && s.q > best.q && s.angle >= angle0)
      {
        best = s;
        next = p;
      }
    }
    if (next == at)
    {
      step *= 0.5;
      ++level;
    }
    at = next;
  }
  if (at == r.m.points[v])
  {
    return false;
  }
  r.m.points[v] = at;
  return true;
}

} // namespace

std::size_t optimize_poor_fans(Assembly& out, const SurfaceNormals& normals)
{
  RelaxMesh r{ TriangleMesh{ out.points, out.triangles }, {}, {}, normals.tree(), &normals };
  r.vf = compute_vertex_faces(r.m);
  r.vn = compute_vertex_neighbors(r.m);
  const std::vector<std::uint8_t> movable =
    movable_vertices(r.m, std::vector<StitchFaceKind>(r.m.n_faces(), StitchFaceKind::Strip));
  std::vector<Vec3> old_normals;
  std::size_t moved = 0;
  for (int sweep = 0; sweep < kSweeps; ++sweep)
  {
    std::size_t moved_now = 0;
    for (std::size_t v = 0; v < r.m.n_vertices(); ++v)
    {
      if (movable[v] && !out.is_locked(static_cast<std::uint32_t>(v)) &&
        r.vn.offsets[v] != r.vn.offsets[v + 1] && optimize_vertex(r, normals, v, old_normals))
      {
        ++moved_now;
      }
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
