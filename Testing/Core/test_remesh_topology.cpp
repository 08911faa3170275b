// Issue 11's generated failures, through the whole pipeline with its defaults: each result
// is homeomorphic to its input with N vertices within 2 %, or says how many its topology
// needs (MinimumSamples) and has that many.
#include "kcvt/names.h"
#include "kcvt/primitives.h"
#include "kcvt/remesh.h"
#include "kcvt/topology.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <map>

using namespace kcvt;

namespace
{

TriangleMesh translated(TriangleMesh m, const Vec3& t)
{
  for (Vec3& p : m.points)
  {
    p += t;
  }
  return m;
}

void append(TriangleMesh& to, const TriangleMesh& m)
{
  const auto offset = static_cast<std::uint32_t>(to.points.size());
  to.points.insert(to.points.end(), m.points.begin(), m.points.end());
  for (const Triangle& t : m.triangles)
  {
    to.triangles.push_back({ t[0] + offset, t[1] + offset, t[2] + offset });
  }
}

RemeshResult expect_right(const TriangleMesh& s, std::size_t n, int threads = 2)
{
  RemeshParams p;
  p.n_samples = n;
  p.threads = threads;
  const RemeshResult r = remesh(s, p);
  const TopologyReport w = analyse_topology(r.mesh), t = analyse_topology(s);
  EXPECT_TRUE(r.homeomorphic) << "components " << w.n_components << "/" << t.n_components
                              << ", loops " << w.n_boundary_loops << "/" << t.n_boundary_loops
                              << ", chi " << w.euler_characteristic << "/"
                              << t.euler_characteristic;
  const double v = static_cast<double>(r.mesh.n_vertices());
  if (r.report.has(names::MinimumSamples))
  {
    EXPECT_EQ(r.report.value(names::MinimumSamples), v);
    EXPECT_GT(v, 1.02 * static_cast<double>(n));
  }
  else
  {
    EXPECT_LE(std::fabs(v - static_cast<double>(n)), 0.02 * static_cast<double>(n))
      << v << " vertices for N = " << n;
  }
  EXPECT_EQ(r.report.value(names::DualCertified, -1), 1.0);
  kcvt_test::expect_consistent_attempts(r.report, n);
  std::printf("  %g attempts (SeedBudget %g): %.2f s of %.2f s re-running\n",
    r.report.value(names::AimAttempts),
    r.report.value(names::SeedBudget, static_cast<double>(n)),
    r.report.value(names::AimSeconds),
    r.report.value(names::PipelineSeconds));
  return r;
}

// A plate of 9 x 11 unit cells, 1 thick, with the 20 cells at odd (i, j) left out: the
// boundary of the union of the cubes, each face two triangles, scaled by 0.1. Holes only
// touch full cells along faces, so the surface is a closed manifold of genus 20.
TriangleMesh make_genus20_plate()
{
  const auto filled = [](int i, int j)
  { return i >= 0 && i < 9 && j >= 0 && j < 11 && (i % 2 == 0 || j % 2 == 0); };
  TriangleMesh m;
  std::map<std::array<int, 3>, std::uint32_t> index;
  const auto vertex = [&](int x, int y, int z)
  {
    auto [it, added] = index.insert({ { x, y, z }, static_cast<std::uint32_t>(m.points.size()) });
    if (added)
    {
      m.points.push_back({ 0.1 * x, 0.1 * y, 0.1 * z });
    }
    return it->second;
  };
  // Outward face of a cube: corner c, axes u x v = the outward normal.
  const auto quad = [&](std::array<int, 3> c, std::array<int, 3> u, std::array<int, 3> v)
  {
    const std::uint32_t a = vertex(c[0], c[1], c[2]);
    const std::uint32_t b = vertex(c[0] + u[0], c[1] + u[1], c[2] + u[2]);
    const std::uint32_t d = vertex(c[0] + u[0] + v[0], c[1] + u[1] + v[1], c[2] + u[2] + v[2]);
    const std::uint32_t e = vertex(c[0] + v[0], c[1] + v[1], c[2] + v[2]);
    m.triangles.push_back({ a, b, d });
    m.triangles.push_back({ a, d, e });
  };
  const std::array<int, 3> X{ 1, 0, 0 }, Y{ 0, 1, 0 }, Z{ 0, 0, 1 };
  for (int i = 0; i < 9; ++i)
  {
    for (int j = 0; j < 11; ++j)
    {
      if (!filled(i, j))
      {
        continue;
      }
      if (!filled(i + 1, j))
        quad({ i + 1, j, 0 }, Y, Z);
      if (!filled(i - 1, j))
        quad({ i, j, 0 }, Z, Y);
      if (!filled(i, j + 1))
        quad({ i, j + 1, 0 }, Z, X);
      if (!filled(i, j - 1))
        quad({ i, j, 0 }, X, Z);
      quad({ i, j, 1 }, X, Y);
      quad({ i, j, 0 }, Y, X);
    }
  }
  return m;
}

} // namespace

