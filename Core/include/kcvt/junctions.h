#ifndef KCVT_JUNCTIONS_H
#define KCVT_JUNCTIONS_H
//! \file junctions.h
//! \brief The JUNCTIONS table and the boundary arcs between segments (paper section 4,
//! DESIGN §4.6), built from a per-face labelling before remeshing; the stitcher consumes
//! them.
//!
//! Conventions.
//! - Labels are segment ids >= 0; kOutside (-1) stands for "no face" beyond a border edge
//!   of the mesh, so arcs on the mesh border have region_b == kOutside.
//! - Cyclic order around a vertex follows the orientation of the faces: counter-clockwise
//!   seen from the side the face normals (right-hand rule) point to. It is well defined
//!   for consistently oriented meshes; otherwise it follows the first face's orientation.
//! - An arc is a maximal chain of region-boundary edges between the same two regions
//!   a < b (or b == kOutside) that does not pass through a junction. Its polyline runs
//!   along region_a's boundary in region_a's orientation: for consistently oriented
//!   meshes, each segment (polyline[i], polyline[i+1]) is an edge of a face of region_a
//!   traversed in that face's corner order, so region_a lies on the left (seen from the
//!   normal side) and region_b on the right. Region_b's boundary runs the other way.

#include "kcvt/mesh.h"

#include <cstdint>
#include <vector>

namespace kcvt
{

//! The label of the outside of the mesh, beyond its border edges.
constexpr std::int32_t kOutside = -1;

//! A vertex where the label sequence around it changes at least 3 times (cyclically): >= 3
//! distinct labels (kOutside counts as one on border vertices), or a pinch where a region
//! touches itself ("a b a b"); or a non-manifold vertex (several fans of faces) around
//! which at least 2 labels appear.
struct Junction
{
  std::uint32_t vertex = kNone;
  Vec3 position;
  //! Labels of the wedges around the vertex in cyclic order (consecutive repeats collapsed;
  //! on a border vertex the sequence starts right after the border, with kOutside first).
  //! At a non-manifold vertex: the sequences of its fans one after the other, each
  //! collapsed on its own.
  std::vector<std::int32_t> labels;
  bool on_border = false;
  //! Junctions joined (transitively) by one-edge arcs and carrying the same set of labels
  //! share a cluster id (DESIGN §4.6: "merged into one junction"); 0..n_clusters-1, in the
  //! order of each cluster's first junction.
  std::uint32_t cluster = 0;
};

//! One boundary arc between region_a and region_b.
struct Arc
{
  std::int32_t region_a = 0; //!< the smaller label, always a real region (>= 0)
  std::int32_t region_b = 0; //!< > region_a, or kOutside for an arc on the mesh border
  //! Index among the arcs of the same pair (region_a, region_b), in the order they are
  //! found (separates multiple components of ∂M_a ∩ ∂M_b).
  std::uint32_t component = 0;
  //! Indices into SegmentBoundaries::junctions; kNone for a closed arc.
  std::uint32_t junction_begin = kNone;
  std::uint32_t junction_end = kNone;
  //! Vertex ids along the arc. Open arcs run from junction_begin's vertex to
  //! junction_end's vertex (both included); closed arcs list each vertex once (the last
  //! connects back to the first).
  std::vector<std::uint32_t> polyline;
  //! Per segment of the polyline: the halfedge 3*f+k of region_a's face f whose edge
  //! (T[f][k], T[f][(k+1)%3]) it is.
  std::vector<std::uint32_t> halfedges;
  bool closed = false;
};

//! The JUNCTIONS table and every boundary arc.
struct SegmentBoundaries
{
  std::vector<Junction> junctions; //!< sorted by vertex id
  std::vector<Arc> arcs;           //!< ordered by the smallest halfedge 3f+k of each
  std::size_t n_clusters = 0;
};

//! Builds junctions and arcs for a per-face labelling.
//! \pre labels.size() == mesh.n_faces() and every label < 2^31 (InvalidInput); \p adjacency
//! computed from \p mesh; the mesh has no non-manifold edge (not checked; non-manifold
//! vertices are handled fan by fan, the fans being found through their edges).
SegmentBoundaries compute_segment_boundaries(const TriangleMesh& mesh,
  const FaceAdjacency& adjacency,
  const std::vector<std::uint32_t>& labels);

} // namespace kcvt

#endif
