// Restricted Voronoi diagram: exact partition of the surface, exact integrals, gradient.
#include "kcvt/errors.h"
#include "kcvt/mesh.h"
#include "kcvt/primitives.h"
#include "kcvt/rvd.h"
#include "kcvt/sampling.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

using namespace kcvt;

namespace
{

double polygon_area(const RVDPolygon& p)
{
  Vec3 s;
  for (int k = 1; k + 1 < p.size; ++k)
  {
    s += cross(
      p.vertices[k].point - p.vertices[0].point, p.vertices[k + 1].point - p.vertices[0].point);
  }
  return 0.5 * norm(s);
}

// Sum of the restricted polygon areas on every facet, accumulated per chunk then reduced.
std::vector<double> facet_cell_areas(const RestrictedVoronoiDiagram& rvd, int threads)
{
  const std::size_t nf = rvd.mesh().n_faces();
  std::vector<std::vector<std::pair<std::uint32_t, double>>> per(rvd.n_chunks());
  rvd.for_each_polygon([&](std::size_t c, const RVDPolygon& p)
    { per[c].emplace_back(p.facet, polygon_area(p)); },
    threads);
  std::vector<double> a(nf, 0.0);
  for (const auto& v : per)
  {
    for (const auto& e : v)
    {
      a[e.first] += e.second;
    }
  }
  return a;
}

void expect_partition(const TriangleMesh& m, std::size_t n_seeds, int threads)
{
  RestrictedVoronoiDiagram rvd(m);
  rvd.set_seeds(sample_surface(m, n_seeds, {}, 7), threads);
  const std::vector<double> a = facet_cell_areas(rvd, threads);
  double worst = 0;
  for (std::size_t f = 0; f < m.n_faces(); ++f)
  {
    const double af = face_area(m, f);
    worst = std::max(worst, std::fabs(a[f] - af) / af);
  }
  EXPECT_LT(worst, 1e-9);
  const RVDIntegrals I = rvd.integrate(true, threads);
  EXPECT_NEAR(I.total_mass, surface_area(m), 1e-9 * surface_area(m));
  // Every sampled seed lies on the surface, so its own cell is never empty.
  EXPECT_GT(*std::min_element(I.mass.begin(), I.mass.end()), 0.0);
}

} // namespace

TEST(RVD, CellsPartitionEveryFacetOfASphere)
{
  expect_partition(make_icosphere(3), 300, 1);
}

TEST(RVD, CellsPartitionEveryFacetOfAnOpenGridAndACylinder)
{
  expect_partition(make_grid(24), 150, 2);
  expect_partition(make_open_cylinder(1, 2, 40, 20), 200, 1);
}

TEST(RVD, SeedsOffTheSurfaceStillPartitionIt)
{
  // Seeds scattered in a cube around a sphere (many with empty cells, some far inside):
  // large security radii, restarts and empty cells; the partition must stay exact.
  const TriangleMesh m = make_icosphere(3);
  std::vector<Vec3> seeds;
  std::uint64_t r = 12345;
  auto next = [&r]()
  {
    r = r * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(r >> 11) / 9007199254740992.0 * 3.0 - 1.5;
  };
  for (int i = 0; i < 400; ++i)
  {
    seeds.push_back({ next(), next(), next() });
  }
  RestrictedVoronoiDiagram rvd(m);
  rvd.set_seeds(seeds);
  const std::vector<double> a = facet_cell_areas(rvd, 2);
  for (std::size_t f = 0; f < m.n_faces(); ++f)
  {
    ASSERT_NEAR(a[f], face_area(m, f), 1e-9 * face_area(m, f));
  }
  const RVDIntegrals I = rvd.integrate(true, 2);
  EXPECT_GT(std::count(I.mass.begin(), I.mass.end(), 0.0), 0);
  EXPECT_NEAR(I.total_mass, surface_area(m), 1e-9 * surface_area(m));
}

