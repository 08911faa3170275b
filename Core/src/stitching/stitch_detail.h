// Private interface of the stitcher (Core/src/stitching/). stitch_pieces() (stitching.cpp)
// runs the phases of DESIGN §8 in order on one StitchState; each phase and the kernels it
// uses are declared below under the file that defines them.
#ifndef KCVT_STITCH_DETAIL_H
#define KCVT_STITCH_DETAIL_H

#include "cvt/border_chains.h"
#include "kcvt/features.h"
#include "kcvt/junctions.h"
#include "kcvt/stitching.h"

#include "util/edge_key.h"

#include <cstdint>
#include <functional>
#include <set>
#include <unordered_set>
#include <utility>
#include <vector>

namespace kcvt::stitch_detail
{

class SurfaceNormals; // surface_normals.h

//! A move, flip or collapse is refused when it turns a face by 60 degrees or more: the
//! cosine between its old and its new normal must stay above this.
constexpr double kMinNormalCos = 0.5;
//! A triangle with Q below this is poor: the poor-fan optimisation moves its vertices, the
//! last clean-up step splits it (DESIGN §20.8.1, §20.8.3).
constexpr double kPoorFanQuality = 0.5;
//! A flip or collapse must raise the worst quality Q around by more than this.
constexpr double kMinQualityGain = 1e-9;

//! The soup being assembled, with global vertex ids.
struct Assembly
{
  std::vector<Vec3> points;
  std::vector<Triangle> triangles;
  std::vector<int> face_label;
  std::vector<StitchFaceKind> face_kind;
  std::vector<int> vertex_piece;
  //! The dual's clean-up with S's feature lines (DESIGN §23.4), empty without: per vertex
  //! 0 (free), kOnLine (on a feature line: it stays where it is) or kCorner (on a corner).
  std::vector<std::uint8_t> locked;
  //! The edges along the lines (edge_key()s of consecutive vertices of one line, a corner
  //! at its end included): never flipped or split; collapsed only into one of their ends
  //! (not a corner).
  std::unordered_set<std::uint64_t> line_edges;
  //! kKnot: on a knot of a line (DESIGN §23.10), a corner that the relaxation does not move
  //! but that collapses treat as any vertex on a line.
  static constexpr std::uint8_t kOnLine = 1, kCorner = 2, kKnot = 3;
  //! S's vertices whose corners are knots (DualAssemblyParams::feature_knots), ascending.
  std::vector<std::uint32_t> s_knots;

  bool is_locked(std::uint32_t v) const { return v < locked.size() && locked[v]; }
  bool is_corner(std::uint32_t v) const { return v < locked.size() && locked[v] == kCorner; }
  //! A corner or a knot: the relaxation and the vertex search leave it where it is.
  bool is_fixed(std::uint32_t v) const
  {
    return v < locked.size() && (locked[v] == kCorner || locked[v] == kKnot);
  }
  bool is_line_edge(std::uint32_t a, std::uint32_t b) const
  {
    return !line_edges.empty() && line_edges.count(detail::edge_key(a, b)) > 0;
  }
  void add_face(const Triangle& t, int label, StitchFaceKind kind)
  {
    triangles.push_back(t);
    face_label.push_back(label);
    face_kind.push_back(kind);
  }
};

//! The area vector (twice the area, along the normal) of triangle t of points p.
inline Vec3 area_vector(const std::vector<Vec3>& p, const Triangle& t)
{
  return cross(p[t[1]] - p[t[0]], p[t[2]] - p[t[0]]);
}

//! The undirected edges of a set of triangles, for triangulate_polygon()'s edge_exists.
struct EdgeSet
{
  std::unordered_set<std::uint64_t> keys;

