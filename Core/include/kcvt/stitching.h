#ifndef KCVT_STITCHING_H
#define KCVT_STITCHING_H
//! \file stitching.h
//! \brief Stitching separately remeshed pieces W_i back into one mesh (paper section 4,
//! DESIGN §8): connector polygons at the junctions, optimal strips (zippers) along the
//! arcs, cyclic zippers along closed arcs, a min-cost polygon fill as the fallback for
//! any gap left, and an explicit validation of the result.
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
  double gamma =
    0.5; //!< cost of a triangle t: area(t) * Q(t)^-gamma (paper eq. 6, see stitch_triangle_cost)
  int n_alpha = 4; //!< candidates per further region of a connector
  int n_first = 8; //!< candidates of the first region (near the junction)
  int n_beta = 5;  //!< greedy look-ahead triangles per arc scoring a connector
  ZipMethod zip = ZipMethod::Optimal;
  bool split_bowties = true; //!< duplicate a W vertex per fan of faces (DESIGN §7)
  //! A piece whose remesh covers less than this fraction of the area of M_i (narrower than
  //! a cell, or missing) is dropped and M_i merged into the neighbour with the longest
  //! shared boundary, whose strips then bridge the gap. Default 0.25.
  double degenerate_area_ratio = 0.25;
  //! Fill every gap left after the strips (not on the border of S) by the min-cost
  //! polygon triangulation. Default true.
  bool fill_remaining_holes = true;
  //! Relaxation sweeps of the vertices of stitch triangles (tangential Laplacian projected
  //! back onto S, a move kept only if it raises the worst angle of its fan without lowering
  //! its worst Q or flipping a face). 0 = off. Default 3.
  int relax_iterations = 3;
  //! After the relaxation: collapse the short edge of needle triangles (link condition, no
  //! face turned over, the worst Q around gets better) and flip interior edges of stitch
  //! triangles where that raises the worse Q of the two (no edge that exists already, no
  //! fold), then relax again (when relax_iterations > 0). The topology does not change.
  //! Default true.
  bool flip_edges = true;
  //! Finally fit the whole result to S by offsetting its vertices along their normals
  //! (fit_to_surface(), surface_fit.h; border vertices stay). Default true.
  bool fit_to_surface = true;
  int threads = 0; //!< Worker threads of the fit (0 = all); the result does not depend on it.
  ProgressCallback progress; //!< stage names "stitch: ..."
};

//! Kind of each output face.
enum class StitchFaceKind : std::uint8_t
{
  Piece = 0,     //!< a face of some W_i
  Strip = 1,     //!< zipper triangle along an arc
  Connector = 2, //!< connector triangle at a junction
  Fallback = 3   //!< fill of a gap that the strips did not close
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
  std::vector<std::string> messages; //!< human-readable defects, empty when none
};

//! Boundary check of one piece (DESIGN §8.1): W_i should have as many boundary loops and
//! components as M_i (after the merge of degenerate pieces); a mismatch is a defect of the
//! remesh that the stitcher can only patch (fallback), not repair.
struct PieceCheck
{
  int label = 0;
  bool degenerate = false; //!< dropped and merged into a neighbour
  std::size_t w_loops = 0, m_loops = 0;
  std::size_t w_components = 0, m_components = 0;
};

//! What stitch_pieces() returns.
struct StitchResult
{
  TriangleMesh mesh; //!< all pieces + stitch triangles, global vertices
  std::vector<int>
    face_label; //!< W faces: their piece's label; stitch faces: a neighbouring piece's
  std::vector<StitchFaceKind> face_kind; //!< per face
  std::vector<int> vertex_piece;         //!< label of the piece each vertex comes from
  StitchValidation validation;
  std::vector<PieceCheck> piece_checks; //!< one per label of S
  std::size_t n_piece_mismatches =
    0;                          //!< non-degenerate pieces whose loops or components differ from M_i
  std::size_t n_connectors = 0; //!< connector polygons built at junctions
  std::size_t n_strips = 0;     //!< open zippers along arcs
  std::size_t n_cyclic_strips = 0;  //!< zippers along closed arcs
  std::size_t n_fallback_holes = 0; //!< gaps filled by the fallback polygon fill
  std::size_t n_prefilled_holes =
    0; //!< small extra loops of a W_i filled before matching (W_i has more loops than M_i)
  std::size_t n_fallback_zips = 0; //!< pairs of leftover loops zipped cyclically by the fallback
  std::size_t n_flips = 0;         //!< stitch edges flipped (flip_edges)
  std::size_t n_collapses = 0;     //!< needle edges collapsed (flip_edges; one vertex fewer each)
  std::size_t n_bowties_split = 0; //!< W vertices duplicated
  std::size_t n_nonmanifold_piece_edges = 0; //!< W edges with > 2 faces (left as they are)
  std::size_t n_reoriented_piece_faces =
    0;                                  //!< W faces flipped to orient their component consistently
  std::size_t n_empty_pieces = 0;       //!< labels of S with no remeshed triangle
  std::size_t n_unmatched_chains = 0;   //!< boundary chains with no partner (left to the fallback)
  std::size_t n_inconsistent_loops = 0; //!< W loops whose connector order contradicts the arcs
  std::size_t n_open_holes = 0;         //!< gaps still open at the end (not S's border)
  double stitch_q_min = 0, stitch_theta_min_deg = 0; //!< over stitch faces, final
  double stitch_q_min_before_relax = 0, stitch_theta_min_before_relax_deg = 0;
  SurfaceFitReport fit; //!< what the final surface fit did (zero when off)
  double seconds = 0, seconds_boundary = 0, seconds_connectors = 0, seconds_zip = 0,
         seconds_fill = 0, seconds_relax = 0, seconds_fit = 0, seconds_validation = 0;
};

//! Cost of a triangle for the stitcher: max(area, 0.01 h_max^2) * max(Q, 1e-6)^-gamma
//! (paper eq. 6, with the area floored so that zero-area slivers are not free).
double stitch_triangle_cost(const Vec3& a, const Vec3& b, const Vec3& c, double gamma = 0.5);

//! Min-cost triangulation of the polygon \p polygon (indices into \p points, in order) by
//! the O(n^3) dynamic programme; triangles keep the polygon's orientation.
std::vector<Triangle> triangulate_polygon_min_cost(const std::vector<Vec3>& points,
  const std::vector<std::uint32_t>& polygon,
  double gamma = 0.5);

//! Stitches the remeshed pieces of the segmented surface \p surface.
//! \pre surface valid (require_valid_input) with no non-manifold edge; face_label.size() ==
//! n_faces, labels >= 0 (faces with negative labels are not allowed); piece labels distinct,
//! each a label used in face_label; piece meshes with finite points and valid indices.
//! Throws InvalidInput otherwise. Pieces may be empty (reported, their gap is filled).
StitchResult stitch_pieces(const TriangleMesh& surface,
  const std::vector<int>& face_label,
  const std::vector<PieceInput>& pieces,
  const StitchParams& params = {});

//! Convenience: stitches the RDTs of run_piecewise_cvt().
StitchResult stitch_pieces(const TriangleMesh& surface,
  const PiecewiseCVTResult& remeshed,
  const StitchParams& params = {});

} // namespace kcvt

#endif