TEST(RVD, FewSeedsNeedTheSecurityRadiusEnlargement)
{
  // 30 seeds with k = 3: the cached neighbours never reach the security radius, so the
  // radius query must supply the rest; the partition must still be exact.
  const TriangleMesh m = make_icosphere(3);
  RestrictedVoronoiDiagram rvd(m);
  rvd.set_seeds(sample_surface(m, 30, {}, 3), 1, 3);
  const std::vector<double> a = facet_cell_areas(rvd, 1);
  for (std::size_t f = 0; f < m.n_faces(); ++f)
  {
    ASSERT_NEAR(a[f], face_area(m, f), 1e-9 * face_area(m, f));
  }
  const RVDIntegrals small_k = rvd.integrate(true);
  EXPECT_NEAR(small_k.total_mass, surface_area(m), 1e-9 * surface_area(m));
  // The same exact cells as with geogram's k = 20.
  RestrictedVoronoiDiagram ref(m);
  ref.set_seeds(sample_surface(m, 30, {}, 3), 1);
  EXPECT_EQ(ref.neighbor_count(), 20);
  const RVDIntegrals k20 = ref.integrate(true);
  EXPECT_NEAR(small_k.energy, k20.energy, 1e-13 * k20.energy);
  for (std::size_t i = 0; i < k20.mass.size(); ++i)
  {
    EXPECT_NEAR(small_k.mass[i], k20.mass[i], 1e-13);
  }
  // Without the enlargement (Lloyd mode) 3 cached neighbours give wrong cells: the
  // enlargement is what made the partition exact.
  EXPECT_GT(std::fabs(rvd.integrate(false).total_mass - surface_area(m)), 1e-3 * surface_area(m));
}

TEST(RVD, SingleSeedIntegralsAreExactOnASquare)
{
  // One seed at the origin over [0,1]^2, density rho = 1 + x (linear, exact on facets):
  // m = 3/2, M = (int x(1+x), int y(1+x)) = (5/6, 3/4), F = int (x^2+y^2)(1+x) = 3/2 + 1/12 ...
  // computed below.
  const TriangleMesh m = make_grid(3);
  std::vector<double> rho(m.n_vertices());
  for (std::size_t v = 0; v < rho.size(); ++v)
  {
    rho[v] = 1.0 + m.points[v].x;
  }
  RestrictedVoronoiDiagram rvd(m, rho);
  rvd.set_seeds({ Vec3{ 0, 0, 0 } });
  const RVDIntegrals I = rvd.integrate();
  EXPECT_NEAR(I.mass[0], 1.5, 1e-13);
  EXPECT_NEAR(I.moment[0].x, 5.0 / 6.0, 1e-13);
  EXPECT_NEAR(I.moment[0].y, 0.75, 1e-13);
  // int x^2 (1+x) = 1/3 + 1/4, int y^2 (1+x) = 1/3 * 3/2 = 1/2.
  EXPECT_NEAR(I.energy, 1.0 / 3.0 + 0.25 + 0.5, 1e-13);
}

TEST(RVD, TwoSeedsSplitASquareAlongTheirBisector)
{
  const TriangleMesh m = make_grid(7); // grid lines do not coincide with x = 0.4
  RestrictedVoronoiDiagram rvd(m);
  rvd.set_seeds({ Vec3{ 0.2, 0.5, 0 }, Vec3{ 0.6, 0.5, 0 } });
  const RVDIntegrals I = rvd.integrate();
  EXPECT_NEAR(I.mass[0], 0.4, 1e-13);
  EXPECT_NEAR(I.mass[1], 0.6, 1e-13);
  EXPECT_NEAR(I.moment[0].x / I.mass[0], 0.2, 1e-13);
  EXPECT_NEAR(I.moment[1].x / I.mass[1], 0.7, 1e-13);
}

