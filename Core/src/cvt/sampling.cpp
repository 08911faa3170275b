#include "kcvt/sampling.h"

#include "cvt/rvd_morton.h"
#include "kcvt/errors.h"
#include "kcvt/topology.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

namespace kcvt
{

namespace
{
// A double in [0,1) from 53 random bits: explicit, so it is the same with every standard
// library (std::uniform_real_distribution is implementation-defined).
double unit(std::mt19937_64& rng)
{
  return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
}
} // namespace

std::vector<Vec3> sample_surface(const TriangleMesh& mesh,
  std::size_t n,
  const std::vector<double>& density,
  std::uint64_t random_seed)
{
  require_valid_input(mesh, "surface sampling");
  if (!density.empty() && density.size() != mesh.n_vertices())
  {
    throw InvalidInput("surface sampling: density has " + std::to_string(density.size()) +
      " values but the mesh has " + std::to_string(mesh.n_vertices()) + " vertices");
  }
  for (double r : density)
  {
    if (!std::isfinite(r) || !(r > 0))
    {
      throw InvalidInput("surface sampling: density must be finite and > 0");
    }
  }
  const std::size_t nf = mesh.n_faces();
  std::vector<Vec3> cent(nf);
  for (std::size_t f = 0; f < nf; ++f)
  {
    cent[f] = (mesh.corner(f, 0) + mesh.corner(f, 1) + mesh.corner(f, 2)) / 3.0;
  }
  const std::vector<std::uint32_t> order = detail::morton_order(cent);
  std::vector<double> cdf(nf + 1, 0.0);
  for (std::size_t t = 0; t < nf; ++t)
  {
    const std::uint32_t f = order[t];
    double w = 1.0;
    if (!density.empty())
    {
      const Triangle& T = mesh.triangles[f];
      w = (std::sqrt(density[T[0]]) + std::sqrt(density[T[1]]) + std::sqrt(density[T[2]])) / 3.0;
    }
    cdf[t + 1] = cdf[t] + face_area(mesh, f) * w;
  }
  const double total = cdf[nf];
  if (!(total > 0) || !std::isfinite(total))
  {
    throw InvalidInput("surface sampling: the surface has zero area");
  }
  std::mt19937_64 rng(random_seed);
  std::vector<Vec3> out;
  out.reserve(n);
  std::size_t t = 0;
  for (std::size_t s = 0; s < n; ++s)
  {
    // Stratified: sample s falls in the s-th of n equal slices of the cumulative weight.
    const double u = (static_cast<double>(s) + unit(rng)) / static_cast<double>(n) * total;
    while (t + 1 < nf && cdf[t + 1] <= u)
    {
      ++t;
    }
    const std::uint32_t f = order[t];
    double a = unit(rng);
    double b = unit(rng);
    if (a + b > 1)
    {
      a = 1 - a;
      b = 1 - b;
    }
    const Vec3& p0 = mesh.corner(f, 0);
    out.push_back(p0 + a * (mesh.corner(f, 1) - p0) + b * (mesh.corner(f, 2) - p0));
  }
  return out;
}

} // namespace kcvt
