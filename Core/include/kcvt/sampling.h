#ifndef KCVT_SAMPLING_H
#define KCVT_SAMPLING_H
//! \file sampling.h
//! \brief Deterministic random samples on a surface: the initial CVT seeds (DESIGN §5.4).

#include "kcvt/mesh.h"

#include <cstdint>
#include <vector>

namespace kcvt
{

//! \p n stratified random points on \p mesh, facet f drawn with probability proportional to
//! area(f) * mean over its corners of sqrt(rho) (geogram's triangle_mass; a 2D CVT has seed
//! density ~ rho^(1/2)). The facets are taken in Morton order, so the samples come out
//! spatially sorted. The generator is std::mt19937_64 seeded with \p random_seed; the result
//! depends on nothing else (no threads involved).
//! \pre mesh valid, total weight > 0, density empty (uniform) or one finite value > 0 per
//! vertex. Throws InvalidInput otherwise.
std::vector<Vec3> sample_surface(const TriangleMesh& mesh,
  std::size_t n,
  const std::vector<double>& density = {},
  std::uint64_t random_seed = 1);

} // namespace kcvt

#endif
