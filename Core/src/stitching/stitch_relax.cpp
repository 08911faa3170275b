// Stitcher, the relaxation of the stitch vertices (beyond the paper, DESIGN §8.8): Gauss-Seidel
// tangential Laplacian, each move projected back onto S (CGAL AABB tree) and kept only if
// it raises the smallest angle of the vertex's fan without lowering its smallest Q or
// turning a face by 60 degrees or more (in the dual's clean-up, else half and a quarter of
// the step are tried), so the connectivity (and hence the topology) never changes. Sequential on
// purpose: the sweeps touch a few thousand vertices, and a fixed order keeps the result
// deterministic.
#include "cvt/border_cvt.h"
#include "stitching/stitch_detail.h"
#include "stitching/stitch_relax_mesh.h"
#include "stitching/surface_normals.h"
#include "util/edge_key.h"

#include "kcvt/metrics.h"

#include "mesh/triangle_distance_tree.h"

#include <algorithm>
#include <cstdint>
#include <memory>

namespace kcvt::stitch_detail
{

std::vector<std::uint8_t> movable_vertices(const TriangleMesh& m,
  const std::vector<StitchFaceKind>& face_kind)
{
  std::vector<std::uint8_t> movable(m.n_vertices(), 0);
  for (std::size_t f = 0; f < m.n_faces(); ++f)
  {
    if (face_kind[f] != StitchFaceKind::Piece)
    {
      for (auto c : m.triangles[f])
      {
        movable[c] = 1;
      }
    }
  }
  detail::for_each_edge_count(m.triangles,
    [&](std::uint64_t e, std::size_t faces)
    {
      if (faces != 2)
      {
        movable[detail::edge_key_first(e)] = 0;
        movable[detail::edge_key_second(e)] = 0;
      }
    });
  return movable;
}

namespace
{

//! The tangential Laplacian target of v projected onto S.
Vec3 laplacian_target(const RelaxMesh& r, std::size_t v)
{
  const TriangleMesh& m = r.m;
  const VertexNeighbors& vn = r.vn;
  Vec3 c{};
  for (std::uint32_t i = vn.offsets[v]; i < vn.offsets[v + 1]; ++i)
  {
    c += m.points[vn.neighbors[i]];
  }
  c = c / static_cast<double>(vn.offsets[v + 1] - vn.offsets[v]);
  const Vec3 n = r.fan_normal(v);
  Vec3 d = c - m.points[v];
  d = d - n * dot(d, n);
  return r.surface.closest_point(m.points[v] + d);
}

//! Moves v to \p target, or leaves it where it is when the move does not pass the checks of
//! the file comment. Returns whether it moved.
bool relax_vertex(RelaxMesh& r, std::size_t v, const Vec3& target, std::vector<Vec3>& old_normals)
{
  TriangleMesh& m = r.m;
  r.fan_normals(v, old_normals);
  const Vec3 saved = m.points[v];
  const auto before = r.fan_quality(v);
  const int inverted_before = r.fan_inverted(v);
  m.points[v] = target;
  const auto after = r.fan_quality(v);
  const bool ok = after.first > before.first && after.second >= before.second &&
    r.fan_keeps_orientation(v, old_normals);
  // With no triangle facing away from S before, a move that fails the checks is refused
  // whatever the moved fan's triangles do (none facing away: the checks decide; some: more
  // than before): their closest points on S are not needed.
  if (!ok && inverted_before == 0)
  {
    m.points[v] = saved;
    return false;
  }
  std::vector<std::int8_t>& moved = r.moved;
  const int inverted_after = r.moved_fan_inverted(v, moved);
  if (inverted_after != inverted_before)
  {
    // Untangling comes first: fewer triangles facing away from S, whatever the angles.
    if (inverted_after > inverted_before)
    {
      m.points[v] = saved;
      return false;
    }
    return r.keep_moved_fan(v, moved);
  }
  if (!ok)
  {
    m.points[v] = saved;
    return false;
  }
  return r.keep_moved_fan(v, moved);
}

//! relax_vertex() towards \p target, and in the dual's clean-up (with S's normals), when the
//! whole step is refused, half and a quarter of it (projected onto S): the Laplacian step of
//! a vertex at a cap or in a tangle often overshoots, a shorter one raises the worst angle.
//! The stitcher's relaxation keeps its single step.
void relax_vertex_or_shorter(RelaxMesh& r,
  std::size_t v,
  const Vec3& target,
  std::vector<Vec3>& old_normals)
{
  const Vec3 from = r.m.points[v];
  if (relax_vertex(r, v, target, old_normals) || !r.normals)
  {
    return;
  }
  for (double t : { 0.5, 0.25 })
  {
    if (relax_vertex(r, v, r.surface.closest_point(from + t * (target - from)), old_normals))
    {
      return;
    }
  }
}

} // namespace

void relax_stitch_vertices(Assembly& out,
  const TriangleMesh& surface,
  int iterations,
  const detail::BorderChains* border,
  const SurfaceNormals* normals,
  const detail::BorderChains* lines)
{
  // S's tree: the one that comes with its normals, else one of its own.
  std::unique_ptr<SurfaceNormals> own;
  if (!normals)
  {
    own = std::make_unique<SurfaceNormals>(surface);
  }
  RelaxMesh r = RelaxMesh::of(out, normals ? *normals : *own, normals);
  const std::vector<std::uint8_t> movable = movable_vertices(r.m, out.face_kind);
  MeshBorder mb;
  std::vector<detail::ChainPosition> at;
  if (border)
  {
    mb = mesh_border(r.m.triangles, r.m.n_vertices());
    at = detail::locate_seeds(*border, r.m.points);
  }
  LinePositions on_line(out, lines, r.m.points);
  std::vector<Vec3> old_normals;
  for (int it = 0; it < iterations; ++it)
  {
    for (std::size_t v = 0; v < r.m.n_vertices(); ++v)
    {
      const auto u = static_cast<std::uint32_t>(v);
      if (out.is_locked(u))
      { // on a feature line of S (DESIGN §23.4): along it only, a corner not at all
        const detail::ChainPosition p = on_line.empty() || out.is_fixed(u)
          ? detail::ChainPosition{}
          : line_slide_target(*lines, on_line.neighbours, on_line.at, r.m.points, u);
        if (p.valid() && relax_vertex(r, v, lines->point(p), old_normals))
        {
          on_line.at[v] = p;
        }
        continue;
      }
      if (movable[v] && r.vn.offsets[v] != r.vn.offsets[v + 1])
      {
        relax_vertex_or_shorter(r, v, laplacian_target(r, v), old_normals);
      }
      else if (border && at[v].valid())
      { // a border vertex on S's border slides along it
        const detail::ChainPosition p = slide_target(*border, mb, at, r.m.points, u);
        if (p.valid())
        {
          relax_vertex(r, v, border->point(p), old_normals);
          at[v] = r.m.points[v] == border->point(p) ? p : at[v];
        }
      }
    }
  }
  out.points = std::move(r.m.points);
}

} // namespace kcvt::stitch_detail
