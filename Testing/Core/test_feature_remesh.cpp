// Issue 12, item 2 (DESIGN §23): kappa-CVT keeps the input's sharp creases. Every corner of
// a cube is an output vertex and its edges are output edges (the distance from the input's
// creases to the result is rounding); a capped cylinder keeps its two rims as closed lines of
// vertices; a sphere has no crease and gives the same mesh as with the creases off; and with
// FeatureAngle 0 (the paper's behaviour) the creases are rounded off again.
#include "kcvt/errors.h"
#include "kcvt/metrics.h"
#include "kcvt/names.h"
#include "kcvt/primitives.h"
#include "kcvt/remesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

using namespace kcvt;

namespace
{

RemeshResult remesh_at(const TriangleMesh& s, std::size_t n, double feature_angle)
{
  RemeshParams p;
  p.n_samples = n;
  p.threads = 2;
  p.feature_angle_deg = feature_angle;
  return remesh(s, p);
}

RemeshMetrics measure(const TriangleMesh& w, const TriangleMesh& s)
{
  MetricsParams mp;
  mp.threads = 2;
  return evaluate_remesh(w, s, mp);
}

double nearest_vertex(const TriangleMesh& w, const Vec3& p)
{
  double best = std::numeric_limits<double>::max();
  for (const Vec3& q : w.points)
  {
    best = std::min(best, distance(p, q));
  }
  return best;
}

// A closed cylinder of radius 1 and height 1 around z: rings of nu points at the given
// heights, and caps made of concentric rings (so that no cap is a fan of slivers).
TriangleMesh capped_cylinder(int nu, int n_side, int n_cap)
{
  TriangleMesh m;
  std::vector<std::vector<std::uint32_t>> rings; // bottom centre .. side .. top centre
  const auto ring = [&](double r, double z)
  {
    std::vector<std::uint32_t> ids;
    for (int i = 0; i < nu; ++i)
    {
      const double t = 2 * M_PI * i / nu;
      ids.push_back(static_cast<std::uint32_t>(m.points.size()));
      m.points.push_back({ r * std::cos(t), r * std::sin(t), z });
    }
    rings.push_back(ids);
  };
  for (int k = 1; k <= n_cap; ++k)
  {
    ring(double(k) / n_cap, 0.0);
  }
  for (int k = 1; k < n_side; ++k)
  {
    ring(1.0, double(k) / n_side);
  }
  for (int k = n_cap; k >= 1; --k)
  {
    ring(double(k) / n_cap, 1.0);
  }
  const auto quads = [&](const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b)
  {
    for (int i = 0; i < nu; ++i)
    {
      const int j = (i + 1) % nu;
      m.triangles.push_back({ a[i], a[j], b[j] });
      m.triangles.push_back({ a[i], b[j], b[i] });
    }
  };
  for (std::size_t r = 0; r + 1 < rings.size(); ++r)
  {
    quads(rings[r], rings[r + 1]);
  }
  // The centres: fans of the innermost rings (bottom facing -z, top facing +z).
  for (double z : { 0.0, 1.0 })
  {
    const auto c = static_cast<std::uint32_t>(m.points.size());
    m.points.push_back({ 0, 0, z });
    const std::vector<std::uint32_t>& inner = z == 0 ? rings.front() : rings.back();
    for (int i = 0; i < nu; ++i)
    {
      const int j = (i + 1) % nu;
      if (z == 0)
      {
        m.triangles.push_back({ c, inner[j], inner[i] });
      }
      else
      {
        m.triangles.push_back({ c, inner[i], inner[j] });
      }
    }
  }
  return m;
}

} // namespace

TEST(FeatureRemesh, EveryCubeCornerAndEdgeIsOnTheOutput)
{
  const TriangleMesh cube = make_box(1, 1, 1, 0.05);
  const RemeshResult r = remesh_at(cube, 400, 40);
  ASSERT_TRUE(r.homeomorphic);
  EXPECT_GT(r.report.value(names::DualFeatureVertices, 0.0), 8);
  for (double x : { 0.0, 1.0 })
  {
    for (double y : { 0.0, 1.0 })
    {
      for (double z : { 0.0, 1.0 })
      {
        EXPECT_LT(nearest_vertex(r.mesh, { x, y, z }), 1e-12) << x << " " << y << " " << z;
      }
    }
  }
  const RemeshMetrics m = measure(r.mesh, cube);
  EXPECT_EQ(m.n_feature_edges, 12u * 20u); // 20 edges of length 0.05 per cube edge
  // The output's edges run along the 12 lines: the creases are on it, up to rounding.
  EXPECT_LT(m.feature_distance.max, 1e-9);
  EXPECT_GE(r.mesh.n_vertices(), 392u);
  EXPECT_LE(r.mesh.n_vertices(), 408u);
  EXPECT_GE(m.q_min, 0.30);

  // The paper's behaviour: no crease kept, the corners cut off.
  const RemeshResult paper = remesh_at(cube, 400, 0);
  ASSERT_TRUE(paper.homeomorphic);
  EXPECT_EQ(paper.report.value(names::DualFeatureVertices, 0.0), 0.0);
  EXPECT_GT(measure(paper.mesh, cube).feature_distance.max, 100 * m.feature_distance.max + 1e-3);
}

