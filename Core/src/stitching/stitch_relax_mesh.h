// Private to Core/src/stitching: the mesh the relaxation (stitch_relax.cpp, DESIGN §8.8) and
// the worst-fan optimisation (stitch_optimize.cpp, DESIGN §20.8) move vertices of: its
// incidences, S's tree for the closest points, and the fan measures both judge a move by.
#ifndef KCVT_STITCH_RELAX_MESH_H
#define KCVT_STITCH_RELAX_MESH_H

#include "stitching/stitch_detail.h"
#include "stitching/surface_normals.h"

#include "kcvt/mesh.h"
#include "kcvt/metrics.h"

#include <cstdint>
#include <utility>
#include <vector>

namespace kcvt::stitch_detail
{

// CGAL's own distance functors (not triangle_distance_tree.h's faster ones): the relaxed
// positions depend on the exact closest points.
using Tree = SurfaceNormals::Tree;

//! Vertices of faces of another kind than StitchFaceKind::Piece that are on no border or
//! non-manifold edge (every edge around them has two faces).
std::vector<std::uint8_t> movable_vertices(const TriangleMesh& m,
  const std::vector<StitchFaceKind>& face_kind);

//! The mesh being relaxed, with its incidences and the tree of S.
struct RelaxMesh
{
  TriangleMesh m;
  VertexFaces vf;
  VertexNeighbors vn;
  const Tree& tree;
  const SurfaceNormals* normals;

  //! Triangles of the fan of v that face away from S (0 without S's normals).
  int fan_inverted(std::size_t v) const
  {
    int n = 0;
    for (std::uint32_t i = vf.offsets[v]; normals && i < vf.offsets[v + 1]; ++i)
    {
      const Triangle& t = m.triangles[vf.faces[i]];
      const Vec3 &a = m.points[t[0]], &b = m.points[t[1]], &c = m.points[t[2]];
      n += dot(cross(b - a, c - a), normals->at((a + b + c) / 3.0)) < 0 ? 1 : 0;
    }
    return n;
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

} // namespace kcvt::stitch_detail

#endif