TEST(RVD, CellsWithHundredsOfCornersAreExact)
{
  // One facet, a seed at the origin and n seeds on a circle of radius 2a around it: the
  // middle cell is a regular n-gon of apothem a, far beyond the polygons' inline capacity
  // (64), which then grow on the heap. Its area is n a^2 tan(pi / n).
  TriangleMesh m;
  m.points = { Vec3{ -5, -5, 0 }, Vec3{ 10, -5, 0 }, Vec3{ -5, 10, 0 } };
  m.triangles = { Triangle{ 0, 1, 2 } };
  for (int n : { 40, 100, 300 })
  {
    const double a = 0.25;
    std::vector<Vec3> seeds{ Vec3{} };
    for (int k = 0; k < n; ++k)
    {
      const double t = 2.0 * M_PI * k / n;
      seeds.push_back(Vec3{ 2 * a * std::cos(t), 2 * a * std::sin(t), 0 });
    }
    RestrictedVoronoiDiagram rvd(m);
    rvd.set_seeds(seeds, 2);
    int corners = 0;
    double total = 0;
    rvd.for_each_polygon(
      [&](std::size_t, const RVDPolygon& p)
      {
        total += polygon_area(p);
        if (p.seed == 0)
        {
          corners = p.size;
        }
      },
      1);
    EXPECT_EQ(corners, n);
    EXPECT_NEAR(total, 112.5, 1e-9);
    const RVDIntegrals I = rvd.integrate(true, 2);
    EXPECT_NEAR(I.mass[0], n * a * a * std::tan(M_PI / n), 1e-12);
    EXPECT_NEAR(I.total_mass, 112.5, 1e-9);
    EXPECT_NEAR(I.moment[0].x, 0.0, 1e-12);
  }
}

TEST(RVD, DegenerateSeedsStillPartitionExactly)
{
  // Seeds on a lattice aligned with the mesh: bisectors run exactly along mesh edges and
  // through mesh vertices; plus one exact duplicate seed (its cell must be empty).
  const TriangleMesh m = make_grid(8);
  std::vector<Vec3> seeds;
  for (int i = 0; i <= 4; ++i)
  {
    for (int j = 0; j <= 4; ++j)
    {
      seeds.push_back({ i / 4.0, j / 4.0, 0.0 });
    }
  }
  seeds.push_back(seeds[7]);
  RestrictedVoronoiDiagram rvd(m);
  rvd.set_seeds(seeds);
  const std::vector<double> a = facet_cell_areas(rvd, 1);
  for (std::size_t f = 0; f < m.n_faces(); ++f)
  {
    ASSERT_NEAR(a[f], face_area(m, f), 1e-12);
  }
  const RVDIntegrals I = rvd.integrate();
  EXPECT_EQ(I.mass.back(), 0.0);
  EXPECT_NEAR(I.mass[7], 1.0 / 16.0, 1e-14); // interior lattice cell: a 1/4 x 1/4 square
  EXPECT_NEAR(I.mass[0], 1.0 / 64.0, 1e-14); // corner cell
}

namespace
{

void expect_gradient_matches_finite_differences(const TriangleMesh& m,
  const std::vector<double>& rho)
{
  RestrictedVoronoiDiagram rvd(m, rho);
  std::vector<Vec3> x = sample_surface(m, 120, rho, 11);
  rvd.set_seeds(x);
  const RVDIntegrals I = rvd.integrate();
  const double h = 1e-5;
  double worst = 0;
  for (std::size_t i = 0; i < x.size(); i += 13)
  {
    const double gi = norm(I.gradient[i]);
    ASSERT_GT(gi, 0.0);
    for (int d = 0; d < 3; ++d)
    {
      std::vector<Vec3> xp = x, xm = x;
      xp[i][d] += h;
      xm[i][d] -= h;
      rvd.set_seeds(xp);
      const double fp = rvd.integrate().energy;
      rvd.set_seeds(xm);
      const double fm = rvd.integrate().energy;
      worst = std::max(worst, std::fabs((fp - fm) / (2 * h) - I.gradient[i][d]) / gi);
    }
  }
  EXPECT_LT(worst, 1e-6);
}

} // namespace

