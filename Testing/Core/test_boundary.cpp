// Issue 12, item 1 (DESIGN §22): on open surfaces the remesh keeps the input's border loops.
// Its border vertices lie on the input's border, its border edges follow it (length and
// Hausdorff distance against the spacing), a hole smaller than the spacing keeps its loop,
// and 1 or 2 threads give the same mesh.
#include "kcvt/cvt.h"
#include "kcvt/primitives.h"
#include "kcvt/remesh.h"
#include "kcvt/topology.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

using namespace kcvt;

namespace
{

// A flat annulus r_in <= r <= r_out in z = 0: rings spaced geometrically (so a tiny hole
// gets small triangles around it), n_theta segments per ring.
TriangleMesh make_annulus(double r_in, double r_out, int n_rings, int n_theta)
{
  TriangleMesh m;
  for (int i = 0; i <= n_rings; ++i)
  {
    const double r = r_in * std::pow(r_out / r_in, double(i) / n_rings);
    for (int j = 0; j < n_theta; ++j)
    {
      const double t = 2 * M_PI * j / n_theta;
      m.points.push_back({ r * std::cos(t), r * std::sin(t), 0.0 });
    }
  }
  const auto id = [&](int i, int j)
  { return static_cast<std::uint32_t>(i * n_theta + j % n_theta); };
  for (int i = 0; i < n_rings; ++i)
  {
    for (int j = 0; j < n_theta; ++j)
    {
      m.triangles.push_back({ id(i, j), id(i, j + 1), id(i + 1, j + 1) });
      m.triangles.push_back({ id(i, j), id(i + 1, j + 1), id(i + 1, j) });
    }
  }
  return m;
}

// The upper half of a unit sphere as a latitude-longitude grid (a fan at the pole): one
// border loop, the equator, a regular n_theta-gon.
TriangleMesh make_hemisphere(int n_lat, int n_theta)
{
  TriangleMesh m;
  m.points.push_back({ 0, 0, 1 });
  for (int i = 1; i <= n_lat; ++i)
  {
    const double phi = 0.5 * M_PI * i / n_lat;
    for (int j = 0; j < n_theta; ++j)
    {
      const double t = 2 * M_PI * j / n_theta;
      m.points.push_back(
        { std::sin(phi) * std::cos(t), std::sin(phi) * std::sin(t), std::cos(phi) });
    }
  }
  const auto id = [&](int i, int j)
  { return static_cast<std::uint32_t>(1 + (i - 1) * n_theta + j % n_theta); };
  for (int j = 0; j < n_theta; ++j)
  {
    m.triangles.push_back({ 0, id(1, j), id(1, j + 1) });
  }
  for (int i = 1; i < n_lat; ++i)
  {
    for (int j = 0; j < n_theta; ++j)
    {
      m.triangles.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      m.triangles.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  return m;
}

using Segment = std::pair<Vec3, Vec3>;

std::vector<Segment> border_segments(const TriangleMesh& m)
{
  std::vector<std::pair<std::pair<std::uint32_t, std::uint32_t>, int>> e;
  for (const Triangle& t : m.triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      e.push_back({ { std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3]) }, 1 });
    }
  }
  std::sort(e.begin(), e.end());
  std::vector<Segment> out;
  for (std::size_t i = 0; i < e.size();)
  {
    std::size_t j = i;
    while (j < e.size() && e[j].first == e[i].first)
    {
      ++j;
    }
    if (j - i == 1)
    {
      out.push_back({ m.points[e[i].first.first], m.points[e[i].first.second] });
    }
    i = j;
  }
  return out;
}

double distance_to(const Vec3& p, const std::vector<Segment>& segments)
{
  double best = 1e300;
  for (const auto& [a, b] : segments)
  {
    const Vec3 d = b - a;
    const double t = std::clamp(dot(p - a, d) / std::max(dot(d, d), 1e-300), 0.0, 1.0);
    best = std::min(best, distance(p, a + t * d));
  }
  return best;
}

double total_length(const std::vector<Segment>& segments)
{
  double l = 0;
  for (const auto& [a, b] : segments)
  {
    l += distance(a, b);
  }
  return l;
}

// What the remesh W of S must show along S's border at spacing h.
void expect_border_kept(const TriangleMesh& s, const TriangleMesh& w, double h)
{
  const std::vector<Segment> sb = border_segments(s), wb = border_segments(w);
  ASSERT_FALSE(wb.empty());
  const double diag = bounding_box(s).diagonal();
  double worst = 0;
  for (const auto& [a, b] : wb)
  {
    worst = std::max({ worst, distance_to(a, sb), distance_to(b, sb) });
  }
  EXPECT_LT(worst, 1e-9 * diag) << "a border vertex of the remesh is off the input's border";
  const double ls = total_length(sb), lw = total_length(wb);
  EXPECT_NEAR(lw / ls, 1.0, 0.03) << "border lengths " << lw << " (remesh) / " << ls << " (input)";
  double hausdorff = 0; // input border -> remesh border, sampled
  for (const auto& [a, b] : sb)
  {
    for (int k = 0; k <= 4; ++k)
    {
      hausdorff = std::max(hausdorff, distance_to(a + (k / 4.0) * (b - a), wb));
    }
  }
  EXPECT_LT(hausdorff, 0.15 * h) << "the remesh's border strays from the input's";
}

