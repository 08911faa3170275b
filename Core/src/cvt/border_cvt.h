// Private to Core: the restricted CVT with the seeds of border cells held on S's border
// (DESIGN §22): which seeds go there, and Lloyd steps that slide them along it.
#ifndef KCVT_SRC_CVT_BORDER_CVT_H
#define KCVT_SRC_CVT_BORDER_CVT_H

#include "cvt/border_chains.h"
#include "kcvt/cvt.h"
#include "kcvt/rvd.h"

#include <vector>

namespace kcvt::detail
{

//! A seed is on the border when it is this close to a chain (times the diagonal).
constexpr double kOnBorderTolerance = 1e-9;
//! Border seeds stay this many mean spacings sqrt(area / seeds) from the ends of an open
//! chain (BorderChains::set_end_margin()): the seeds of the piece across do the same.
constexpr double kChainEndMargin = 0.25;

//! Per seed, where its cell meets the chains.
struct BorderContacts
{
  std::vector<double> length;      //!< length of its cell's arcs along the chains
  std::vector<ChainPosition> foot; //!< the point of those arcs nearest the seed
};
//! One pass over the exact RVD of the current seeds.
BorderContacts border_contacts(const RestrictedVoronoiDiagram& rvd,
  const BorderChains& chains,
  int threads);

//! Per seed: its position on a chain when it lies on one (kOnBorderTolerance), else invalid.
std::vector<ChainPosition> locate_seeds(const BorderChains& chains, const std::vector<Vec3>& seeds);

//! The 1D CVT's count: chain c gets n_c = ∫ rho^(1/4) ds / h0 seeds (at least 3 on a loop, 1
//! on an open chain), h0 the spacing of a hexagonal 2D CVT of the mesh's seeds at rho = 1.
//! The seeds whose cells have the longest arcs on c are moved to their arcs' points nearest
//! them; where too few cells meet c, seeds are added in its widest gaps and as many free
//! seeds nearest to them removed, so the count stays. Seeds already on a chain stay there.
//! Returns the seeds put on the border.
std::size_t select_border_seeds(const RestrictedVoronoiDiagram& rvd,
  const BorderChains& chains,
  std::vector<Vec3>& seeds,
  std::vector<ChainPosition>& on_border,
  int threads);

//! Free seeds whose cells still meet a chain are put on it (their arcs' points nearest
//! them). Returns how many.
std::size_t snap_border_cells(const RestrictedVoronoiDiagram& rvd,
  const BorderChains& chains,
  std::vector<Vec3>& seeds,
  std::vector<ChainPosition>& on_border,
  int threads);

//! Lloyd iterations where a free seed goes to its cell's centroid and a border seed to the
//! point of its chain nearest that centroid (the constrained CVT's fixed point: the
//! tangential part of the gradient vanishes). \p exact: cells with the security radius.
//! Without chains (null; on_border may then be empty) this is plain Lloyd.
void constrained_lloyd(RestrictedVoronoiDiagram& rvd,
  const BorderChains* chains,
  std::vector<Vec3>& seeds,
  std::vector<ChainPosition>& on_border,
  int iterations,
  bool exact,
  int threads,
  CVTHistory* history = nullptr,
  const ProgressCallback& progress = {});

} // namespace kcvt::detail

#endif