TEST(RemeshTopology, Genus20Plate)
{
  const TriangleMesh s = make_genus20_plate();
  const TopologyReport t = analyse_topology(s);
  ASSERT_TRUE(t.is_closed_manifold());
  ASSERT_EQ(t.euler_characteristic, -38); // 2 - 2 * 20
  expect_right(s, 1000);
}

TEST(RemeshTopology, Genus20PlateAssembledFromPartsOrientedEachItsOwnWay)
{
  // boeing.off: parts oriented each its own way, one surface only after welding. Here the
  // faces of the plate's x < 0.45 half are reversed: the same surface, orientable, but the
  // edges along the seam are traversed the same way by both their faces. The stages read
  // S's orientation (the dual walks a vertex's fan "counter-clockwise" and stops at the
  // first reversed face, so a seam vertex looks like a border vertex; vertex normals cancel
  // across the seam), and the refinement inserted seeds at failures no seed can remove:
  // before the orientation (DESIGN §18.4) the result was not homeomorphic.
  TriangleMesh s = make_genus20_plate();
  std::size_t reversed = 0;
  for (std::size_t f = 0; f < s.n_faces(); ++f)
  {
    if ((s.corner(f, 0).x + s.corner(f, 1).x + s.corner(f, 2).x) / 3.0 < 0.45)
    {
      std::swap(s.triangles[f][1], s.triangles[f][2]);
      ++reversed;
    }
  }
  const TopologyReport t = analyse_topology(s);
  ASSERT_TRUE(t.orientable);
  ASSERT_FALSE(t.consistently_oriented);
  const RemeshResult r = expect_right(s, 1000);
  // The closed plate is turned outward: the reversed half goes back.
  EXPECT_EQ(r.report.value(names::ReorientedFaces), static_cast<double>(reversed));
  EXPECT_EQ(r.report.value(names::ReorientedPatches), 1.0);
  EXPECT_TRUE(analyse_topology(r.mesh).consistently_oriented);
}

TEST(RemeshTopology, TwoTubesCloserThanOneSpacing)
{
  // Two fingers 1 long, 0.1 thick, 0.03 apart; N = 300 gives a spacing of about 0.05.
  TriangleMesh s = make_box(1, 0.1, 0.1, 0.025);
  append(s, translated(make_box(1, 0.1, 0.1, 0.025), { 0, 0.13, 0 }));
  expect_right(s, 300);
}

TEST(RemeshTopology, ThinBladeSampledCoarserThanItsThickness)
{
  // 0.01 thick, its triangles 0.05 long: one quad across the thickness.
  expect_right(make_box(1, 1, 0.01, 0.05), 400);
}

TEST(RemeshTopology, FiftySmallComponentsAtN200)
{
  TriangleMesh s;
  for (int i = 0; i < 50; ++i)
  {
    append(s, make_icosphere(1, 0.1, { 0.3 * (i % 10), 0.3 * (i / 10), 0 }));
  }
  expect_right(s, 200);
}

TEST(RemeshTopology, FiftyComponentsAtN100TakeAReRunAndSaySo)
{
  // 50 components need at least 4 vertices each: the first attempt lands at 200, the
  // budget loop tries a smaller budget, and the stage times count both attempts.
  TriangleMesh s;
  for (int i = 0; i < 50; ++i)
  {
    append(s, make_icosphere(1, 0.1, { 0.3 * (i % 10), 0.3 * (i / 10), 0 }));
  }
  const RemeshResult r = expect_right(s, 100);
  EXPECT_GE(r.report.value(names::AimAttempts), 2.0);
  EXPECT_GT(r.report.value(names::AimSeconds), 0.0);
}
