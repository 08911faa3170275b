#ifndef KCVT_STITCHING_H
#define KCVT_STITCHING_H
//! \file stitching.h
//! \brief Stitching separately remeshed pieces W_i back into one mesh (paper section 4,
//! DESIGN §8): connector polygons at the junctions, optimal strips (zippers) along the
//! arcs, cyclic zippers along closed arcs, a min-cost polygon fill as the fallback for
//! any gap left; then (beyond the paper) a relaxation of the stitch vertices, needle
//! collapses and edge flips, a fit to S, and an explicit validation of the result.
//!
//! Conventions. Each W_i is consistently oriented like S (its boundary halfedges run with
//! W_i on their left). Every stitch triangle traverses the W boundary edge it consumes
//! opposite to that edge's boundary-halfedge direction, so the result inherits the
//! orientation. Arcs on the border of S (region_b == kOutside) are left open.

#include "kcvt/mesh.h"
#include "kcvt/progress.h"
#include "kcvt/surface_fit.h"
#include "kcvt/topology.h"

#include <cstdint>
#include <string>
#include <vector>

namespace kcvt
{

struct PiecewiseCVTResult;

//! One remeshed piece: the label of M_i in the segmentation and its remesh W_i.
struct PieceInput
{
  int label = 0;
  TriangleMesh mesh;
};

//! How a strip between two boundary chains is triangulated.
enum class ZipMethod
{
  Optimal, //!< Fuchs-Kedem-Uselton dynamic programme, minimum total cost (default)
  Greedy   //!< the paper's walk: the cheaper of the two next triangles at each step
};

//! Parameters of stitch_pieces().
struct StitchParams
{
  //! Cost of a triangle t: area(t) * Q(t)^-gamma (paper eq. 6, see stitch_triangle_cost()),
  //! for connectors, strips and fills. Default 0.5.
  double gamma = 0.5;
  //! Candidates per further region of a connector (the nearest to the first region's
  //! candidate), and start rungs on the second loop of a cyclic zipper. Lowered at a
  //! junction of n regions while n_alpha^(n-1) * n_first > connector_max_candidates.
  //! Default 4.
  int n_alpha = 4;
  //! Candidates of the first region of a connector (the nearest to the junction), and start
  //! rungs on the first loop of a cyclic zipper (the nearest to the point of minimal gap).
  //! Default 8.
  int n_first = 8;
  int n_beta = 5; //!< greedy look-ahead triangles per arc scoring a connector. Default 5.
  //! Budget of connector polygons scored per junction (see n_alpha). Default 4096.
  int connector_max_candidates = 4096;
  ZipMethod zip = ZipMethod::Optimal; //!< how strips are triangulated. Default Optimal.
  //! Give every fan of faces around a W vertex but the first its own copy of the vertex
  //! (DESIGN §7). Default true.
  bool split_bowties = true;
  //! A piece whose remesh covers less than this fraction of the area of M_i (narrower than
  //! a cell, or missing) is dropped and M_i merged into the non-degenerate neighbour with the
  //! longest shared boundary, whose strips then bridge the gap. Default 0.25.
  double degenerate_area_ratio = 0.25;
  //! A W_i with more boundary loops than M_i has spurious holes: its smallest extra loops
  //! with at most this many vertices are filled (polygon DP) before the matching, whatever
  //! fill_remaining_holes says. Default 12.
  std::size_t prefill_max_loop_size = 12;
  //! Close every gap left after the strips (not on the border of S): pairs of leftover
  //! loops facing each other are zipped cyclically (see fallback_zip_gap), the others filled
  //! by the min-cost polygon triangulation (see fill_max_loop_size). Default true.
  bool fill_remaining_holes = true;
  //! Two leftover loops (3 vertices or more each) are zipped cyclically when they are each
  //! other's nearest and the larger of their two one-way mean gaps (mean distance from a
  //! vertex of one to the nearest vertex of the other) is below this many times the larger
  //! of their mean edge lengths. Default 1.5.
  double fallback_zip_gap = 1.5;
  //! Leftover loops are paired (quadratic in their number) only when there are at most this
  //! many gaps. Default 200.
  std::size_t fallback_zip_max_gaps = 200;
  //! Gaps with more vertices than this are left open (reported): the polygon DP is cubic.
  //! Default 600.
  std::size_t fill_max_loop_size = 600;
  //! Relaxation sweeps (Gauss-Seidel) of the vertices of stitch triangles that are on no
  //! border or non-manifold edge: tangential Laplacian projected back onto S, a move kept
  //! only if it raises the worst angle of its fan without lowering its worst Q or turning a
  //! face (piece faces included) by 60 degrees or more. Only points move. 0 = off. Default 3.
  int relax_iterations = 3;
  //! After the relaxation, clean up the whole result, piece faces included: collapse the
  //! short edge of needle triangles (see needle_angle_deg; link condition, neither end on a
  //! border or non-manifold edge, no face turned over, the worst Q around gets better; one
  //! vertex fewer each, the vertices renumbered), then flip two-face edges of triangles with Q
  //! below flip_candidate_quality where that raises the worse Q of the two (no edge that exists
  //! already, no fold beyond flip_max_fold_deg); a flipped pair of a piece face and a stitch
  //! face becomes two stitch faces. Then relax again (when relax_iterations > 0 and anything
  //! changed), and flip again after the surface fit. The topology (Euler characteristic,
  //! components, boundary) does not change. Default true.
  bool flip_edges = true;
  //! Needles: triangles with an angle below this many degrees whose shortest edge is shorter
  //! than needle_edge_ratio times the next shortest. Defaults 20 and 0.6.
  double needle_angle_deg = 20.0;
  double needle_edge_ratio = 0.6; //!< see needle_angle_deg
  int collapse_max_sweeps = 5;    //!< sweeps of needle collapses at most. Default 5.
  //! Only the edges of triangles with Q below this are flipped. Default 0.7.
  double flip_candidate_quality = 0.7;
  //! The normals of the two new triangles of a flip may make an angle of up to this many
  //! degrees (or as large as the old pair's). Default 25.
  double flip_max_fold_deg = 25.0;
  int flip_max_sweeps = 10; //!< sweeps of flips at most, each time they run. Default 10.
  //! Finally fit the whole result to S by offsetting its vertices along their normals
  //! (fit_to_surface() with default SurfaceFitParams, surface_fit.h; border vertices stay).
  //! Default true.
  bool fit_to_surface = true;
  int threads = 0; //!< Worker threads of the fit (0 = all); the result does not depend on it.
  ProgressCallback progress; //!< stage names "stitch: ..."
};

//! Kind of each output face.
enum class StitchFaceKind : std::uint8_t
{
  Piece = 0,     //!< a face of some W_i
  Strip = 1,     //!< zipper triangle along an arc (open strip or cyclic zipper)
  Connector = 2, //!< connector triangle at a junction
  //! a gap the connectors and strips did not close: a spurious hole of a W_i filled before
  //! the matching, a fallback cyclic zipper or a fallback polygon fill
  Fallback = 3
};

//! Explicit check of the stitched mesh (DESIGN §8.7).
struct StitchValidation
{
  TopologyReport topology;         //!< of the result
  TopologyReport surface_topology; //!< of S
  //! edge_valence[k] = number of undirected edges with k faces (k = 1..; index 0 unused,
  //! the last entry counts every valence >= its index).
  std::vector<std::size_t> edge_valence;
  bool homeomorphic = false; //!< homeomorphic(result, S)
  long long euler_characteristic = 0, surface_euler_characteristic = 0;
  //! Human-readable defects of the input and of the result, and the repairs made (pieces
  //! merged, stray components dropped, holes filled, faces reoriented); empty when none.
  std::vector<std::string> messages;
};

//! Boundary check of one piece (DESIGN §8.1): W_i should have as many boundary loops and
//! components as M_i (after the merge of degenerate pieces); a mismatch is a defect of the
//! remesh that the stitcher can only patch (fallback), not repair.
//! All counts are 0 for a degenerate piece and for a label with no face.
struct PieceCheck
{
  int label = 0;
  bool degenerate = false; //!< dropped and merged into a neighbour
  //! Boundary loops of W_i as assembled (stray components dropped, bow-ties split, before
  //! the spurious holes are filled), and of M_i (after the merge).
  std::size_t w_loops = 0, m_loops = 0;
  //! Components of W_i as given (stray ones included), and of M_i (after the merge).
  std::size_t w_components = 0, m_components = 0;
};

//! What stitch_pieces() returns.
struct StitchResult
{
  TriangleMesh mesh; //!< all pieces + stitch triangles, global vertices
  std::vector<int>
    face_label; //!< W faces: their piece's label; stitch faces: a neighbouring piece's
  //! Per face. A piece face whose edge was flipped with a stitch face's (flip_edges) takes
  //! the stitch face's kind.
  std::vector<StitchFaceKind> face_kind;
  std::vector<int> vertex_piece; //!< label of the piece each vertex comes from
  StitchValidation validation;
  std::vector<PieceCheck> piece_checks; //!< one per label 0 .. max(face_label)
  std::size_t n_piece_mismatches =
    0;                          //!< non-degenerate pieces whose loops or components differ from M_i
  std::size_t n_connectors = 0; //!< connector polygons built at junctions
  std::size_t n_strips = 0;     //!< open zippers along arcs
  std::size_t n_cyclic_strips = 0;  //!< zippers along closed arcs
  std::size_t n_fallback_holes = 0; //!< gaps filled by the fallback polygon fill
  std::size_t n_prefilled_holes =
    0; //!< small extra loops of a W_i filled before matching (W_i has more loops than M_i)
  std::size_t n_fallback_zips = 0; //!< pairs of leftover loops zipped cyclically by the fallback
  std::size_t n_flips = 0; //!< edges flipped (flip_edges; after the relaxation and after the fit)
  std::size_t n_collapses = 0;     //!< needle edges collapsed (flip_edges; one vertex fewer each)
  std::size_t n_bowties_split = 0; //!< W vertices duplicated
  std::size_t n_nonmanifold_piece_edges = 0; //!< W edges with > 2 faces (left as they are)
  std::size_t n_reoriented_piece_faces =
    0; //!< W faces flipped to orient their component consistently
  //! Degenerate pieces: labels of S whose remesh is missing or covers less than
  //! degenerate_area_ratio of M_i (merged into a neighbour).
  std::size_t n_empty_pieces = 0;
  //! Boundary chains and loops left without a partner (to the fallback): loops with no arc,
  //! loops along an open arc with no connector, and the chains (loops) of every arc that
  //! does not have exactly one on each side.
  std::size_t n_unmatched_chains = 0;
  std::size_t n_inconsistent_loops = 0; //!< W loops whose connector order contradicts the arcs
  std::size_t n_open_holes = 0; //!< boundary loops of the result beyond those of S (gaps left)
  //! Smallest Q and smallest angle over the faces of a stitch kind (1 and 60 when there is
  //! none), at the end and before the relaxation (after the fallback fill).
  double stitch_q_min = 0, stitch_theta_min_deg = 0;
  double stitch_q_min_before_relax = 0, stitch_theta_min_before_relax_deg = 0;
  SurfaceFitReport fit; //!< what the final surface fit did (zero when off)
  //! Wall-clock seconds: in all, and per phase.
  double seconds = 0, seconds_boundary = 0, seconds_connectors = 0, seconds_zip = 0,
         seconds_fill = 0, seconds_relax = 0, seconds_fit = 0, seconds_validation = 0;
};

//! Cost of a triangle for the stitcher: max(area, 0.01 h_max^2) * max(Q, 1e-6)^-gamma
//! (paper eq. 6, with the area floored so that zero-area slivers are not free).
double stitch_triangle_cost(const Vec3& a, const Vec3& b, const Vec3& c, double gamma = 0.5);

//! Min-cost triangulation of the polygon \p polygon (indices into \p points, in order) by
//! the O(n^3) dynamic programme; triangles keep the polygon's orientation. Empty for fewer
//! than 3 vertices.
std::vector<Triangle> triangulate_polygon_min_cost(const std::vector<Vec3>& points,
  const std::vector<std::uint32_t>& polygon,
  double gamma = 0.5);

//! Stitches the remeshed pieces of the segmented surface \p surface.
//! \pre surface valid (require_valid_input) with no non-manifold edge; face_label.size() ==
//! n_faces, labels >= 0 (faces with negative labels are not allowed); piece labels distinct,
//! each a label used in face_label; piece meshes with finite points and valid indices.
//! Throws InvalidInput when one of these does not hold, except the two that are not checked:
//! no non-manifold edge in S, and piece labels used in face_label (they only have to be in
//! 0 .. max(face_label)). A piece may be missing or empty: it is reported as degenerate and
//! its region merged into a neighbour (see degenerate_area_ratio).
StitchResult stitch_pieces(const TriangleMesh& surface,
  const std::vector<int>& face_label,
  const std::vector<PieceInput>& pieces,
  const StitchParams& params = {});

//! Convenience: stitches the RDTs of run_piecewise_cvt(), each piece labelled as its faces
//! of S. Throws InvalidInput if a face of S is in no piece or a piece face index is out of
//! range.
StitchResult stitch_pieces(const TriangleMesh& surface,
  const PiecewiseCVTResult& remeshed,
  const StitchParams& params = {});

} // namespace kcvt

#endif
