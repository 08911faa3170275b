#ifndef KCVT_PIECEWISE_CVT_H
#define KCVT_PIECEWISE_CVT_H
//! \file piecewise_cvt.h
//! \brief Restricted CVT of each piece M_i of a segmented surface, seeds allocated per
//! piece, density always sampled on the whole surface S (paper §3 "Remeshing").

#include "kcvt/cvt.h"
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
//! weight gets at least \p min_per_piece (then the total may exceed n_total).
std::vector<std::size_t> allocate_seeds(const std::vector<double>& weights,
  std::size_t n_total,
  std::size_t min_per_piece);

//! Parameters of run_piecewise_cvt().
struct PiecewiseCVTParams
{
  //! The CVT of every piece; n_samples is the total N over all pieces, density and
  //! initial_seeds are ignored (the density comes as an argument).
  CVTParams cvt;
  SeedAllocation allocation = SeedAllocation::Density;
  //! Every piece gets at least this many seeds. Default 4 (the least a CVT accepts).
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
};

//! The worker (0..n_workers-1) each piece goes to: pieces sorted by decreasing seed count
//! (ties by label), each given to the worker with the fewest seeds so far (ties: lowest
//! index). Pieces with 0 seeds get -1.
std::vector<int> assign_pieces(const std::vector<std::size_t>& seeds_per_piece, int n_workers);

//! One remeshed piece.
struct PieceResult
{
  int label = 0;           //!< the piece's label in the segmentation
  SubMesh piece;           //!< M_i with its links to S
  CVTResult cvt;           //!< its CVT and raw RDT
  std::size_t n_seeds = 0; //!< seeds allocated
  double weight = 0;       //!< the allocation integral over M_i
};

//! Result of run_piecewise_cvt().
struct PiecewiseCVTResult
{
  std::vector<PieceResult> pieces;
  //! All pieces' RDTs side by side (disjoint vertex sets, not stitched).
  TriangleMesh mesh;
  std::vector<int> face_label; //!< label of each face of mesh
  std::size_t n_seeds = 0, n_tbp_violations = 0, n_duplicate_triangles = 0, n_seeds_added = 0;
  double seconds = 0;
};

//! Remeshes every labelled piece of \p surface on its own. Labels are 0..n_labels-1 with
//! n_labels = max label + 1; faces labelled < 0 are left out. Each piece gets its share of
//! params.cvt.n_samples and the random seed params.cvt.random_seed + label.
//! \pre surface valid; face_label.size() == n_faces; density valid on S (finite, > 0).
PiecewiseCVTResult run_piecewise_cvt(const TriangleMesh& surface,
  const std::vector<int>& face_label,
  const std::vector<double>& density,
  const PiecewiseCVTParams& params);

} // namespace kcvt

#endif
