#ifndef KCVT_CVT_H
#define KCVT_CVT_H
//! \file cvt.h
//! \brief Restricted centroidal Voronoi tessellation with a density: Lloyd then L-BFGS,
//! followed by the restricted Delaunay triangulation (DESIGN §5, §6, §7).

#include "kcvt/mesh.h"
#include "kcvt/progress.h"
#include "kcvt/rdt.h"
#include "kcvt/rvd.h"

#include <array>
#include <cstdint>
#include <vector>

namespace kcvt
{

//! Parameters of run_cvt(). Defaults are geogram's vorpalite schedule.
struct CVTParams
{
  //! Number of seeds sampled when initial_seeds is empty. Default 1000. \pre >= 4.
  std::size_t n_samples = 1000;
  //! Per-vertex density rho of this mesh (empty = uniform). Any exponent (rho = sqrt(kappa),
  //! 1/lfs^2, ...) is applied by the caller. \pre finite and > 0.
  std::vector<double> density;
  //! Start from these seeds instead of sampling (then n_samples is ignored). \pre >= 4 seeds.
  std::vector<Vec3> initial_seeds;
  int lloyd_iterations = 5;  //!< Lloyd iterations x_i <- M_i / m_i. Default 5.
  int lbfgs_iterations = 30; //!< L-BFGS iterations after Lloyd. Default 30.
  int lbfgs_memory = 7;      //!< L-BFGS history size m. Default 7.
  //! Output vertices projected to the closest surface point (CCVT). Default false.
  bool project_to_surface = false;
  //! Insert a seed at the centroid of each extra component of a multi-component cell (and
  //! one into each connected non-disk cell, RDTResult::non_disk_split_points) and
  //! re-optimize (Yan et al. 2009), up to max_repair_rounds rounds; in a round where no cell
  //! gives such a point but triples are duplicated or RDT edges carry more than two
  //! triangles, insert seeds at those extra Voronoi vertices instead
  //! (RDTResult::duplicate_voronoi_vertices, nonmanifold_edge_points). Default false.
  bool repair_topology = false;
  int max_repair_rounds = 3; //!< Default 3. \pre >= 0.
  //! k of the cached nearest-neighbour lists (geogram's 20). L-BFGS and the RDT use exact
  //! cells for any k; Lloyd clips with the cached k only, so its steps can differ slightly.
  //! 12 measured 10-13% faster on the elk with the same quality. \pre >= 1.
  int n_neighbors = 20;
  //! Keep the input's border (DESIGN §22): after the Lloyd iterations, the cells that meet
  //! a border loop of the surface get their seeds on it, as many per loop as a 1D CVT of
  //! the density along it takes (at least three on a closed loop, so a hole smaller than
  //! the spacing keeps its loop; the seeds come out of n_samples); they then slide along
  //! the loop only (as many Lloyd iterations again, each border seed to the point of the
  //! loop nearest its cell's centroid, then L-BFGS with their arc length as variable), and
  //! a free seed whose cell still reaches the border is put on it. The raw RDT's border vertices
  //! are then on the input's border and its border edges chords of it. False = the paper's CVT,
  //! which lets border cells' seeds sit inside. Default true.
  bool preserve_boundary = true;
  //! With preserve_boundary: border edges of this mesh that are not the surface's border
  //! (where a piece of a segmented surface meets another piece), as vertex pairs; their
  //! cells' seeds stay free. Default none.
  std::vector<std::array<std::uint32_t, 2>> free_border_edges;
  //! Sharp creases to keep (DESIGN §23): edges of this mesh (vertex pairs, either order),
  //! inside it or on its border, chained into lines. Like the border: the cells that meet a
  //! line get their seeds on it (a 1D CVT's count per line), which then slide along it only,
  //! so the raw RDT has its vertices on the lines and edges along them (chords). Used
  //! whatever preserve_boundary is. Default none.
  std::vector<std::array<std::uint32_t, 2>> feature_edges;
  //! Vertices of this mesh that get a seed that never moves (the corners of the feature
  //! lines, DESIGN §23); each replaces the free seed nearest to it. Default none.
  std::vector<std::uint32_t> corner_vertices;
  std::uint64_t random_seed = 1; //!< Seed of the initial sampling. Default 1.
  int threads = 0;               //!< Worker threads (0 = all); results do not depend on it.
  ProgressCallback progress;     //!< Progress/abort callback (stage names "cvt: ...").
};

//! Energy and gradient norm, one entry per Lloyd iteration (before its update) and per
//! L-BFGS iteration (at its accepted point, or after a failed line search at the best point
//! seen); with lbfgs_iterations == 0 a last entry (stage 2) gives the final point. L-BFGS
//! returns the best point it evaluated, normally its last accepted one.
struct CVTHistory
{
  std::vector<double> energy;
  std::vector<double> gradient_norm;
  std::vector<int> stage;        //!< 0 = Lloyd, 1 = L-BFGS, 2 = final evaluation
  std::size_t n_evaluations = 0; //!< RVD energy evaluations (line-search trials included)
};

//! Result of run_cvt().
struct CVTResult
{
  std::vector<Vec3> seeds;          //!< optimized seeds (not projected)
  TriangleMesh mesh;                //!< raw RDT (vertices = seeds, or their projections)
  CVTHistory history;               //!< of the last optimization round
  std::size_t n_tbp_violations = 0; //!< non-disk restricted cells of the final seeds
  std::size_t n_multi_component_cells = 0;
  std::size_t n_empty_cells = 0;
  std::size_t n_duplicate_triangles = 0;        //!< triples seen at more than one Voronoi vertex
  std::size_t n_nonmanifold_edges = 0;          //!< RDT edges with more than two triangles
  std::size_t n_seeds_added = 0;                //!< by repair_topology
  int n_repair_rounds = 0;                      //!< rounds that added seeds
  std::size_t n_border_seeds = 0;               //!< seeds on the border (preserve_boundary)
  std::size_t n_lbfgs_line_search_failures = 0; //!< line searches that stopped early (best x kept)
  std::vector<CellTopology> cells;              //!< per final seed
  // Wall-clock seconds per stage (summed over the repair rounds; time_rdt includes the
  // projection).
  double time_sampling = 0, time_lloyd = 0, time_lbfgs = 0, time_rdt = 0, time_total = 0;
};

//! Restricted CVT of \p surface followed by its restricted Delaunay triangulation.
//! \pre surface valid (require_valid_input), n_samples >= 4 (or >= 4 initial seeds, all
//! finite), density empty or of size n_vertices with finite values > 0, iteration counts
//! and max_repair_rounds >= 0, lbfgs_memory >= 1, n_neighbors >= 1. Throws InvalidInput
//! otherwise.
CVTResult run_cvt(const TriangleMesh& surface, const CVTParams& params);

//! \p iterations Lloyd steps x_i <- M_i / m_i on \p seeds (cells clipped with the cached
//! neighbours only, as geogram does; seeds whose cell is empty stay); appends to \p history
//! when given.
void lloyd_iterations(RestrictedVoronoiDiagram& rvd,
  std::vector<Vec3>& seeds,
  int iterations,
  int threads = 0,
  CVTHistory* history = nullptr,
  const ProgressCallback& progress = {});

//! Up to \p iterations L-BFGS iterations (LBFGS++ backtracking line search with the Wolfe
//! condition, memory \p memory) on the exact energy, in the coordinates z_i = sqrt(2 m_i) x_i
//! with the masses m_i of the start (DESIGN §6), from a unit first step. A failed line
//! search restarts from the best point seen with an empty memory, and ends the run when it
//! was a steepest-descent step already; the run also ends when |grad| <= 1e-10 in z. On
//! return \p seeds is the best point evaluated. Appends to \p history when given. Returns
//! the number of failed line searches.
std::size_t lbfgs_iterations(RestrictedVoronoiDiagram& rvd,
  std::vector<Vec3>& seeds,
  int iterations,
  int memory = 7,
  int threads = 0,
  CVTHistory* history = nullptr,
  const ProgressCallback& progress = {});

} // namespace kcvt

#endif
