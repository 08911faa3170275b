// Jet-fitting curvature against analytic values on generated shapes (DESIGN §2, §9.4).
#include "kcvt/curvature.h"
#include "kcvt/errors.h"
#include "kcvt/mesh_io.h"
#include "kcvt/primitives.h"

#include "test_helpers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <limits>
#include <random>
#include <string>

using namespace kcvt;

namespace
{

constexpr double kPi = 3.14159265358979323846;

//! Uniform in [-1, 1) from the raw mt19937 stream (whose output the standard fixes, unlike
//! std::uniform_real_distribution's), so the jitter is the same with every library.
double unit_noise(std::mt19937& g)
{
  return 2.0 * (static_cast<double>(g()) / 4294967296.0) - 1.0;
}

//! Closed cylinder: make_open_cylinder plus two flat caps of concentric rings.
TriangleMesh make_closed_cylinder(double r, double height, int nu, int nh, int ncap)
{
  TriangleMesh m = make_open_cylinder(r, height, nu, nh);
  for (int side = 0; side < 2; ++side)
  {
    const double z = side == 0 ? 0.0 : height;
    // Ring k (k = ncap is the cylinder's rim, k = 0 the centre point).
    std::vector<std::vector<std::uint32_t>> ring(ncap + 1);
    for (int i = 0; i < nu; ++i)
    {
      ring[ncap].push_back(static_cast<std::uint32_t>((side == 0 ? 0 : nh) * nu + i));
    }
    for (int k = 1; k < ncap; ++k)
    {
      for (int i = 0; i < nu; ++i)
      {
        const double u = 2 * kPi * i / nu, rr = r * k / ncap;
        ring[k].push_back(static_cast<std::uint32_t>(m.points.size()));
        m.points.push_back({ rr * std::cos(u), rr * std::sin(u), z });
      }
    }
    const auto centre = static_cast<std::uint32_t>(m.points.size());
    m.points.push_back({ 0, 0, z });
    auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c)
    {
      // Bottom cap faces -z, top cap +z (outward).
      if (side == 0)
      {
        m.triangles.push_back({ a, c, b });
      }
      else
      {
        m.triangles.push_back({ a, b, c });
      }
    };
    for (int i = 0; i < nu; ++i)
    {
      const int j = (i + 1) % nu;
      add(centre, ring[1][i], ring[1][j]);
      for (int k = 1; k < ncap; ++k)
      {
        add(ring[k][i], ring[k + 1][i], ring[k + 1][j]);
        add(ring[k][i], ring[k + 1][j], ring[k][j]);
      }
    }
  }
  return m;
}

void jitter(TriangleMesh& m, double amplitude, std::uint32_t seed)
{
  std::mt19937 g(seed);
  for (Vec3& p : m.points)
  {
    p.x += amplitude * unit_noise(g);
    p.y += amplitude * unit_noise(g);
    p.z += amplitude * unit_noise(g);
  }
}

} // namespace

TEST(Curvature, SphereBothCurvaturesAreOneOverR)
{
  const double R = 2.0;
  const TriangleMesh m = make_icosphere(4, R);
  const CurvatureResult c = estimate_curvature(m);
  ASSERT_EQ(c.kappa1.size(), m.n_vertices());
  double worst = 0;
  for (std::size_t v = 0; v < m.n_vertices(); ++v)
  {
    EXPECT_GE(c.kappa1[v], c.kappa2[v]);
    worst = std::max({ worst, std::fabs(c.kappa1[v] * R - 1), std::fabs(c.kappa2[v] * R - 1) });
    EXPECT_DOUBLE_EQ(c.kappa_max[v], std::max(std::fabs(c.kappa1[v]), std::fabs(c.kappa2[v])));
    // The fitted normal is the outward radial direction.
    EXPECT_GT(dot(c.normal[v], normalized(m.points[v])), 0.999);
    EXPECT_EQ(c.status[v], FitStatus::Ok);
    EXPECT_GE(c.n_points[v], 20u);
  }
  EXPECT_LT(worst, 0.02) << "max relative error of k1, k2 on the sphere";
  std::printf("[ measured ] sphere L4: max |k/(1/R) - 1| = %.3g\n", worst);
  EXPECT_EQ(c.n_failed + c.n_few_points + c.n_lower_degree + c.n_unreferenced, 0u);
}

TEST(Curvature, InwardNormalsFlipTheSign)
{
  TriangleMesh m = make_icosphere(4);
  for (Triangle& t : m.triangles)
  {
    std::swap(t[1], t[2]);
  }
  const CurvatureResult c = estimate_curvature(m);
  for (std::size_t v = 0; v < m.n_vertices(); ++v)
  {
    EXPECT_NEAR(c.kappa1[v], -1.0, 0.02);
    EXPECT_NEAR(c.kappa2[v], -1.0, 0.02);
    EXPECT_NEAR(c.kappa_max[v], 1.0, 0.02);
    EXPECT_LT(dot(c.normal[v], m.points[v]), -0.999);
  }
}

