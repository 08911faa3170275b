// Private structures shared by the stitcher's translation units (stitch_*.cpp).
#ifndef KCVT_STITCH_DETAIL_H
#define KCVT_STITCH_DETAIL_H

#include "kcvt/junctions.h"
#include "kcvt/stitching.h"

#include <cstdint>
#include <functional>
#include <set>
#include <vector>

namespace kcvt::stitch_detail
{

//! The soup being assembled, with global vertex ids.
struct Assembly
{
  std::vector<Vec3> points;
  std::vector<Triangle> triangles;
  std::vector<int> face_label;
  std::vector<StitchFaceKind> face_kind;
  std::vector<int> vertex_piece;
};

//! Boundary loops of all pieces, global vertex ids in loop order (piece on the left).
struct Boundaries
{
  std::vector<std::vector<std::uint32_t>> loops;
  std::vector<int> loop_piece;
  // Per global vertex (kNone when not on a loop).
  std::vector<std::uint32_t> loop_of, pos_in_loop, arc_of;
  std::vector<double> arc_distance;
  //! arc_vertices[2*arc + side]: boundary vertices labelled with that arc, side 0 from
  //! region_a's piece, side 1 from region_b's piece.
  std::vector<std::vector<std::uint32_t>> arc_vertices;
  std::size_t n_broken_walks = 0;
  std::size_t n_shared_vertices = 0;
};

//! One wedge of a junction, counter-clockwise order: region `label` between arc_cw and
//! arc_ccw. Its piece's boundary comes into the connector vertex along arc_ccw and leaves
//! along arc_cw.
struct Wedge
{
  int label = -1; // kOutside for the outside of a border vertex (not stored)
  std::uint32_t arc_cw = kNone, arc_ccw = kNone;
};

struct JunctionWedges
{
  std::vector<Wedge> wedges; // real regions only, ccw, starting after the border if any
  bool on_border = false;
};

// stitch_boundary.cpp
//! Appends piece meshes (bow-ties split, each component consistently oriented like the
//! majority of its faces) to the assembly; returns the number of split vertices.
std::size_t append_piece(Assembly& out,
  const TriangleMesh& w,
  int label,
  bool split_bowties,
  std::size_t& n_nonmanifold_edges,
  std::size_t& n_reoriented);
//! Boundary loops of the faces [0, n_faces) of the assembly.
Boundaries boundary_loops(const Assembly& out);
//! Labels every loop vertex by the nearest arc of its piece (CGAL AABB tree of segments),
//! then a 3-vertex majority filter; fills arc_vertices.
void label_boundary(Boundaries& b,
  const Assembly& out,
  const TriangleMesh& surface,
  const SegmentBoundaries& sb);
//! Wedges of every junction from the fan of its vertex in S.
std::vector<JunctionWedges> junction_wedges(const TriangleMesh& surface,
  const FaceAdjacency& adjacency,
  const std::vector<std::uint32_t>& labels,
  const SegmentBoundaries& sb);

// stitch_relax.cpp
//! Tangential Laplacian sweeps of the stitch faces' vertices, projected onto \p surface;
//! a move is kept only if it raises the smallest angle of the vertex's fan.
void relax_stitch_vertices(Assembly& out, const TriangleMesh& surface, int iterations);

//! Flips interior edges of stitch triangles where that raises the worse Q of the pair
//! (stitch_flip.cpp); returns the number of flips. Topology unchanged.
std::size_t flip_stitch_edges(Assembly& out, int max_sweeps);

//! Collapses the shortest edge of needle triangles where that keeps the topology (link
//! condition) and raises the worst Q around (stitch_improve.cpp); removes the vertices it
//! frees. Returns the number of collapses.
std::size_t collapse_needles(Assembly& out, int max_sweeps);

// stitch_fill.cpp
//! Zips mutually nearest leftover loops (gap < 1.5 mean edge) and fills the other gaps
//! that carry no edge of \p border_edges (undirected keys) with the polygon DP.
void fill_remaining_gaps(Assembly& out,
  const std::set<std::uint64_t>& border_edges,
  const StitchParams& params,
  StitchResult& result);
//! Fills result.validation from result.mesh (moved in) and the counters, with messages.
void validate_stitch(StitchResult& result, const TriangleMesh& surface, std::size_t n_broken_walks);

// stitch_zipper.cpp
//! Min-cost polygon triangulation; with \p edge_exists, chords that already are edges (and
//! triangles on repeated vertices) are forbidden; empty when nothing admissible remains.
std::vector<Triangle> triangulate_polygon(const std::vector<Vec3>& points,
  const std::vector<std::uint32_t>& polygon,
  double gamma,
  const std::function<bool(std::uint32_t, std::uint32_t)>& edge_exists);
double tri_cost(const Vec3& a, const Vec3& b, const Vec3& c, double gamma);
//! Strip between chain a (forward in its loop) and chain b (already reversed, same
//! direction): triangles appended to \p tris; returns the total cost.
double zip_strip(const std::vector<Vec3>& p,
  const std::vector<std::uint32_t>& a,
  const std::vector<std::uint32_t>& b,
  double gamma,
  ZipMethod method,
  std::vector<Triangle>* tris);
//! Cyclic zipper between two boundary loops facing each other (both in their own loop
//! order): start rungs near the point of minimal gap, each scored by its whole strip; the
//! best strip's triangles are appended. Returns its cost.
double cyclic_zip(const std::vector<Vec3>& p,
  const std::vector<std::uint32_t>& loop_a,
  const std::vector<std::uint32_t>& loop_b,
  const StitchParams& params,
  std::vector<Triangle>* tris);
//! Cost of n_beta greedy steps from rung (x[0], y[0]) along chains x, y.
double greedy_lookahead(const std::vector<Vec3>& p,
  const std::vector<std::uint32_t>& x,
  const std::vector<std::uint32_t>& y,
  int n_beta,
  double gamma);

} // namespace kcvt::stitch_detail

#endif
