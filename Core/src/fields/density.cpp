#include "kcvt/density.h"

#include "kcvt/errors.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace kcvt
{

namespace
{
std::vector<std::uint8_t> referenced(const TriangleMesh& mesh)
{
  std::vector<std::uint8_t> used(mesh.n_vertices(), 0);
  for (const Triangle& t : mesh.triangles)
  {
    used[t[0]] = used[t[1]] = used[t[2]] = 1;
  }
  return used;
}

void require_size(const TriangleMesh& mesh, const std::vector<double>& v, const char* what)
{
  if (v.size() != mesh.n_vertices())
  {
    throw InvalidInput(std::string(what) + " has " + std::to_string(v.size()) + " values for " +
      std::to_string(mesh.n_vertices()) + " points");
  }
}
} // namespace

std::vector<double> sqrt_curvature_density(const TriangleMesh& mesh,
  const std::vector<double>& kappa_max,
  const CurvatureClamp& clamp)
{
  require_size(mesh, kappa_max, "the curvature array");
  const double lo = clamp.kappa_lo > 0 ? clamp.kappa_lo : 2.0 / bounding_box(mesh).diagonal();
  const double mean_edge = mean_edge_length(mesh);
  const double hi = clamp.kappa_hi > 0 ? clamp.kappa_hi : 1.0 / (0.5 * mean_edge);
  if (!(lo > 0) || !(hi >= lo) || !std::isfinite(hi))
  {
    throw InvalidInput("sqrt_curvature_density: invalid clamp [" + std::to_string(lo) + ", " +
      std::to_string(hi) + "]");
  }
  const auto used = referenced(mesh);
  std::vector<double> rho(mesh.n_vertices(), 1.0);
  for (std::size_t v = 0; v < rho.size(); ++v)
  {
    if (!used[v])
    {
      continue;
    }
    const double k = kappa_max[v];
    if (!std::isfinite(k) || k < 0)
    {
      throw InvalidInput("the curvature of point " + std::to_string(v) +
        " is not a finite value >= 0 (" + std::to_string(k) + ")");
    }
    rho[v] = std::sqrt(std::clamp(k, lo, hi));
  }
  return rho;
}

std::vector<double> inverse_lfs_squared_density(const TriangleMesh& mesh,
  const std::vector<double>& lfs)
{
  require_size(mesh, lfs, "the lfs array");
  const auto used = referenced(mesh);
  std::vector<double> rho(mesh.n_vertices(), 1.0);
  for (std::size_t v = 0; v < rho.size(); ++v)
  {
    if (!used[v])
    {
      continue;
    }
    if (!std::isfinite(lfs[v]) || !(lfs[v] > 0))
    {
      throw InvalidInput("the lfs of point " + std::to_string(v) + " is not a finite value > 0 (" +
        std::to_string(lfs[v]) + ")");
    }
    rho[v] = 1.0 / (lfs[v] * lfs[v]);
  }
  return rho;
}

void apply_density_exponent(std::vector<double>& rho, double exponent)
{
  if (exponent == 1.0)
  {
    return;
  }
  for (double& r : rho)
  {
    r = std::pow(r, exponent);
  }
}

void require_valid_density(const TriangleMesh& mesh, const std::vector<double>& rho)
{
  require_size(mesh, rho, "the density array");
  const auto used = referenced(mesh);
  for (std::size_t v = 0; v < rho.size(); ++v)
  {
    if (used[v] && (!std::isfinite(rho[v]) || !(rho[v] > 0)))
    {
      throw InvalidInput("the density of point " + std::to_string(v) +
        " is not a finite value > 0 (" + std::to_string(rho[v]) + ")");
    }
  }
}

std::vector<double> face_integrals(const TriangleMesh& mesh, const std::vector<double>& field)
{
  std::vector<double> out(mesh.n_faces());
  for (std::size_t f = 0; f < mesh.n_faces(); ++f)
  {
    const Triangle& t = mesh.triangles[f];
    const double mean = field.empty() ? 1.0 : (field[t[0]] + field[t[1]] + field[t[2]]) / 3.0;
    out[f] = face_area(mesh, f) * mean;
  }
  return out;
}

double cvt_unit_spacing(const TriangleMesh& mesh,
  const std::vector<double>& rho,
  std::size_t n_seeds)
{
  double mass = 0; // integral of sqrt(rho)
  for (std::size_t f = 0; f < mesh.n_faces(); ++f)
  {
    const Triangle& t = mesh.triangles[f];
    mass += face_area(mesh, f) *
      (rho.empty() ? 1.0
                   : (std::sqrt(rho[t[0]]) + std::sqrt(rho[t[1]]) + std::sqrt(rho[t[2]])) / 3);
  }
  return std::sqrt(
    2.0 / std::sqrt(3.0) * mass / static_cast<double>(std::max<std::size_t>(n_seeds, 1)));
}

} // namespace kcvt