TEST(FeatureRemesh, ACappedCylinderKeepsItsRims)
{
  const TriangleMesh cyl = capped_cylinder(96, 12, 8);
  const RemeshResult r = remesh_at(cyl, 500, 40);
  ASSERT_TRUE(r.homeomorphic);
  // Vertices on each rim (radius 1 at z = 0 and z = 1, to rounding).
  std::size_t on_rim[2] = { 0, 0 };
  for (const Vec3& p : r.mesh.points)
  {
    const double rho = std::hypot(p.x, p.y);
    for (int k = 0; k < 2; ++k)
    {
      if (std::abs(p.z - k) < 1e-9 && std::abs(rho - 1) < 1e-3)
      {
        ++on_rim[k];
      }
    }
  }
  // The spacing is about sqrt(area / N) = 0.16: 2 pi / 0.16 = 40 per rim.
  EXPECT_GE(on_rim[0], 20u);
  EXPECT_GE(on_rim[1], 20u);
  const RemeshMetrics m = measure(r.mesh, cyl);
  const RemeshMetrics off = measure(remesh_at(cyl, 500, 0).mesh, cyl);
  // Chords of the rims (sagitta c^2 / 8 for chords c < 0.4), against rounded-off rims.
  EXPECT_LT(m.feature_distance.max, 0.02 / m.reference_diagonal + 1e-12);
  EXPECT_LT(m.feature_distance.mean, 0.25 * off.feature_distance.mean);
  EXPECT_GE(m.q_min, 0.30);
}

TEST(FeatureRemesh, ASphereHasNoCreaseAndGivesTheSameMesh)
{
  const TriangleMesh sphere = make_icosphere(4);
  const RemeshResult on = remesh_at(sphere, 300, 40), off = remesh_at(sphere, 300, 0);
  ASSERT_TRUE(on.homeomorphic);
  EXPECT_EQ(on.report.value(names::DualFeatureVertices, -1.0), 0.0);
  ASSERT_EQ(on.mesh.n_vertices(), off.mesh.n_vertices());
  for (std::size_t v = 0; v < on.mesh.n_vertices(); ++v)
  {
    EXPECT_EQ(on.mesh.points[v], off.mesh.points[v]);
  }
  EXPECT_EQ(on.mesh.triangles, off.mesh.triangles);
}

TEST(FeatureRemesh, PaperModeTurnsTheCreasesOff)
{
  RemeshParams p;
  set_paper_mode(p);
  EXPECT_EQ(p.feature_angle_deg, 0.0);
  p.feature_angle_deg = 200;
  p.n_samples = 100;
  EXPECT_THROW(remesh(make_box(1, 1, 1, 0.25), p), InvalidInput);
}

TEST(FeatureRemesh, GivenPolylinesAreKeptWithoutDetection)
{
  // FeatureAngle 0 (nothing detected) and one cube edge given as a polyline of its two ends:
  // the edge is followed along the input's edges, its ends are corners of the output, and
  // the corners not given are cut off as without creases.
  const TriangleMesh cube = make_box(1, 1, 1, 0.05);
  RemeshParams p;
  p.n_samples = 400;
  p.threads = 2;
  p.feature_angle_deg = 0;
  p.feature_polylines = { { { 0, 0, 0 }, { 1, 0, 0 } } };
  const RemeshResult r = remesh(cube, p);
  ASSERT_TRUE(r.homeomorphic);
  EXPECT_LT(nearest_vertex(r.mesh, { 0, 0, 0 }), 1e-12);
  EXPECT_LT(nearest_vertex(r.mesh, { 1, 0, 0 }), 1e-12);
  EXPECT_GT(nearest_vertex(r.mesh, { 1, 1, 1 }), 1e-3);
  std::size_t on_edge = 0;
  for (const Vec3& q : r.mesh.points)
  {
    on_edge += std::abs(q.y) < 1e-12 && std::abs(q.z) < 1e-12 ? 1 : 0;
  }
  EXPECT_GE(on_edge, 6u); // spacing about 0.12 along a unit edge
  EXPECT_EQ(r.report.value(names::DualFeatureVertices, 0.0), static_cast<double>(on_edge));
}

TEST(FeatureRemesh, AGivenPointOffTheSurfaceIsRefused)
{
  RemeshParams p;
  p.n_samples = 100;
  p.feature_polylines = { { { 0, 0, 0 }, { 0.5, 0.5, 2.0 } } };
  try
  {
    remesh(make_box(1, 1, 1, 0.25), p);
    FAIL() << "no error";
  }
  catch (const InvalidInput& e)
  {
    EXPECT_NE(std::string(e.what()).find("feature line 0, point 1"), std::string::npos) << e.what();
  }
}
