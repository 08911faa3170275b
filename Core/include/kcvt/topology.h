#ifndef KCVT_TOPOLOGY_H
#define KCVT_TOPOLOGY_H
//! \file topology.h
//! \brief Validation and topological invariants of a triangle mesh (DESIGN §7, §9.1), and
//! the consistent orientation of an orientable one (DESIGN §18.4).

#include "kcvt/mesh.h"

#include <cstdint>
#include <string>
#include <vector>

namespace kcvt
{

//! What analyse_topology() finds. Counts refer to the vertices referenced by faces unless
//! the name says otherwise.
struct TopologyReport
{
  std::size_t n_vertices = 0; //!< referenced vertices
  std::size_t n_unreferenced_vertices = 0;
  std::size_t n_faces = 0;
  std::size_t n_edges = 0;                //!< distinct undirected edges (a -> a left out)
  std::size_t n_boundary_edges = 0;       //!< edges with exactly one face
  std::size_t n_boundary_loops = 0;       //!< connected components of the boundary-edge graph
  std::size_t n_nonmanifold_edges = 0;    //!< edges with more than two faces
  std::size_t n_nonmanifold_vertices = 0; //!< vertices whose faces form more than one fan
  std::size_t n_error_faces = 0;      //!< faces touching a non-manifold edge or vertex ("errors")
  std::size_t n_components = 0;       //!< vertex-connected components of the faces
  long long euler_characteristic = 0; //!< V - E + F
  bool consistently_oriented = true;  //!< every two-face edge is traversed both ways
  bool orientable = true;             //!< some flip of faces makes it consistently oriented
  //! Repeated corner index, or area <= 1e-12 times the longest squared edge.
  std::size_t n_degenerate_faces = 0;
  std::size_t n_duplicate_faces = 0;  //!< faces with the same vertex set as an earlier face
  std::size_t n_nonfinite_points = 0; //!< NaN or Inf coordinates (all points counted)
  //! 1 for each face touching a non-manifold edge or vertex, else 0 (size n_faces).
  std::vector<std::uint8_t> error_face;

  //! No non-manifold edge or vertex.
  bool is_manifold() const { return n_nonmanifold_edges == 0 && n_nonmanifold_vertices == 0; }
  //! Manifold, no boundary.
  bool is_closed_manifold() const { return is_manifold() && n_boundary_edges == 0; }
  //! Genus of an orientable manifold: (2*components - boundary loops - chi) / 2.
  double genus() const;
};

//! Computes every count of TopologyReport. Works on any soup (never throws on bad topology).
//! When a face refers to a point that does not exist, only n_faces and n_nonfinite_points
//! are computed and every face counts as degenerate.
TopologyReport analyse_topology(const TriangleMesh& mesh);

//! The fans of the faces around vertex \p v (faces joined when they share an edge incident
//! to v): per face vf.faces[vf.offsets[v] + i], its fan in 0..k-1, numbered by first
//! appearance. A manifold vertex has one fan.
std::vector<std::uint32_t> vertex_fans(const TriangleMesh& mesh,
  const VertexFaces& vf,
  std::size_t v);

//! What orient_faces() did.
struct OrientResult
{
  //! The input with the faces of its inconsistently oriented patches reversed as needed;
  //! its points and face order are the input's.
  TriangleMesh mesh;
  std::size_t reversed_faces = 0; //!< faces whose corners 1 and 2 were swapped
  std::size_t patches = 0;        //!< inconsistently oriented patches made consistent
};

//! Orients each patch of \p mesh (faces joined across edges of exactly two faces) whose
//! faces disagree somewhere (an edge traversed the same way by both its faces) but can
//! agree everywhere, as a mesh assembled from parts oriented each its own way: a closed
//! patch outward (positive signed volume), an open one as the larger part of its area
//! already is (ties: as its lowest face). Consistently oriented and non-orientable patches
//! are left as they are, so a consistently oriented mesh comes back identical. Edges of
//! three or more faces join nothing. Deterministic, O(F log F).
OrientResult orient_faces(const TriangleMesh& mesh);

//! The paper's "homeomorphic": W manifold and orientable, and its components, boundary
//! loops and Euler characteristic equal to S's.
bool homeomorphic(const TopologyReport& w, const TopologyReport& s);

//! One line per problem that makes the mesh unusable as input (no faces, NaN/Inf points,
//! indices out of range); empty when usable. Topological defects are not listed here.
std::vector<std::string> input_problems(const TriangleMesh& mesh);

//! Throws InvalidInput with the first input problem, prefixed with \p what.
void require_valid_input(const TriangleMesh& mesh, const std::string& what);

} // namespace kcvt

#endif