  explicit EdgeSet(const std::vector<Triangle>& triangles)
  {
    for (const Triangle& t : triangles)
    {
      insert(t);
    }
  }
  void insert(const Triangle& t)
  {
    for (int k = 0; k < 3; ++k)
    {
      keys.insert(detail::edge_key(t[k], t[(k + 1) % 3]));
    }
  }
  bool contains(std::uint32_t u, std::uint32_t v) const
  {
    return keys.count(detail::edge_key(u, v)) > 0;
  }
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

//! A connector vertex on a boundary loop: its position in the loop and the arcs along
//! which the loop comes into it and leaves it.
struct ConnectorMark
{
  std::uint32_t pos = 0, arc_in = kNone, arc_out = kNone;
};

//! Chains of boundary vertices per side of an arc: [2*arc + side] (side as in
//! Boundaries::arc_vertices).
using ChainsPerArcSide = std::vector<std::vector<std::vector<std::uint32_t>>>;

//! What the phases of stitch_pieces() pass on to each other, in the order they fill it.
struct StitchState
{
  // Input (checked by stitch_pieces()).
  const TriangleMesh& surface;
  const std::vector<int>& face_label;
  const std::vector<PieceInput>& pieces;
  const StitchParams& params;
  std::vector<int> piece_of_label; //!< index into pieces per label of S, -1 when none

  // merge_degenerate_pieces(): the segmentation of S the stitch follows.
  FaceAdjacency adjacency;
  std::vector<std::uint8_t> degenerate;   //!< per label: dropped and merged into a neighbour
  std::vector<std::uint32_t> labels;      //!< per face of S, after the merge
  SegmentBoundaries segments;             //!< arcs and junctions of labels
  std::vector<TopologyReport> m_topology; //!< per label: M_i after the merge

  // assemble_pieces(), find_boundaries(), prefill_spurious_holes(), find_junction_wedges().
  Assembly assembly;
  Boundaries boundaries;
  std::vector<JunctionWedges> wedges; //!< per junction of segments

  // build_connectors(), cut_loops_into_chains(): W boundary edges on the border of S (undirected
  // keys, never filled), connector vertices per loop, chains to zip per arc side.
  std::set<std::uint64_t> border_edges;
  std::vector<std::vector<ConnectorMark>> marks;
  ChainsPerArcSide chains, cyclic;

  StitchResult result;

