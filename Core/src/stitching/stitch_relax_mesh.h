// Private to Core/src/stitching: the mesh the relaxation (stitch_relax.cpp, DESIGN §8.8) and
// the worst-fan optimisation (stitch_optimize.cpp, DESIGN §20.8) move vertices of: its
// incidences, S's tree for the closest points, and the fan measures both judge a move by.
#ifndef KCVT_STITCH_RELAX_MESH_H
#define KCVT_STITCH_RELAX_MESH_H

#include "cvt/border_cvt.h"
#include "stitching/stitch_detail.h"
#include "stitching/surface_normals.h"

#include "kcvt/mesh.h"
#include "kcvt/metrics.h"

#include <cstdint>
#include <utility>
#include <vector>

namespace kcvt::stitch_detail
{

//! Vertices of faces of another kind than StitchFaceKind::Piece that are on no border or
//! non-manifold edge (every edge around them has two faces).
std::vector<std::uint8_t> movable_vertices(const TriangleMesh& m,
  const std::vector<StitchFaceKind>& face_kind);

//! A face whose area vector went from \p before to \p after did not turn by 60 degrees or
//! more (kMinNormalCos). A face of zero area before (two of its corners at one point, as
//! two seeds projected onto one vertex of S leave) has no orientation to keep: any move
//! that gives it one passes (whether it faces S is judged apart).
inline bool keeps_orientation(const Vec3& before, const Vec3& after)
{
  const double nb = norm(before);
  return !(nb > 0) || dot(before, after) > kMinNormalCos * nb * norm(after);
}

//! The mesh being relaxed, with its incidences and S's closest points (SurfaceNormals: CGAL's
//! own distance functors, not triangle_distance_tree.h's faster ones; the relaxed positions
//! depend on the exact closest points).
struct RelaxMesh
{
  TriangleMesh m;
  VertexFaces vf;
  VertexNeighbors vn;
  const SurfaceNormals& surface; //!< S's closest points (CGAL's, DESIGN §20.9)
  const SurfaceNormals* normals;
  //! Per face: 1 when it faces away from S, 0 when not, -1 not known yet. Only a move of one
  //! of its vertices changes it, and relax_vertex() stores the moved fan's flags when it
  //! keeps a move: each face's closest point on S is looked up once per position.
  std::vector<std::int8_t> facing_away;
  std::vector<std::int8_t> moved; // scratch: the flags of a moved fan

  //! Whether face f faces away from S as it is now (false without S's normals).
  std::int8_t faces_away(std::uint32_t f) const
  {
    const Triangle& t = m.triangles[f];
    const Vec3 &a = m.points[t[0]], &b = m.points[t[1]], &c = m.points[t[2]];
    return dot(cross(b - a, c - a), normals->at((a + b + c) / 3.0)) < 0 ? 1 : 0;
  }
  //! Triangles of the fan of v that face away from S (0 without S's normals), from the
  //! stored flags.
  int fan_inverted(std::size_t v)
  {
    int n = 0;
    for (std::uint32_t i = vf.offsets[v]; normals && i < vf.offsets[v + 1]; ++i)
    {
      std::int8_t& flag = facing_away[vf.faces[i]];
      flag = flag < 0 ? faces_away(vf.faces[i]) : flag;
      n += flag;
    }
    return n;
  }
  //! The same after v moved: the flags of its fan in order in \p moved, not stored.
  int moved_fan_inverted(std::size_t v, std::vector<std::int8_t>& moved) const
  {
    moved.clear();
    int n = 0;
    for (std::uint32_t i = vf.offsets[v]; normals && i < vf.offsets[v + 1]; ++i)
    {
      moved.push_back(faces_away(vf.faces[i]));
      n += moved.back();
    }
    return n;
  }
  //! The moved fan's flags stored (the move is kept).
  bool keep_moved_fan(std::size_t v, const std::vector<std::int8_t>& moved)
  {
    for (std::size_t i = 0; i < moved.size(); ++i)
    {
      facing_away[vf.faces[vf.offsets[v] + i]] = moved[i];
    }
    return true;
  }

  //! The mesh of \p out's points and triangles, its incidences, no face's facing-away flag
  //! known yet; \p surface gives S's closest points, \p normals S's normals (or none: the
  //! same object serves the closest points, its normals are not asked).
  static RelaxMesh of(const Assembly& out,
    const SurfaceNormals& surface,
    const SurfaceNormals* normals)
  {
    RelaxMesh r{ TriangleMesh{ out.points, out.triangles }, {}, {}, surface, normals, {}, {} };
    r.facing_away.assign(r.m.n_faces(), -1);
    r.vf = compute_vertex_faces(r.m);
    r.vn = compute_vertex_neighbors(r.m);
    return r;
  }
  //! The area vectors of the faces of v's fan, in the order of vf, into \p out.
  void fan_normals(std::size_t v, std::vector<Vec3>& out) const
  {
    out.clear();
    for (std::uint32_t i = vf.offsets[v]; i < vf.offsets[v + 1]; ++i)
    {
      out.push_back(normal(vf.faces[i]));
    }
  }
  //! No face of v's fan turned by 60 degrees or more from \p before (its fan_normals() at an
  //! earlier position of v), keeps_orientation().
  bool fan_keeps_orientation(std::size_t v, const std::vector<Vec3>& before) const
  {
    for (std::uint32_t i = vf.offsets[v]; i < vf.offsets[v + 1]; ++i)
    {
      if (!keeps_orientation(before[i - vf.offsets[v]], normal(vf.faces[i])))
      {
        return false;
      }
    }
    return true;
  }

  //! Smallest angle and smallest Q of the fan of v.
  std::pair<double, double> fan_quality(std::size_t v) const
  {
    std::pair<double, double> r{ 180, 1 };
    for (std::uint32_t i = vf.offsets[v]; i < vf.offsets[v + 1]; ++i)
    {
      const Triangle& t = m.triangles[vf.faces[i]];
      const Vec3 &a = m.points[t[0]], &b = m.points[t[1]], &c = m.points[t[2]];
      r.first = std::min(r.first, triangle_min_angle_deg(a, b, c));
      r.second = std::min(r.second, triangle_quality(a, b, c));
    }
    return r;
  }
  //! The unit normal of the fan of v (the sum of its faces' area vectors).
  Vec3 fan_normal(std::size_t v) const
  {
    Vec3 n{};
    for (std::uint32_t i = vf.offsets[v]; i < vf.offsets[v + 1]; ++i)
    {
      n += normal(vf.faces[i]);
    }
    return normalized(n);
  }
  //! The area vector (twice the area, along the normal) of face f.
  Vec3 normal(std::uint32_t f) const
  {
    const Triangle& t = m.triangles[f];
    return cross(m.points[t[1]] - m.points[t[0]], m.points[t[2]] - m.points[t[0]]);
  }
};

//! Where the vertices on S's feature lines are (DESIGN §23.4): their line neighbours and
//! their positions on \p lines; empty without lines or line edges.
struct LinePositions
{
  LineNeighbours neighbours;
  std::vector<detail::ChainPosition> at;

  LinePositions(const Assembly& out,
    const detail::BorderChains* lines,
    const std::vector<Vec3>& points)
  {
    if (lines && !lines->empty() && !out.line_edges.empty())
    {
      neighbours = line_neighbours(out);
      at = detail::locate_seeds(*lines, points);
    }
  }
  bool empty() const { return at.empty(); }
};

} // namespace kcvt::stitch_detail

#endif
