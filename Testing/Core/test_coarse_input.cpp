// Coarse inputs (DESIGN §19): the linear refinement and kcvt::remesh() far above 16 seeds
// per input triangle, on a 12-triangle cube and a 4-triangle tetrahedron.
#include "kcvt/errors.h"
#include "kcvt/metrics.h"
#include "kcvt/names.h"
#include "kcvt/primitives.h"
#include "kcvt/refine.h"
#include "kcvt/remesh.h"
#include "kcvt/topology.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace kcvt;

namespace
{

TriangleMesh tetrahedron()
{
  TriangleMesh m;
  m.points = { { 1, 1, 1 }, { 1, -1, -1 }, { -1, 1, -1 }, { -1, -1, 1 } };
  m.triangles = { { 0, 1, 2 }, { 0, 3, 1 }, { 0, 2, 3 }, { 1, 3, 2 } };
  return m;
}

double longest_edge(const TriangleMesh& m)
{
  double l = 0;
  for (std::size_t f = 0; f < m.n_faces(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      l = std::max(l, distance(m.corner(f, k), m.corner(f, (k + 1) % 3)));
    }
  }
  return l;
}

//! Homeomorphic to the input and |V - N| <= 5% N; prints the figures.
void expect_remeshed(const TriangleMesh& s, std::size_t n, const char* what)
{
  RemeshParams p;
  p.n_samples = n;
  p.threads = 2;
  const RemeshResult r = remesh(s, p);
  const RemeshMetrics m = evaluate_remesh(r.mesh, s);
  const auto v = static_cast<double>(m.result_topology.n_vertices);
  std::printf("[ measured ] %s at N = %zu: refined to %g vertices, V = %g, homeomorphic %d, "
              "H_mean %.3g, Q_min %.3f\n",
    what,
    n,
    r.report.value(names::RefinedVertices),
    v,
    homeomorphic(m.result_topology, m.reference_topology) ? 1 : 0,
    m.reference_to_result.mean,
    m.q_min);
  EXPECT_EQ(r.report.value(names::RefinedInput, -1), 1.0);
  EXPECT_TRUE(homeomorphic(m.result_topology, m.reference_topology));
  EXPECT_EQ(m.result_topology.n_error_faces, 0u);
  EXPECT_LE(std::fabs(v - static_cast<double>(n)), 0.05 * static_cast<double>(n));
}

} // namespace

TEST(CoarseInput, PredictedSpacingIsThatOfARegularTriangulation)
{
  // A unit square of 2 triangles: N vertices of a regular triangulation have spacing h with
  // N * sqrt(3)/2 h^2 = 1.
  TriangleMesh sq;
  sq.points = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 } };
  sq.triangles = { { 0, 1, 2 }, { 0, 2, 3 } };
  const double h = predicted_spacing(sq, 100);
  EXPECT_NEAR(100 * std::sqrt(3.0) / 2 * h * h, 1.0, 1e-12);
  EXPECT_EQ(predicted_spacing(sq, 0), 0.0);
}

TEST(CoarseInput, SplittingKeepsTheSurfaceAndShortensEveryEdge)
{
  const TriangleMesh cube = make_box(1, 1, 1, 1);
  ASSERT_EQ(cube.n_faces(), 12u);
  const TriangleMesh fine = split_long_edges(cube, 0.1);
  EXPECT_LE(longest_edge(fine), 0.1);
  EXPECT_NEAR(surface_area(fine), 6.0, 1e-12);
  // The input's vertices come first, unchanged; every new one lies on a face of the cube.
  for (std::size_t v = 0; v < cube.n_vertices(); ++v)
  {
    EXPECT_EQ(fine.points[v], cube.points[v]);
  }
  for (const Vec3& p : fine.points)
  {
    const bool on_face = p.x == 0 || p.x == 1 || p.y == 0 || p.y == 1 || p.z == 0 || p.z == 1;
    EXPECT_TRUE(on_face) << p.x << " " << p.y << " " << p.z;
  }
  const TopologyReport t = analyse_topology(fine);
  EXPECT_TRUE(t.is_closed_manifold());
  EXPECT_TRUE(t.consistently_oriented);
  EXPECT_EQ(t.euler_characteristic, 2);
}

TEST(CoarseInput, OnlyInputsWithFewerVerticesThanNAreRefined)
{
  const TriangleMesh sphere = make_icosphere(3); // 642 vertices
  CoarseRefineParams p;
  p.n_samples = 600;
  const CoarseRefinement same = refine_coarse_input(sphere, p);
  EXPECT_FALSE(same.refined);
  EXPECT_EQ(same.mesh.triangles, sphere.triangles);
  p.n_samples = 2000;
  const CoarseRefinement finer = refine_coarse_input(sphere, p);
  EXPECT_TRUE(finer.refined);
  // No triangle is larger than the equilateral one of the spacing: at least 2N of them.
  EXPECT_LE(longest_edge(finer.mesh), finer.max_edge_length);
  EXPECT_GE(finer.mesh.n_faces(), 2 * p.n_samples);
  // The jet fit's own need refines a tetrahedron even for N = 4.
  p.n_samples = 4;
  p.min_vertices = 20;
  const CoarseRefinement tet = refine_coarse_input(tetrahedron(), p);
  EXPECT_TRUE(tet.refined);
  EXPECT_GE(tet.mesh.n_vertices(), 20u);
}

TEST(CoarseInput, A12TriangleCubeRemeshesInto500Vertices)
{
  expect_remeshed(make_box(1, 1, 1, 1), 500, "12-triangle cube");
}

TEST(CoarseInput, ATetrahedronRemeshesInto100Vertices)
{
  expect_remeshed(tetrahedron(), 100, "tetrahedron");
}

TEST(CoarseInput, AShuffledTetrahedronIsOrientedThenRefined)
{
  // tet-shuffled.off: two faces reversed. CGAL's soup-to-mesh conversion refuses a soup whose
  // faces disagree, so the refinement used to be skipped and the jet fit failed on 4
  // vertices; oriented first (DESIGN §18.4), it is refined like the clean one.
  TriangleMesh s = tetrahedron();
  std::swap(s.triangles[1][1], s.triangles[1][2]);
  std::swap(s.triangles[3][1], s.triangles[3][2]);
  ASSERT_FALSE(analyse_topology(s).consistently_oriented);
  expect_remeshed(s, 100, "shuffled tetrahedron");
}

TEST(CoarseInput, TheBaselinesAcceptAnyCountToo)
{
  for (RemeshMethod method : { RemeshMethod::UniformCVT, RemeshMethod::LFSCVT })
  {
    RemeshParams p;
    p.method = method;
    p.n_samples = 500; // 42 per input triangle
    p.threads = 2;
    const TriangleMesh cube = make_box(1, 1, 1, 1);
    const RemeshResult r = remesh(cube, p);
    EXPECT_EQ(r.mesh.n_vertices(), 500u);
    const RemeshMetrics m = evaluate_remesh(r.mesh, cube);
    EXPECT_TRUE(homeomorphic(m.result_topology, m.reference_topology));
  }
}

TEST(CoarseInput, TheSampleCountIsCheckedAgainstItsOwnRange)
{
  RemeshParams p;
  p.n_samples = 3;
  EXPECT_THROW(remesh(make_box(1, 1, 1, 1), p), InvalidInput);
  p.n_samples = 10000001;
  try
  {
    remesh(make_box(1, 1, 1, 1), p);
    ADD_FAILURE() << "no error";
  }
  catch (const InvalidInput& e)
  {
    EXPECT_NE(std::string(e.what()).find("at most 10000000"), std::string::npos) << e.what();
  }
}
