#ifndef KCVT_PIECEWISE_CVT_H
#define KCVT_PIECEWISE_CVT_H
//! \file piecewise_cvt.h
//! \brief Restricted CVT of each piece M_i of a segmented surface, seeds allocated per
//! piece, density always sampled on the whole surface S (paper §3 "Remeshing").

#include "kcvt/cvt.h"
#include "kcvt/features.h"
#include "kcvt/submesh.h"

#include <cstdint>
#include <vector>

namespace kcvt
{

//! How the N seeds are shared among the pieces.
enum class SeedAllocation
{
  Density,    //!< N_i proportional to the integral of rho over M_i (the paper's rule)
  SqrtDensity //!< N_i proportional to the integral of sqrt(rho) (what an unsegmented CVT does,
              //!< DESIGN §0.4)
};

//! Shares \p n_total among pieces with the given weights by largest remainders: the counts
//! add up to n_total exactly, ties go to the lower index, and every piece with a positive
//! weight gets at least \p min_per_piece (then the total may exceed n_total). All 0 when
//! the weights do not sum to a positive value.
std::vector<std::size_t> allocate_seeds(const std::vector<double>& weights,
  std::size_t n_total,
  std::size_t min_per_piece);

//! Parameters of run_piecewise_cvt().
struct PiecewiseCVTParams
{
  //! The CVT of every piece; n_samples is the total N over all pieces, density and
  //! initial_seeds are ignored (the density comes as an argument).
  CVTParams cvt;
  //! Sharp creases and corners of S to keep (DESIGN §23; detect_features() gives them),
  //! in S's vertex indices. Each edge and corner goes to one piece (of those whose faces
  //! touch it, the lowest label), whose CVT holds seeds on it (CVTParams::feature_edges,
  //! corner_vertices); cvt.feature_edges and cvt.corner_vertices are ignored. Default none.
  std::vector<MeshEdge> feature_edges;
  std::vector<std::uint32_t> feature_corners;
  SeedAllocation allocation = SeedAllocation::Density;
  //! Every piece with a positive weight gets at least this many seeds. Default 4 (the least
  //! a CVT accepts).
  std::size_t min_seeds_per_piece = 4;
  //! Remesh the pieces concurrently (on cvt.threads threads, on top of each CVT's own
  //! threads). The result is the same either way. Default true.
  bool concurrent_pieces = true;
  //! Distributed runs: the pieces are dealt to partition_count workers (largest first to
  //! the least loaded, by seed count: deterministic) and this call remeshes only those of
  //! worker partition_index. The seed allocation is the global one, so the union of the
  //! workers' pieces is exactly the serial result. Defaults 1 and 0 (everything here).
  int partition_count = 1;
  int partition_index = 0;
  //! A piece whose raw RDT W_i is not homeomorphic to M_i (non-manifold, or another number
  //! of components, boundary loops or Euler characteristic: a band of M_i narrower than a
  //! cell pinched it, or a cell swallowed a hole) is remeshed again from scratch, up to
  //! this many times, until a try matches. Each retry starts from the last one's density
  //! and seed count: where the failed try has the piece's components and loops but shows a
  //! few defects (faces at a non-manifold spot, cells that are not disks; at most one per
  //! retry_seeds_per_defect of its seeds) the spacing is divided by retry_defect_refinement
  //! around them (the piece gets the seeds this takes: at least one more, at most
  //! retry_growth times more), otherwise the piece takes retry_growth times more seeds
  //! everywhere. When no try matches, the first is kept (the output does not grow for
  //! nothing). Every retry is local to its piece, so the result stays deterministic and the
  //! same for any partition. The output then has more vertices than n_samples. 0 = off (the
  //! paper). Default 0. \pre >= 0.
  int topology_retries = 0;
  //! Around the defects of a failed try the spacing is divided by this. Default 2.
  double retry_defect_refinement = 2.0;
  //! A failed try is refined around its defects only when it has at most one defect per
  //! this many seeds (otherwise it takes retry_growth times more seeds). Default 10.
  std::size_t retry_seeds_per_defect = 10;
  //! Refine around the short boundary loops of each piece: a loop (typically the wall of a
  //! small hole, cut by the segmentation) shorter than cells_per_loop seed spacings is
  //! swallowed by the cells around it. Around such a loop the density is raised so that
  //! the spacing there is length / cells_per_loop, growing away from the loop by
  //! loop_gradation times the distance; the piece gets the extra seeds this takes (at most
  //! max_loop_seed_factor times its share: beyond that the rest of the piece gets sparser),
  //! the spacing elsewhere stays. Default false.
  bool refine_short_loops = false;
  double cells_per_loop = 4.0; //!< Default 4. \pre > 0
  //! Also where two boundary loops of a piece come closer than this many spacings (a
  //! narrow band, e.g. a hole next to the piece's outer border), the spacing around the
  //! narrow spot is made gap / cells_across_band. 0 = off. Default 2. \pre >= 0
  double cells_across_band = 2.0;
  double loop_gradation = 0.3;       //!< Default 0.3. \pre > 0
  double max_loop_seed_factor = 1.5; //!< Default 1.5. \pre >= 1
  //! Largest seed factor per retry. Default 1.5. \pre > 1 when topology_retries > 0.
  double retry_growth = 1.5;
};

//! The worker (0..n_workers-1) each piece goes to: pieces sorted by decreasing seed count
//! (ties by label), each given to the worker with the fewest seeds so far (ties: lowest
//! index). Pieces with 0 seeds get -1. \pre n_workers >= 1 (InvalidInput otherwise).
std::vector<int> assign_pieces(const std::vector<std::size_t>& seeds_per_piece, int n_workers);

//! One remeshed piece.
struct PieceResult
{
  int label = 0;                   //!< the piece's label in the segmentation
  SubMesh piece;                   //!< M_i with its links to S
  CVTResult cvt;                   //!< its CVT and raw RDT
  std::size_t n_seeds = 0;         //!< seeds allocated
  int n_topology_retries = 0;      //!< retries of the try that was kept (0 = the first one)
  std::size_t n_short_loops = 0;   //!< boundary loops refined (refine_short_loops)
  std::size_t n_narrow_points = 0; //!< narrow-band border vertices refined around
  std::size_t n_loop_seeds = 0;    //!< seeds the refinement added
  bool topology_matches = true;    //!< W_i homeomorphic to M_i (always checked)
  double weight = 0;               //!< the allocation integral over M_i
};

//! Result of run_piecewise_cvt().
struct PiecewiseCVTResult
{
  std::vector<PieceResult> pieces;
  //! All pieces' RDTs side by side (disjoint vertex sets, not stitched).
  TriangleMesh mesh;
  std::vector<int> face_label; //!< label of each face of mesh
  std::size_t n_seeds = 0, n_tbp_violations = 0, n_duplicate_triangles = 0, n_seeds_added = 0;
  //! Seeds beyond the allocation added by topology retries; pieces retried; pieces whose
  //! W_i is still not homeomorphic to M_i.
  std::size_t n_retry_seeds = 0, n_retried_pieces = 0, n_topology_mismatches = 0;
  std::size_t n_short_loops = 0, n_narrow_points = 0,
              n_loop_seeds = 0; //!< refine_short_loops, all pieces
  double seconds = 0;
};

//! W (a piece's raw RDT) has the topology of M (the piece): manifold, and the same numbers
//! of components and boundary loops and the same Euler characteristic.
bool piece_topology_matches(const TriangleMesh& m, const TriangleMesh& w);

//! Remeshes every labelled piece of \p surface on its own. Labels are 0..n_labels-1 with
//! n_labels = max label + 1; faces labelled < 0 are left out. Each piece gets its share of
//! params.cvt.n_samples and the random seed params.cvt.random_seed + label.
//! \pre surface valid; face_label.size() == n_faces; density empty (uniform) or one finite
//! value > 0 per vertex of S; params within their \pre and partition_index in
//! [0, partition_count). Throws InvalidInput otherwise.
PiecewiseCVTResult run_piecewise_cvt(const TriangleMesh& surface,
  const std::vector<int>& face_label,
  const std::vector<double>& density,
  const PiecewiseCVTParams& params);

} // namespace kcvt

#endif