TEST(RVD, GradientMatchesCentralDifferencesUniform)
{
  expect_gradient_matches_finite_differences(make_icosphere(3), {});
}

TEST(RVD, GradientMatchesCentralDifferencesWithDensity)
{
  const TriangleMesh m = make_torus(1, 0.3, 40, 16);
  std::vector<double> rho(m.n_vertices());
  for (std::size_t v = 0; v < rho.size(); ++v)
  {
    rho[v] = 1.0 + 4.0 * m.points[v].x * m.points[v].x + m.points[v].z;
  }
  expect_gradient_matches_finite_differences(m, rho);
}

TEST(RVD, ResultsAreIdenticalForOneAndTwoThreads)
{
  const TriangleMesh m = make_torus(1, 0.3, 120, 40);
  RestrictedVoronoiDiagram rvd(m);
  rvd.set_seeds(sample_surface(m, 800, {}, 5), 1);
  const RVDIntegrals a = rvd.integrate(true, 1);
  rvd.set_seeds(sample_surface(m, 800, {}, 5), 2);
  const RVDIntegrals b = rvd.integrate(true, 2);
  ASSERT_GT(rvd.n_chunks(), 1u);
  EXPECT_EQ(a.energy, b.energy);
  EXPECT_EQ(a.mass, b.mass);
  for (std::size_t i = 0; i < a.moment.size(); ++i)
  {
    ASSERT_EQ(a.moment[i], b.moment[i]);
  }
}

TEST(RVD, BadInputThrows)
{
  const TriangleMesh m = make_grid(3);
  EXPECT_THROW(RestrictedVoronoiDiagram(m, std::vector<double>(3, 1.0)), InvalidInput);
  std::vector<double> rho(m.n_vertices(), 1.0);
  rho[2] = 0;
  EXPECT_THROW(RestrictedVoronoiDiagram(m, rho), InvalidInput);
  rho[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(RestrictedVoronoiDiagram(m, rho), InvalidInput);
  EXPECT_THROW(RestrictedVoronoiDiagram(TriangleMesh{}), InvalidInput);
  RestrictedVoronoiDiagram rvd(m);
  EXPECT_THROW(rvd.integrate(), InvalidInput);
  EXPECT_THROW(rvd.set_seeds({}), InvalidInput);
  EXPECT_THROW(
    rvd.set_seeds({ Vec3{ 0, std::numeric_limits<double>::infinity(), 0 } }), InvalidInput);
  EXPECT_THROW(sample_surface(m, 10, std::vector<double>(2, 1.0)), InvalidInput);
}

TEST(Sampling, IsDeterministicStratifiedAndOnTheSurface)
{
  const TriangleMesh m = make_icosphere(3, 2.0);
  const std::vector<Vec3> a = sample_surface(m, 500, {}, 42);
  const std::vector<Vec3> b = sample_surface(m, 500, {}, 42);
  const std::vector<Vec3> c = sample_surface(m, 500, {}, 43);
  ASSERT_EQ(a.size(), 500u);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  for (const Vec3& p : a)
  {
    EXPECT_LE(norm(p), 2.0 + 1e-12); // inside the circumscribed sphere: on a facet
    EXPECT_GT(norm(p), 1.9);
  }
  // Density 16 on the upper half (z > 0) makes sqrt(rho) = 4 there: about 4/5 of the samples.
  std::vector<double> rho(m.n_vertices());
  for (std::size_t v = 0; v < rho.size(); ++v)
  {
    rho[v] = m.points[v].z > 1e-9 ? 16.0 : 1.0;
  }
  const std::vector<Vec3> d = sample_surface(m, 2000, rho, 1);
  const auto up = std::count_if(d.begin(), d.end(), [](const Vec3& p) { return p.z > 0; });
  EXPECT_GT(up, 1500);
  EXPECT_LT(up, 1700);
}
