#ifndef KCVT_SRC_LOOP_REFINEMENT_H
#define KCVT_SRC_LOOP_REFINEMENT_H
// Private to Core: the density boost of run_piecewise_cvt() around the short boundary
// loops of a piece (PiecewiseCVTParams::refine_short_loops).

#include "kcvt/mesh.h"

#include <cstddef>
#include <vector>

namespace kcvt
{
namespace detail
{

struct LoopRefinement
{
  std::vector<double> density; // the boosted per-vertex density of the piece
  std::size_t n_seeds = 0;     // seeds that keep the spacing away from the short loops
  std::size_t n_short_loops = 0;
  std::size_t n_narrow_points = 0; // border vertices of narrow bands refined around
};

// A CVT with density rho and n seeds spaces them by h(x) = sqrt(2 I / (sqrt(3) n
// sqrt(rho(x)))), I = integral of sqrt(rho) (seeds per area go as sqrt(rho) in 2D). A
// boundary loop of length P shorter than cells_per_loop * h cannot keep its hole: the
// cells around it swallow it. Around every such loop the spacing is made P / cells_per_loop
// and grows away from the loop by `gradation` times the distance, by scaling rho by
// (h / h_wanted)^4; n grows by the ratio of the integrals of sqrt(rho) so that the spacing
// elsewhere stays. Likewise around every border vertex closer than cells_across_band
// spacings to another loop (a narrow band between two loops, e.g. a hole near the piece's
// outer border): there the spacing is made gap / cells_across_band (0 = off). The seed
// factor is capped at max_seed_factor.
struct LoopRefinementParams
{
  double cells_per_loop = 4, cells_across_band = 2, gradation = 0.3, max_seed_factor = 1.5;
};
LoopRefinement refine_short_loops(const TriangleMesh& piece,
  const std::vector<double>& rho,
  std::size_t n_seeds,
  const LoopRefinementParams& params);

// The spacing halved (divided by `factor`) around each of `points` (defects of a failed
// remesh: faces at non-manifold spots, cells that are not disks), graded away from them
// by `gradation`; n grows as in refine_short_loops, capped at max_seed_factor.
// (params.cells_per_loop and cells_across_band are not used.)
LoopRefinement refine_around_points(const TriangleMesh& piece,
  const std::vector<double>& rho,
  std::size_t n_seeds,
  const std::vector<Vec3>& points,
  double factor,
  const LoopRefinementParams& params);

} // namespace detail
} // namespace kcvt

#endif