  StitchState(const TriangleMesh& surface_,
    const std::vector<int>& face_label_,
    const std::vector<PieceInput>& pieces_,
    const StitchParams& params_,
    std::vector<int> piece_of_label_)
    : surface(surface_)
    , face_label(face_label_)
    , pieces(pieces_)
    , params(params_)
    , piece_of_label(std::move(piece_of_label_))
  {
  }
  int n_labels() const { return static_cast<int>(piece_of_label.size()); }
};

//! Side of \p arc (0 or 1, as in Boundaries::arc_vertices) on which region \p label lies.
inline int arc_side(const SegmentBoundaries& sb, std::uint32_t arc, int label)
{
  return sb.arcs[arc].region_a == label ? 0 : 1;
}

//! Whether \p arc is an arc between two regions (not kNone, not on the border of S).
inline bool is_interior_arc(const SegmentBoundaries& sb, std::uint32_t arc)
{
  return arc != kNone && sb.arcs[arc].region_b != kOutside;
}

// stitch_assembly.cpp: the pieces, as the stitch starts from them (DESIGN §8.1, §8.5).
//! Marks the pieces that are missing or cover less than degenerate_area_ratio of M_i and
//! merges their regions into neighbours; fills the segmentation part of the state.
void merge_degenerate_pieces(StitchState& s);
//! Appends every non-degenerate piece (stray components dropped) to the assembly.
void assemble_pieces(StitchState& s);
//! Compares the loops and components of every W_i with M_i (result.piece_checks).
void check_pieces(StitchState& s);
//! Fills the smallest extra loops of a W_i that has more loops than M_i, then finds the
//! boundaries again.
void prefill_spurious_holes(StitchState& s);
//! Appends piece meshes (bow-ties split, each component consistently oriented like the
//! majority of its faces) to the assembly; returns the number of split vertices.
std::size_t append_piece(Assembly& out,
  const TriangleMesh& w,
  int label,
  bool split_bowties,
  std::size_t& n_nonmanifold_edges,
  std::size_t& n_reoriented);

// stitch_boundary.cpp: boundary loops, arc labels, junction wedges (DESIGN §8.1-8.2).
//! Boundary loops of the assembly, labelled by arc (boundary_loops(), label_boundary()).
void find_boundaries(StitchState& s);
//! The wedges of every junction (junction_wedges()).
void find_junction_wedges(StitchState& s);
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

// stitch_connectors.cpp (DESIGN §8.2).
//! At every junction with three or more pieces (two on the border of S), the min-cost
//! connector polygon over candidate vertices of the pieces, scored with the greedy
//! look-ahead along its arcs; marks its vertices on their loops.
void build_connectors(StitchState& s);

// stitch_strips.cpp (DESIGN §8.3-8.4).
//! Cuts every boundary loop into chains at its connector marks (a loop without marks goes
//! whole to its closed arc, or to the border of S).
void cut_loops_into_chains(StitchState& s);
//! Zips the two chains of every open arc and the two loops of every closed arc.
void zip_arcs(StitchState& s);

// stitch_triangulate.cpp: the triangulation kernels (paper section 4, DESIGN §8.2-8.4).
//! Min-cost polygon triangulation; with \p edge_exists, chords that already are edges (and
//! triangles on repeated vertices) are forbidden; empty when nothing admissible remains.
std::vector<Triangle> triangulate_polygon(const std::vector<Vec3>& points,
  const std::vector<std::uint32_t>& polygon,
  double gamma,
  const std::function<bool(std::uint32_t, std::uint32_t)>& edge_exists);
double tri_cost(const Vec3& a, const Vec3& b, const Vec3& c, double gamma);
//! The k entries of \p candidates nearest to \p x (by distance, then id).
std::vector<std::uint32_t> nearest_vertices(const std::vector<Vec3>& p,
  const std::vector<std::uint32_t>& candidates,
  const Vec3& x,
  std::size_t k);
//! Strip between chain a (forward in its loop) and chain b (already reversed, same
//! direction): triangles appended to \p tris; returns the total cost.
double zip_strip(const std::vector<Vec3>& p,
  const std::vector<std::uint32_t>& a,
  const std::vector<std::uint32_t>& b,
  double gamma,
  ZipMethod method,
  std::vector<Triangle>* tris);
//! Cyclic zipper between two boundary loops facing each other (both in their own loop
//! order): start rungs near the point of minimal gap (n_first on loop_a, n_alpha on
//! loop_b), each scored by its whole strip; the best strip's triangles are appended.
//! Returns its cost.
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

// stitch_fill.cpp (DESIGN §8.6).
//! Gaps left open (loops that carry no edge of border_edges): mutually nearest pairs of
//! loops facing each other (gap < fallback_zip_gap mean edges) are zipped cyclically, the
//! other gaps filled with the polygon DP (no edge created twice). Nothing when
//! fill_remaining_holes is off.
void fill_remaining_gaps(StitchState& s);

// stitch_relax.cpp (DESIGN §8.8).
//! Gauss-Seidel tangential Laplacian sweeps of the vertices of stitch faces that are on no
//! border or non-manifold edge, each move projected onto \p surface and kept only if it
//! raises the smallest angle of the vertex's fan, does not lower its smallest Q and turns
//! no face by 60 degrees or more (kMinNormalCos). Only points move.
//! With \p border (S's border chains, DESIGN §22), the vertices on the mesh's border slide
//! along S's border instead of staying: each to the point half way (in arc length) between
//! its two border neighbours, under the same checks. With \p normals (the dual's clean-up,
//! DESIGN §20.8), a move that leaves fewer triangles of the fan facing away from S is kept
//! whatever it does to the angles, and no move adds one, a refused move is tried again at
//! half and a quarter of its length; the closest points then come from its tree (S's), which
//! is not built again.
//! With \p lines (S's feature lines, DESIGN §23.4), a vertex on a line (out.locked) slides
//! along it to the point half way between its line neighbours, under the same checks;
//! corners and other locked vertices stay.
void relax_stitch_vertices(Assembly& out,
  const TriangleMesh& surface,
  int iterations,
  const detail::BorderChains* border = nullptr,
  const SurfaceNormals* normals = nullptr,
  const detail::BorderChains* lines = nullptr);

// stitch_optimize.cpp (DESIGN §20.8.1).
//! Moves each vertex of a poor fan (worst Q below 0.5) that is on no border or
//! non-manifold edge to the point of S near it where the fan's worst Q is highest, under
//! the relaxation's checks; only points move. With \p lines (S's feature lines, DESIGN
//! §23.4), a vertex on a line (out.locked) moves along its line instead, between its line
//! neighbours; corners stay. Returns the moves.
std::size_t optimize_poor_fans(Assembly& out,
  const SurfaceNormals& normals,
  const detail::BorderChains* lines = nullptr);

// stitch_border.cpp (DESIGN §22): the mesh's border against S's.
//! Per vertex: the previous and next vertex along the mesh's border edges as its faces run
//! them (kNone when it is on no border edge or on more than one pair).
struct MeshBorder
{
  std::vector<std::uint32_t> prev, next;
  bool on(std::uint32_t v) const { return prev[v] != kNone && next[v] != kNone; }
};
MeshBorder mesh_border(const std::vector<Triangle>& triangles, std::size_t n_points);
//! Where border vertex v slides to: the point of S's border half way between its border
//! neighbours along the chain that holds all three (the way round nearer to v on a loop);
//! invalid when they are not on one chain. \p at: chain positions per vertex.
detail::ChainPosition slide_target(const detail::BorderChains& border,
  const MeshBorder& mb,
  const std::vector<detail::ChainPosition>& at,
  const std::vector<Vec3>& points,
  std::uint32_t v);
//! Vertices on the mesh's border that are not on S's (a seed inserted near S's border whose
//! cell reaches it) go onto it: half way between their border neighbours when those are on
//! one chain, else to its nearest point, unless that point is taken or the move would turn
//! one of their faces by 60 degrees or more. Returns how many moved.
std::size_t move_border_vertices_onto_border(const detail::BorderChains& border,
  std::vector<Vec3>& points,
  const std::vector<Triangle>& triangles);

//! A border vertex v of the mesh that is off S's border, between border neighbours a and b
//! that are on it, is a notch: the mesh's border runs inland to v and back. Where the chord
//! a-b is closer to S's border than v (at kChordSamples points), a and b are not joined
//! yet, and face (v, a, b) agrees with S's normal at its centre (within 60 degrees) and
//! folds onto neither face of v's border edges, the face is added: v is inside, the border runs a-b
//! (DESIGN §22.5). The topology is kept (one edge and one face more; a border loop of three edges
//! is never closed). Returns the faces added.
std::size_t fill_border_notches(const detail::BorderChains& border,
  const SurfaceNormals& normals,
  Assembly& out);

//! Per vertex, its two neighbours along the lines (Assembly::line_edges), kNone unless it
//! has exactly two.
struct LineNeighbours
{
  std::vector<std::uint32_t> prev, next;
};
LineNeighbours line_neighbours(const Assembly& out);
//! Where line vertex v slides to: the point of its line half way (in arc length) between
//! its two line neighbours (a corner neighbour at the line's end); invalid when v is not
//! between two of them on one line. \p at: positions on \p lines per vertex.
detail::ChainPosition line_slide_target(const detail::BorderChains& lines,
  const LineNeighbours& ln,
  const std::vector<detail::ChainPosition>& at,
  const std::vector<Vec3>& points,
  std::uint32_t v);

//! Sets out.locked and out.line_edges from the points (a vertex is on a line or corner of
//! \p lines within kOnBorderTolerance of the diagonal) and returns how many are. Both stay
//! empty when \p lines is.
std::size_t lock_feature_vertices(const detail::BorderChains& lines, Assembly& out);

// stitch_line_edges.cpp (DESIGN §23.9).
//! Most flips restore_line_edges() makes for one line edge.
constexpr int kLineEdgeMaxFlips = 4;
//! Every line edge (a, b) (Assembly::line_edges) that no triangle has gets its edge by flips
//! of the edges that cross the segment from a to b (an edge (x, y) of a triangle at a with x
//! and y on either side of the plane through a and b along the fan's mean normal, crossed
//! between a and b; never a line edge), each flip's two triangles facing like S: at most
//! kLineEdgeMaxFlips, from a's side, else from b's. The flips are kept when they made the
//! edge and every triangle they made has Q and smallest angle at least the worst of the mesh
//! before, is not poor (Q at least kPoorFanQuality) and faces like S (normals within 60
//! degrees); else undone. Where no edge joins two consecutive vertices of a crease, the edges
//! between them cross it and the remesh cuts the crease off; the clean-up's flips only raise a poor
//! pair's worse Q. V, E, F and the topology do not change; face labels and kinds stay with their
//! slots. Returns the number of flips kept. Deterministic (line edges in key order).
std::size_t restore_line_edges(Assembly& out, const SurfaceNormals& normals);

// stitch_flip.cpp (DESIGN §8.9).
//! Flips interior edges of the triangles (piece or stitch) with Q < flip_candidate_quality
//! where that raises the worse Q of the pair, in sweeps (at most flip_max_sweeps). A
//! flipped pair takes the stitch kind of either face (Piece only if both were piece faces),
//! so piece faces can become stitch faces; face labels stay. Returns the number of flips.
//! V, E and F do not change. With \p normals (the dual's clean-up, DESIGN §20.8), S's normals
//! are the reference instead of the pair's mean normal: the new pair must agree with S
//! (normals within 60 degrees), and a pair with a triangle facing away from S is flipped
//! even without a quality gain.
std::size_t flip_stitch_edges(Assembly& out,
  const StitchParams& params,
  const SurfaceNormals* normals = nullptr);

// stitch_collapse.cpp (DESIGN §8.9).
//! Collapses the shortest edge of needle triangles (piece or stitch) where that keeps the
//! topology (link condition, no border) and raises the worst Q around, in sweeps (at most
//! collapse_max_sweeps); removes the faces and the vertices it frees (vertices renumbered).
//! Returns the number of collapses.
//! With \p at_border (the dual's clean-up, DESIGN §20.8), needles at the border go too, their
//! border vertices kept in place (see the file comment).
//! With \p caps (the dual's clean-up with S's feature lines, after a round of flips), caps
//! along the lines go too: see cap_on_a_line() in stitch_collapse.cpp (DESIGN §23.4).
std::size_t collapse_needles(Assembly& out,
  const StitchParams& params,
  bool at_border = false,
  bool caps = false);

// stitch_split.cpp (DESIGN §20.8).
//! Splits up to \p count of the longest edges with two faces and no border vertex, at most
//! one per face, at their midpoints projected onto S (\p surface: its tree); returns the
//! splits made. The topology does not change.
std::size_t split_long_edges(Assembly& out, const SurfaceNormals& surface, std::size_t count);
//! The dual's last clean-up step (DESIGN §20.8.3): the poor triangles (Q below
//! kPoorFanQuality) that the relaxation, the collapses and the flips left, worst first, get
//! their longest edge split where the four halves are better than the pair: their worst Q
//! higher, their smallest angle lower by 1 degree at most, none turned. Five places along
//! the edge are tried (its midpoint, and 0.1 and 0.2 of its length either side). The new vertex is
//! the edge's midpoint projected onto S, or on a feature line the point of the line half way (it is
//! a line vertex then). Edges with a border vertex stay. At most \p count splits; returns how many.
//! The topology does not change, and no split lowers the mesh's worst Q.
std::size_t split_poor_triangles(Assembly& out,
  const SurfaceNormals& surface,
  const detail::BorderChains& lines,
  std::size_t count);

// stitching.cpp (DESIGN §8.7).
//! Fills result.validation from result.mesh (moved in) and the counters, with messages.
void validate_stitch(StitchResult& result, const TriangleMesh& surface, std::size_t n_broken_walks);

} // namespace kcvt::stitch_detail

#endif