double spacing(const TriangleMesh& s, std::size_t n)
{
  return std::sqrt(surface_area(s) / static_cast<double>(n));
}

RemeshResult remesh_with(const TriangleMesh& s, std::size_t n, int threads = 2)
{
  RemeshParams p;
  p.n_samples = n;
  p.threads = threads;
  return remesh(s, p);
}

} // namespace

TEST(Boundary, CVTOfADiscWithAHoleKeepsBothLoops)
{
  const TriangleMesh s = make_annulus(0.3, 1.0, 24, 96);
  CVTParams p;
  p.n_samples = 400;
  p.project_to_surface = true;
  p.threads = 2;
  const CVTResult r = run_cvt(s, p);
  EXPECT_EQ(r.seeds.size(), 400u); // the border seeds come out of N
  EXPECT_GT(r.n_border_seeds, 20u);
  const TopologyReport t = analyse_topology(r.mesh);
  EXPECT_TRUE(t.is_manifold());
  EXPECT_EQ(t.n_boundary_loops, 2u);
  EXPECT_EQ(t.euler_characteristic, 0);
  expect_border_kept(s, r.mesh, spacing(s, 400));
}

TEST(Boundary, WithoutPreserveBoundaryTheBorderVerticesSitInside)
{
  const TriangleMesh s = make_annulus(0.3, 1.0, 24, 96);
  CVTParams p;
  p.n_samples = 400;
  p.project_to_surface = true;
  p.preserve_boundary = false; // the paper's CVT
  const CVTResult r = run_cvt(s, p);
  EXPECT_EQ(r.n_border_seeds, 0u);
  const std::vector<Segment> sb = border_segments(s), wb = border_segments(r.mesh);
  double inside = 0;
  for (const auto& [a, b] : wb)
  {
    inside = std::max(inside, distance_to(a, sb));
  }
  EXPECT_GT(inside, 0.1 * spacing(s, 400));
}

TEST(Boundary, RemeshOfADiscWithAHole)
{
  const TriangleMesh s = make_annulus(0.3, 1.0, 24, 96);
  const RemeshResult r = remesh_with(s, 500);
  EXPECT_TRUE(r.homeomorphic);
  EXPECT_NEAR(static_cast<double>(r.mesh.n_vertices()), 500.0, 10.0);
  expect_border_kept(s, r.mesh, spacing(s, 500));
}

TEST(Boundary, AHoleSmallerThanTheSpacingKeepsItsLoop)
{
  // Spacing about 0.08; the hole's diameter is 0.02.
  const TriangleMesh s = make_annulus(0.01, 1.0, 30, 64);
  const RemeshResult r = remesh_with(s, 500);
  const TopologyReport t = analyse_topology(r.mesh);
  EXPECT_TRUE(r.homeomorphic);
  EXPECT_EQ(t.n_boundary_loops, 2u);
  const std::vector<Segment> sb = border_segments(s);
  for (const auto& [a, b] : border_segments(r.mesh))
  {
    EXPECT_LT(distance_to(a, sb), 1e-9 * bounding_box(s).diagonal());
  }
}

TEST(Boundary, OpenHemisphere)
{
  const TriangleMesh s = make_hemisphere(24, 96);
  const RemeshResult r = remesh_with(s, 600);
  EXPECT_TRUE(r.homeomorphic);
  expect_border_kept(s, r.mesh, spacing(s, 600));
}

TEST(Boundary, CylinderTube)
{
  const TriangleMesh s = make_open_cylinder(0.5, 2.0, 64, 40);
  const RemeshResult r = remesh_with(s, 600);
  EXPECT_TRUE(r.homeomorphic);
  expect_border_kept(s, r.mesh, spacing(s, 600));
}

TEST(Boundary, IdenticalForOneAndTwoThreads)
{
  const TriangleMesh s = make_annulus(0.3, 1.0, 24, 96);
  const RemeshResult a = remesh_with(s, 400, 1), b = remesh_with(s, 400, 2);
  ASSERT_EQ(a.mesh.n_vertices(), b.mesh.n_vertices());
  ASSERT_EQ(a.mesh.n_faces(), b.mesh.n_faces());
  for (std::size_t v = 0; v < a.mesh.n_vertices(); ++v)
  {
    ASSERT_EQ(a.mesh.points[v].x, b.mesh.points[v].x);
    ASSERT_EQ(a.mesh.points[v].y, b.mesh.points[v].y);
    ASSERT_EQ(a.mesh.points[v].z, b.mesh.points[v].z);
  }
  EXPECT_EQ(a.mesh.triangles, b.mesh.triangles);
}