TEST(Curvature, OpenCylinderAwayFromTheEnds)
{
  const double r = 0.5, height = 2.0;
  const int nu = 64, nh = 64; // edges about 0.049 x 0.031
  const TriangleMesh m = make_open_cylinder(r, height, nu, nh);
  const CurvatureResult c = estimate_curvature(m);
  double worst_max = 0, worst_min = 0, worst_dir = 0;
  for (std::size_t v = 0; v < m.n_vertices(); ++v)
  {
    const double z = m.points[v].z;
    if (z < 0.25 * height || z > 0.75 * height)
    {
      continue;
    }
    worst_max = std::max(worst_max, std::fabs(c.kappa_max[v] * r - 1));
    worst_min = std::max(worst_min, std::fabs(c.kappa2[v] * r));
    // kappa1 = +1/r (outward normals), its direction is horizontal.
    EXPECT_GT(c.kappa1[v], 0);
    worst_dir = std::max(worst_dir, std::fabs(c.d1[v].z));
  }
  EXPECT_LT(worst_max, 0.03);
  EXPECT_LT(worst_min, 0.05);
  EXPECT_LT(worst_dir, 0.05);
  std::printf("[ measured ] open cylinder: max |kmax r - 1| = %.3g, max |kmin r| = %.3g, "
              "max |d1.z| = %.3g\n",
    worst_max,
    worst_min,
    worst_dir);
  // Border vertices are fitted too, with whatever their rings hold.
  for (std::size_t v = 0; v < m.n_vertices(); ++v)
  {
    EXPECT_NE(c.status[v], FitStatus::Failed);
    EXPECT_TRUE(std::isfinite(c.kappa1[v]));
  }
}

TEST(Curvature, ClosedCylinderSideAndCaps)
{
  const double r = 0.5, height = 2.0;
  const TriangleMesh m = make_closed_cylinder(r, height, 64, 64, 10);
  const CurvatureResult c = estimate_curvature(m);
  EXPECT_EQ(c.n_failed, 0u);
  EXPECT_EQ(c.n_unreferenced, 0u);
  double worst_side = 0, worst_cap = 0;
  for (std::size_t v = 0; v < m.n_vertices(); ++v)
  {
    const Vec3& p = m.points[v];
    const double rho = std::hypot(p.x, p.y);
    if (std::fabs(rho - r) < 1e-9 && p.z > 0.25 * height && p.z < 0.75 * height)
    {
      worst_side =
        std::max({ worst_side, std::fabs(c.kappa1[v] * r - 1), std::fabs(c.kappa2[v] * r) });
    }
    else if (rho < 0.5 * r && (p.z == 0 || p.z == height))
    {
      worst_cap = std::max(worst_cap, c.kappa_max[v] * r); // flat: 0
    }
  }
  EXPECT_LT(worst_side, 0.03);
  EXPECT_LT(worst_cap, 1e-6);
  std::printf("[ measured ] closed cylinder: side max error (x r) = %.3g, cap |k| r = %.3g\n",
    worst_side,
    worst_cap);
}

TEST(Curvature, TorusAnalytic)
{
  const double R = 1.0, r = 0.3;
  const TriangleMesh m = make_torus(R, r, 160, 64);
  const CurvatureResult c = estimate_curvature(m);
  double worst_tube = 0, worst_ring = 0;
  for (std::size_t v = 0; v < m.n_vertices(); ++v)
  {
    const Vec3& p = m.points[v];
    const double cv = (std::hypot(p.x, p.y) - R) / r; // cos of the tube angle
    const double k_tube = 1 / r, k_ring = cv / (R + r * cv);
    worst_tube = std::max(worst_tube, std::fabs(c.kappa1[v] / k_tube - 1));
    worst_ring = std::max(worst_ring, std::fabs(c.kappa2[v] - k_ring) / (1 / (R - r)));
    if (cv > 0.2)
    {
      EXPECT_GT(c.gaussian(v), 0) << "outer half is elliptic";
    }
    else if (cv < -0.2)
    {
      EXPECT_LT(c.gaussian(v), 0) << "inner half is hyperbolic";
    }
  }
  EXPECT_LT(worst_tube, 0.05);
  // The ring curvature crosses 0, so its error is taken relative to its largest value
  // 1/(R - r).
  EXPECT_LT(worst_ring, 0.05);
  std::printf("[ measured ] torus: max |k1 r - 1| = %.3g, max |k2 - k_ring| (R - r) = %.3g\n",
    worst_tube,
    worst_ring);
}

