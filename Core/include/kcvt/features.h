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
  //! The corners that are *knots* (add_line_knots(): bends of a line kept as output
  //! vertices), ascending; empty from detect_features().
  std::vector<std::uint32_t> knots;
};

//! Detects the sharp edges, corners and feature polylines of \p mesh, and its border edges
//! (see the file comment). The input is not modified.
//! \pre mesh valid (require_valid_input: faces, finite points, indices in range), else
//! InvalidInput.
//! \pre 0 <= params.feature_angle_deg <= 180, else InvalidInput.
FeatureSet detect_features(const TriangleMesh& mesh, const FeatureParams& params = {});

//! The FeatureSet of the given \p edges taken as sharp (creases given by a user): corners
//! and polylines as detect_features() finds them from its sharp edges, a line turning by
//! more than \p turn_angle_deg making a corner; border edges as detected. Edges are
//! normalised (lower index first), sorted and deduplicated. \pre indices in range
//! (InvalidInput).
FeatureSet features_from_edges(const TriangleMesh& mesh,
  std::vector<MeshEdge> edges,
  double turn_angle_deg = 40);

//! The edges of \p mesh that follow \p polylines (3D points, ParaView's Feature Edges or a
//! file's lines): each point goes to the nearest vertex of the mesh, which must be within
//! \p tolerance (absolute), and consecutive points are joined by the shortest path along the
//! mesh's edges (Dijkstra, Euclidean lengths). Throws InvalidInput ("feature line L, point
//! P is D from the surface, farther than the tolerance T"; "feature line L: points P and
//! P + 1 are not connected on the surface") otherwise.
std::vector<MeshEdge> edges_along_polylines(const TriangleMesh& mesh,
  const std::vector<std::vector<Vec3>>& polylines,
  double tolerance);

//! Adds to f.corners those of \p corners that are on an edge of \p f (feature valence > 0),
//! keeping f.corners ascending and unique; the polylines do not change.
void add_corners(FeatureSet& f, const std::vector<std::uint32_t>& corners);

//! \p features without its polylines shorter than \p min_spacings times the mean spacing at
//! their vertices (\p spacing per vertex): a crease shorter than that gets no seed of its
//! own between its ends, and on scans and organic meshes such short lines are noise
//! (DESIGN §23.1). The rest is chained again (features_from_edges() at \p turn_angle_deg);
//! its corners are those of \p features still on a kept edge and the new ends and meetings.
FeatureSet drop_short_lines(const TriangleMesh& mesh,
  const FeatureSet& features,
  const std::vector<double>& spacing,
  double min_spacings,
  double turn_angle_deg);

//! The corners a remesh of local spacing \p spacing (per vertex of \p mesh) keeps: in order
//! of feature valence (highest first), then index, a corner is dropped when one kept before
//! it is closer than \p factor times the smaller spacing of the two. Two output vertices
//! that much closer than the spacing make a needle whatever the rest of the mesh does
//! (DESIGN §23.1). Returns the kept corners, ascending. \pre spacing has a value per vertex.
std::vector<std::uint32_t> thin_corners(const TriangleMesh& mesh,
  const FeatureSet& features,
  const std::vector<double>& spacing,
  double factor);

//! The *knots* of the lines of \p features (DESIGN §23.10): the vertices inside a polyline
//! where it turns by more than \p min_turn_deg (the crease bends there, and an output edge
//! across the bend cuts it) whose neighbouring bends (or the line's ends) along it are at
//! least \p factor times the local spacing away (the spacing resolves the bend), and that
//! are not within that distance of an edge of another line or of an edge of
//! \p other_creases that is on no line (a crease the thinning dropped). They are taken in
//! order of turn (largest first, then index), one dropped when a corner of \p features or a
//! knot kept before it is closer than \p factor times the smaller spacing of the two, as
//! thin_corners() does. Returns the kept knots, ascending.
std::vector<std::uint32_t> add_line_knots(const TriangleMesh& mesh,
  const FeatureSet& features,
  const std::vector<double>& spacing,
  double factor,
  double min_turn_deg,
  const std::vector<MeshEdge>& other_creases = {});

//! The sharp edges a remesh of local spacing \p spacing keeps: the polylines in order of
//! length (longest first, then index), an edge is dropped when its midpoint is closer than
//! \p factor times its spacing (the smaller at its ends) to an edge kept before it of
//! another polyline, other than within that distance of a vertex the two polylines share.
//! Two lines that close (the two creases of a chamfer or a blade's edge narrower than the
//! spacing, two lines meeting at a small angle) would make slivers between their vertices;
//! only one is kept there (DESIGN §23.1). Where a line is cut so (a kept edge next to a
//! dropped one), the cut end then goes back, edge by edge, until its vertex is at least
//! \p end_factor times its spacing from the edges kept before of other lines (the end of a
//! line is a vertex of the output, which the corner rule keeps that far from others;
//! \p end_factor below \p factor counts as \p factor). Returns the kept edges, sorted.
std::vector<MeshEdge> thin_feature_lines(const TriangleMesh& mesh,
  const FeatureSet& features,
  const std::vector<double>& spacing,
  double factor,
  double end_factor = 0);

//! Throws InvalidInput ("<what>: feature edge 3 refers to vertex 120, the mesh has 100
//! vertices", or the same of a corner) when an edge or corner is out of range.
void require_feature_indices(const TriangleMesh& mesh,
  const std::vector<MeshEdge>& edges,
  const std::vector<std::uint32_t>& corners,
  const std::string& what);

} // namespace kcvt

#endif
