#ifndef KCVT_DENSITY_H
#define KCVT_DENSITY_H
//! \file density.h
//! \brief The CVT densities of the three methods (uniform, lfs, kappa) and their integrals
//! (DESIGN §0.3, §0.4).

#include "kcvt/mesh.h"

#include <vector>

namespace kcvt
{

//! Clamp bounds of kappa for rho = sqrt(kappa) (DESIGN §0.3). Zero means "automatic":
//! kappa_lo = 2 / diag(S) (a sphere whose diameter is the diagonal) and
//! kappa_hi = 1 / (0.5 * mean edge length).
struct CurvatureClamp
{
  double kappa_lo = 0;
  double kappa_hi = 0;
};

//! rho = sqrt(clamp(kappa_max, kappa_lo, kappa_hi)) per vertex: the kappa-CVT density.
//! Without the floor, flat parts would get no seeds. Unreferenced vertices get 1.
//! \pre kappa_max.size() == mesh.n_vertices(), referenced values finite and >= 0; the
//! clamp, automatic or not, has 0 < kappa_lo <= kappa_hi < inf (InvalidInput).
std::vector<double> sqrt_curvature_density(const TriangleMesh& mesh,
  const std::vector<double>& kappa_max,
  const CurvatureClamp& clamp = {});

//! rho = 1 / lfs^2 per vertex: the lfs-CVT density (geogram's gradation 0.5).
//! Unreferenced vertices get 1. \pre lfs.size() == mesh.n_vertices(), referenced values
//! finite and > 0 (InvalidInput).
std::vector<double> inverse_lfs_squared_density(const TriangleMesh& mesh,
  const std::vector<double>& lfs);

//! rho <- rho^exponent in place (nothing to do for exponent 1). \pre values > 0 (not
//! checked).
void apply_density_exponent(std::vector<double>& rho, double exponent);

//! Throws InvalidInput unless rho has one finite value > 0 per vertex used by a face.
void require_valid_density(const TriangleMesh& mesh, const std::vector<double>& rho);

//! Integral of a per-vertex, linearly interpolated field over each face:
//! area(f) * mean of the field at its corners. Empty field = 1 (the area).
std::vector<double> face_integrals(const TriangleMesh& mesh, const std::vector<double>& field);

//! The spacing a restricted CVT of \p n_seeds seeds with density rho (empty = uniform) has
//! at rho = 1: a 2D CVT puts its seeds with density sqrt(rho) in hexagonal cells of area
//! (sqrt 3 / 2) h^2, so h0^2 = (2 / sqrt 3) * integral of sqrt(rho) dA / n_seeds, and the
//! spacing at a point is h0 rho^(-1/4) (DESIGN §22.3).
double cvt_unit_spacing(const TriangleMesh& mesh,
  const std::vector<double>& rho,
  std::size_t n_seeds);

} // namespace kcvt

#endif