TEST(Curvature, FlatGridIsZeroIncludingTheBorder)
{
  const TriangleMesh m = make_grid(20);
  const CurvatureResult c = estimate_curvature(m);
  for (std::size_t v = 0; v < m.n_vertices(); ++v)
  {
    EXPECT_NE(c.status[v], FitStatus::Failed);
    EXPECT_LT(c.kappa_max[v], 1e-8);
    EXPECT_NEAR(std::fabs(c.normal[v].z), 1.0, 1e-9);
  }
  // Corner vertices have few points within 3 rings (10 at a degree-3 corner).
  EXPECT_GT(c.n_few_points, 0u);
}

TEST(Curvature, ThinSlabSheetsStayFlat)
{
  // Slab 1 x 1 x 0.01 with h = 0.02 > t: a Euclidean neighbourhood of a top vertex would
  // hold bottom vertices; topological rings never leave the sheet, so away from the rim
  // (3 rings = 0.06) both sheets are exactly flat, with normals +z on top and -z below.
  const double t = 0.01, h = 0.02;
  const TriangleMesh m = make_box(1, 1, t, h);
  const CurvatureResult c = estimate_curvature(m);
  std::size_t n = 0;
  for (std::size_t v = 0; v < m.n_vertices(); ++v)
  {
    const Vec3& p = m.points[v];
    if (p.x < 0.1 || p.x > 0.9 || p.y < 0.1 || p.y > 0.9)
    {
      continue;
    }
    ++n;
    EXPECT_LT(c.kappa_max[v], 1e-8);
    EXPECT_NEAR(c.normal[v].z, p.z == 0 ? -1.0 : 1.0, 1e-12);
  }
  EXPECT_GT(n, 2000u);
}

TEST(Curvature, NoisySphereErrorStaysBounded)
{
  // Jitter of 1% of the mean edge length (uniform per coordinate, fixed seed).
  TriangleMesh m = make_icosphere(4);
  const double h = 0.076; // mean edge of icosphere level 4, radius 1
  jitter(m, 0.01 * h, 12345u);
  const CurvatureResult c = estimate_curvature(m);
  double worst = 0, sum = 0;
  for (std::size_t v = 0; v < m.n_vertices(); ++v)
  {
    const double e = std::max(std::fabs(c.kappa1[v] - 1), std::fabs(c.kappa2[v] - 1));
    worst = std::max(worst, e);
    sum += e;
  }
  const double mean = sum / m.n_vertices();
  EXPECT_LT(worst, 0.10);
  EXPECT_LT(mean, 0.03);
  std::printf(
    "[ measured ] sphere L4 + 1%% h jitter: max |k R - 1| = %.3g, mean = %.3g\n", worst, mean);
}

TEST(Curvature, DeterministicAcrossThreadCounts)
{
  TriangleMesh m = make_torus(1.0, 0.3, 80, 24);
  jitter(m, 1e-3, 7u);
  CurvatureParams p;
  p.threads = 1;
  const CurvatureResult a = estimate_curvature(m, p);
  p.threads = 2;
  const CurvatureResult b = estimate_curvature(m, p);
  p.threads = 0;
  const CurvatureResult z = estimate_curvature(m, p);
  for (std::size_t v = 0; v < m.n_vertices(); ++v)
  {
    EXPECT_EQ(a.kappa1[v], b.kappa1[v]);
    EXPECT_EQ(a.kappa2[v], b.kappa2[v]);
    EXPECT_EQ(a.d1[v], b.d1[v]);
    EXPECT_EQ(a.kappa1[v], z.kappa1[v]);
  }
}

TEST(Curvature, UnreferencedAndTinyComponents)
{
  TriangleMesh m = make_icosphere(4);
  const auto n0 = static_cast<std::uint32_t>(m.n_vertices());
  m.points.push_back({ 5, 5, 5 }); // unreferenced
  // A lone triangle: 3 points, too few for any fit.
  m.points.push_back({ 3, 0, 0 });
  m.points.push_back({ 4, 0, 0 });
  m.points.push_back({ 3, 1, 0 });
  m.triangles.push_back({ n0 + 1, n0 + 2, n0 + 3 });
  const CurvatureResult c = estimate_curvature(m);
  EXPECT_EQ(c.status[n0], FitStatus::Unreferenced);
  EXPECT_EQ(c.kappa_max[n0], 0.0);
  EXPECT_EQ(c.n_unreferenced, 1u);
  EXPECT_EQ(c.n_failed, 3u);
  for (std::uint32_t k = 1; k <= 3; ++k)
  {
    EXPECT_EQ(c.status[n0 + k], FitStatus::Failed);
    EXPECT_EQ(c.kappa1[n0 + k], 0.0);
  }
  EXPECT_NEAR(c.kappa1[0], 1.0, 0.02);
}

