// fit_to_surface(): least-squares offsets of a remesh's vertices along their normals.
#include "kcvt/errors.h"
#include "kcvt/metrics.h"
#include "kcvt/primitives.h"
#include "kcvt/surface_fit.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace kcvt;

namespace
{

double mean_distance(const TriangleMesh& from, const TriangleMesh& to)
{
  return one_way_distance(from, to, 200000, 2).mean;
}

// Coarse icosphere against a fine one: all coarse triangles are chords under the sphere,
// so the sphere-to-remesh distance is one-signed; the fit makes them straddle it. For a
// chord of circumradius a the mean distance drops from about a^2/(4R) to about half.
TEST(SurfaceFit, SphereChordsStraddleAndHalveTheDistance)
{
  const TriangleMesh sphere = make_icosphere(6);
  TriangleMesh w = make_icosphere(2);
  const TriangleMesh before = w;
  const double d0 = mean_distance(sphere, w);
  const SurfaceFitReport r = fit_to_surface(w, sphere);
  const double d1 = mean_distance(sphere, w);
  EXPECT_LT(d1, 0.6 * d0) << "before " << d0 << " after " << d1;
  EXPECT_EQ(w.triangles, before.triangles);
  EXPECT_EQ(r.n_moved, w.n_vertices());
  EXPECT_EQ(r.n_reverted, 0u);
  // Every vertex moved outwards (the faces were inside), by less than the reach.
  for (std::size_t v = 0; v < w.n_vertices(); ++v)
  {
    EXPECT_GT(norm(w.points[v]), 1.0 + 1e-4);
  }
  EXPECT_LT(r.max_displacement, 0.5 * mean_edge_length(before));
}

TEST(SurfaceFit, FlatPlaneDoesNotMove)
{
  const TriangleMesh plane = make_grid(40);
  TriangleMesh w = make_grid(5);
  const TriangleMesh before = w;
  const SurfaceFitReport r = fit_to_surface(w, plane);
  EXPECT_LT(r.max_displacement, 1e-12);
  for (std::size_t v = 0; v < w.n_vertices(); ++v)
  {
    EXPECT_LT(distance(w.points[v], before.points[v]), 1e-12);
  }
}

// A sheet farther than max_offset times the edge length is another sheet: ignored.
TEST(SurfaceFit, SurfaceOutOfReachIsIgnored)
{
  TriangleMesh far = make_grid(40);
  for (Vec3& p : far.points)
  {
    p.z += 0.5; // the coarse grid's edges are 0.2 (or 0.28 diagonally), reach <= 0.12
  }
  TriangleMesh w = make_grid(5);
  const TriangleMesh before = w;
  const SurfaceFitReport r = fit_to_surface(w, far);
  EXPECT_EQ(r.n_moved, 0u);
  EXPECT_EQ(w.points, before.points);
}

// Open cylinder: the border circles stay exactly; interior vertices move outwards.
TEST(SurfaceFit, BorderVerticesStay)
{
  const TriangleMesh fine = make_open_cylinder(1.0, 2.0, 256, 64);
  TriangleMesh w = make_open_cylinder(1.0, 2.0, 12, 6);
  const TriangleMesh before = w;
  const double d0 = mean_distance(fine, w);
  fit_to_surface(w, fine);
  const double d1 = mean_distance(fine, w);
  EXPECT_LT(d1, 0.7 * d0) << "before " << d0 << " after " << d1;
  std::size_t n_border = 0, n_inner = 0;
  double zmin = 1e300, zmax = -1e300;
  for (const Vec3& p : before.points)
  {
    zmin = std::min(zmin, p.z);
    zmax = std::max(zmax, p.z);
  }
  for (std::size_t v = 0; v < w.n_vertices(); ++v)
  {
    const Vec3& p = before.points[v];
    if (p.z == zmin || p.z == zmax)
    {
      EXPECT_EQ(w.points[v], p);
      ++n_border;
    }
    else
    {
      EXPECT_GT(std::hypot(w.points[v].x, w.points[v].y), 1.0);
      ++n_inner;
    }
  }
  EXPECT_EQ(n_border, 24u);
  EXPECT_GT(n_inner, 0u);
}

TEST(SurfaceFit, SameResultForAnyThreadCount)
{
  const TriangleMesh torus = make_torus(1.0, 0.3, 160, 60);
  TriangleMesh a = make_torus(1.0, 0.3, 24, 9), b = a;
  SurfaceFitParams p1, p2;
  p1.threads = 1;
  p2.threads = 2;
  p1.iterations = p2.iterations = 2;
  fit_to_surface(a, torus, p1);
  fit_to_surface(b, torus, p2);
  EXPECT_EQ(a.points, b.points);
}

TEST(SurfaceFit, BadParametersThrow)
{
  const TriangleMesh s = make_icosphere(3);
  TriangleMesh w = make_icosphere(1);
  SurfaceFitParams p;
  p.max_offset = 0;
  EXPECT_THROW(fit_to_surface(w, s, p), InvalidInput);
  p = {};
  p.iterations = 0;
  EXPECT_THROW(fit_to_surface(w, s, p), InvalidInput);
  TriangleMesh empty;
  EXPECT_THROW(fit_to_surface(empty, s), InvalidInput);
}

} // namespace

TEST(SurfaceFit, NeverLowersTheWorstTriangle)
{
  // A plane with a narrow bump under one vertex of a flat grid remesh (cells 0.5, right
  // isosceles triangles, Q 0.717 all): the fit lifts that vertex (and a little its
  // neighbours), which makes the triangles where it is an acute corner worse than any
  // before, by more than the 5 % the fit may take. Those moves are put back; the far
  // vertices have nothing to move for.
  TriangleMesh bump = make_grid(160, 4.0);
  for (Vec3& p : bump.points)
  {
    const double r2 = (p.x - 2.0) * (p.x - 2.0) + (p.y - 2.0) * (p.y - 2.0);
    p.z = 0.25 * std::exp(-r2 / 0.05);
  }
  TriangleMesh w = make_grid(8, 4.0);
  const auto worst = [](const TriangleMesh& m)
  {
    std::pair<double, double> r{ 1.0, 180.0 };
    for (const Triangle& t : m.triangles)
    {
      const Vec3 &a = m.points[t[0]], &b = m.points[t[1]], &c = m.points[t[2]];
      r.first = std::min(r.first, triangle_quality(a, b, c));
      r.second = std::min(r.second, triangle_min_angle_deg(a, b, c));
    }
    return r;
  };
  const auto before = worst(w);
  ASSERT_NEAR(before.first, 0.717, 0.001);
  const SurfaceFitReport r = fit_to_surface(w, bump);
  const auto after = worst(w);
  EXPECT_GE(after.first, 0.95 * before.first);
  EXPECT_GE(after.second, 0.95 * before.second);
  EXPECT_GT(r.n_reverted, 0u);
}
