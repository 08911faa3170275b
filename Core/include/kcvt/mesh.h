#ifndef KCVT_MESH_H
#define KCVT_MESH_H
//! \file mesh.h
//! \brief The triangle mesh every stage works on, and its face adjacency (DESIGN §1).

#include "kcvt/vec3.h"

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

namespace kcvt
{

//! "No element": a border edge's missing neighbour, an unset index.
constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

using Triangle = std::array<std::uint32_t, 3>;

//! An indexed triangle soup: positions and triangles. Nothing is assumed about manifoldness;
//! analyse_topology() (topology.h) says what it is.
struct TriangleMesh
{
  std::vector<Vec3> points;
  std::vector<Triangle> triangles;

  std::size_t n_vertices() const { return points.size(); }
  std::size_t n_faces() const { return triangles.size(); }
  //! Position of corner k (0..2) of face f.
  const Vec3& corner(std::size_t f, int k) const { return points[triangles[f][k]]; }
};

//! Axis-aligned bounding box.
struct BoundingBox
{
  Vec3 min{ std::numeric_limits<double>::max(),
    std::numeric_limits<double>::max(),
    std::numeric_limits<double>::max() };
  Vec3 max{ std::numeric_limits<double>::lowest(),
    std::numeric_limits<double>::lowest(),
    std::numeric_limits<double>::lowest() };
  void extend(const Vec3& p);
  bool empty() const { return min.x > max.x; }
  //! Length of the diagonal (0 for an empty box).
  double diagonal() const;
  Vec3 center() const { return (min + max) * 0.5; }
};

//! Bounding box of the mesh's points (all of them, referenced or not).
BoundingBox bounding_box(const TriangleMesh& mesh);

//! Area of face f.
double face_area(const TriangleMesh& mesh, std::size_t f);
//! Unit normal of face f (right-hand rule on its corners), zero when degenerate.
Vec3 face_normal(const TriangleMesh& mesh, std::size_t f);
//! Total area.
double surface_area(const TriangleMesh& mesh);
//! Mean length of the edges of all faces (each interior edge counted twice).
double mean_edge_length(const TriangleMesh& mesh);
//! Area-weighted vertex normals (unit; zero for unreferenced vertices).
std::vector<Vec3> vertex_normals(const TriangleMesh& mesh);

//! Face adjacency with geogram's corner convention:
//! adjacent[3f+k] = the face across edge (T[f][k], T[f][(k+1)%3]), kNone on a border edge
//! and on a non-manifold edge (shared by more than two faces).
struct FaceAdjacency
{
  std::vector<std::uint32_t> adjacent;
  std::uint32_t across(std::size_t f, int k) const { return adjacent[3 * f + k]; }
};
FaceAdjacency compute_face_adjacency(const TriangleMesh& mesh);

//! Vertex -> incident faces, compressed rows: faces of v are
//! faces[offsets[v] .. offsets[v+1]) in increasing face order (a face with a repeated
//! corner is listed once per corner).
struct VertexFaces
{
  std::vector<std::uint32_t> offsets;
  std::vector<std::uint32_t> faces;
};
VertexFaces compute_vertex_faces(const TriangleMesh& mesh);

//! The one-ring vertex neighbours of every vertex (itself excluded), compressed rows,
//! sorted ascending.
struct VertexNeighbors
{
  std::vector<std::uint32_t> offsets;
  std::vector<std::uint32_t> neighbors;
};
VertexNeighbors compute_vertex_neighbors(const TriangleMesh& mesh);

} // namespace kcvt

#endif