TEST(Curvature, SmallComponentFallsBackToDegreeTwo)
{
  // A spherical cap of 7 points (the pole and a hexagon at polar angle th): every vertex
  // sees all 7 within 2 rings, too few for degree 3 (10), enough for degree 2. At the pole
  // the points lie exactly on a paraboloid of revolution z = -(1 - cos th) rho^2 / sin^2 th,
  // whose curvature is 2 (1 - cos th) / sin^2 th.
  const double th = 0.3;
  TriangleMesh m;
  m.points.push_back({ 0, 0, 1 });
  for (int i = 0; i < 6; ++i)
  {
    const double u = 2 * kPi * i / 6;
    m.points.push_back({ std::sin(th) * std::cos(u), std::sin(th) * std::sin(u), std::cos(th) });
  }
  for (std::uint32_t i = 0; i < 6; ++i)
  {
    m.triangles.push_back({ 0, 1 + i, 1 + (i + 1) % 6 });
  }
  const CurvatureResult c = estimate_curvature(m);
  EXPECT_EQ(c.n_lower_degree, 7u);
  const double k = 2 * (1 - std::cos(th)) / (std::sin(th) * std::sin(th));
  EXPECT_NEAR(c.kappa1[0], k, 1e-9);
  EXPECT_NEAR(c.kappa2[0], k, 1e-9);
  for (std::size_t v = 0; v < 7; ++v)
  {
    EXPECT_EQ(c.status[v], FitStatus::LowerDegree);
    EXPECT_EQ(c.n_points[v], 7u);
    EXPECT_TRUE(std::isfinite(c.kappa1[v]));
  }
}

TEST(Curvature, BadInputThrows)
{
  TriangleMesh tiny;
  tiny.points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } };
  tiny.triangles = { { 0, 1, 2 } };
  EXPECT_THROW(estimate_curvature(tiny), InvalidInput);

  TriangleMesh four = tiny;
  four.points.push_back({ 0, 0, 1 });
  four.triangles = { { 0, 1, 2 }, { 0, 3, 1 }, { 1, 3, 2 }, { 2, 3, 0 } };
  EXPECT_THROW(estimate_curvature(four), InvalidInput); // 4 < 6 vertices: nothing fits

  TriangleMesh nan = make_icosphere(1);
  nan.points[3].y = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(estimate_curvature(nan), InvalidInput);

  TriangleMesh bad_index = make_icosphere(1);
  bad_index.triangles[0][1] = 1000;
  EXPECT_THROW(estimate_curvature(bad_index), InvalidInput);

  EXPECT_THROW(estimate_curvature(TriangleMesh{}), InvalidInput);

  CurvatureParams p;
  p.monge_degree = 4;
  p.fitting_degree = 3;
  EXPECT_THROW(estimate_curvature(make_icosphere(1), p), InvalidInput);
  // A Monge form of degree 1 carries no curvature (CGAL would read past its coefficients).
  p = {};
  p.monge_degree = 1;
  EXPECT_THROW(estimate_curvature(make_icosphere(1), p), InvalidInput);
  p.fitting_degree = 1;
  EXPECT_THROW(estimate_curvature(make_icosphere(1), p), InvalidInput);
  p = {};
  p.max_rings = 0;
  EXPECT_THROW(estimate_curvature(make_icosphere(1), p), InvalidInput);
}

TEST(Curvature, ProgressCanAbort)
{
  CurvatureParams p;
  int calls = 0;
  p.progress = [&](double, const std::string&) { return ++calls < 2; };
  EXPECT_THROW(estimate_curvature(make_icosphere(3), p), Aborted);
  EXPECT_EQ(calls, 2);
}

TEST(Curvature, RealMeshScalesAsOneOverLength)
{
  // fandisk (CAD, sharp creases): no fit fails, and scaling by 2 (exact in floating point)
  // halves every curvature.
  KCVT_READ_SHARED_MESH_OR_SKIP(m, "fandisk_cgal.off");
  const TriangleMesh m2 = kcvt_test::scaled(m, 2.0);
  const CurvatureResult a = estimate_curvature(m);
  const CurvatureResult b = estimate_curvature(m2);
  EXPECT_EQ(a.n_failed, 0u);
  for (std::size_t v = 0; v < m.n_vertices(); ++v)
  {
    EXPECT_NEAR(b.kappa1[v], 0.5 * a.kappa1[v], 1e-9 * (1 + std::fabs(a.kappa1[v])));
    EXPECT_NEAR(b.kappa2[v], 0.5 * a.kappa2[v], 1e-9 * (1 + std::fabs(a.kappa2[v])));
    EXPECT_EQ(a.status[v], b.status[v]);
  }
}
