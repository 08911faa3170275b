#ifndef KCVT_FEATURES_H
#define KCVT_FEATURES_H
//! \file features.h
//! \brief Sharp creases, corners and feature polylines of a triangle mesh, and its border
//! edges (DESIGN §21).
//!
//! An edge is *sharp* when it has exactly two faces and the angle between their unit
//! normals (the dihedral angle's deviation from flat, 0 on a plane, 90 degrees on a
//! cube's edge) is above the feature angle. Normals are taken so that both faces see the
//! edge the same way: a pair of faces that traverse their common edge in the same
//! direction (an inconsistently oriented pair) is compared with one normal reversed.
//! A face whose normal is zero (area at most 1e-12 times its longest squared edge, or a
//! repeated corner, as analyse_topology() counts degenerate faces) makes no edge sharp.
//! Edges with one face are *border* edges, reported apart; edges with more than two faces
//! (non-manifold) are neither.
//!
//! A *corner* is a vertex whose feature valence (sharp edges at it) is 1 (a line ends) or
//! at least 3 (lines meet), or is 2 with a turn: the angle between the directions of its
//! two sharp edges, followed through the vertex, is above the feature angle. The sharp
//! edges are chained into polylines that end at corners; a chain without a corner is a
//! closed loop.
//!
//! Cost: O(F log F) (a sort of the 3F half-edges), no allocation per face beyond that.

#include "kcvt/mesh.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace kcvt
{

//! An undirected mesh edge, lower vertex index first.
using MeshEdge = std::array<std::uint32_t, 2>;

//! Parameters of detect_features().
struct FeatureParams
{
  //! An edge is sharp when the angle between its two face normals is above this (degrees),
  //! and a line turning by more than this at a vertex makes it a corner. 0 turns the
  //! detection off (no sharp edge, corner or polyline; border edges are still reported).
  //! Default 40.
  double feature_angle_deg = 40;
};

//! A chain of sharp edges.
struct FeaturePolyline
{
  //! Vertex indices along the line. A line between corners starts and ends at a corner
  //! (the same one when the line comes back to it); a closed loop (no corner on it)
  //! repeats its first vertex at the end. So an n-edge line has n + 1 entries.
  std::vector<std::uint32_t> vertices;
  bool closed = false; //!< true for a loop without a corner
};

//! What detect_features() finds. Every list is in a deterministic order: edges sorted
//! lexicographically, corners ascending, polylines as documented below.
struct FeatureSet
{
  std::vector<MeshEdge> sharp_edges;  //!< sorted (a < b, then lexicographic)
  std::vector<MeshEdge> border_edges; //!< edges with exactly one face, sorted
  std::vector<std::uint32_t> corners; //!< ascending
  //! Feature valence (sharp edges at the vertex) per vertex (size n_vertices).
  std::vector<std::uint32_t> valence;
  //! Lines from the corners first: for each corner in ascending order, one line per sharp
  //! edge not yet visited, leaving along the edge to the lowest neighbour first. Then the
  //! closed loops, each starting at its lowest vertex towards its lower neighbour, in
  //! ascending order of that vertex.
  std::vector<FeaturePolyline> polylines;
};

//! Detects the sharp edges, corners and feature polylines of \p mesh, and its border edges
//! (see the file comment). The input is not modified.
//! \pre mesh valid (require_valid_input: faces, finite points, indices in range), else
//! InvalidInput.
//! \pre 0 <= params.feature_angle_deg <= 180, else InvalidInput.
FeatureSet detect_features(const TriangleMesh& mesh, const FeatureParams& params = {});

//! Throws InvalidInput ("<what>: feature edge 3 refers to vertex 120, the mesh has 100
//! vertices", or the same of a corner) when an edge or corner is out of range.
void require_feature_indices(const TriangleMesh& mesh,
  const std::vector<MeshEdge>& edges,
  const std::vector<std::uint32_t>& corners,
  const std::string& what);

} // namespace kcvt

#endif
