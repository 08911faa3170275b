// Welding coincident points (weld.h, DESIGN §18): exact counts on triangle soups, the
// tolerance and its "snap to the first" clusters, dropped faces, determinism.
#include "kcvt/errors.h"
#include "kcvt/primitives.h"
#include "kcvt/topology.h"
#include "kcvt/weld.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace kcvt;

namespace
{
//! Every face with its own three points (an STL file, or an OBJ split along every edge).
TriangleMesh soup(const TriangleMesh& m)
{
  TriangleMesh s;
  for (std::size_t f = 0; f < m.n_faces(); ++f)
  {
    const auto base = static_cast<std::uint32_t>(s.points.size());
    for (int k = 0; k < 3; ++k)
    {
      s.points.push_back(m.corner(f, k));
    }
    s.triangles.push_back({ base, base + 1, base + 2 });
  }
  return s;
}

//! The points on the x axis at these abscissas, and one at x = 10 (diagonal 10).
TriangleMesh points_on_axis(std::initializer_list<double> xs)
{
  TriangleMesh m;
  for (double x : xs)
  {
    m.points.push_back({ x, 0, 0 });
  }
  m.points.push_back({ 10, 0, 0 });
  return m;
}
} // namespace

TEST(Weld, SoupOfASphereGivesTheSphereBack)
{
  const TriangleMesh sphere = make_icosphere(2);
  const TriangleMesh s = soup(sphere);
  ASSERT_EQ(s.n_vertices(), 3 * sphere.n_faces());
  const WeldResult w = weld_points(s);
  EXPECT_EQ(w.mesh.n_vertices(), sphere.n_vertices()); // 162
  EXPECT_EQ(w.mesh.n_faces(), sphere.n_faces());       // 320
  EXPECT_EQ(w.welded_points, s.n_vertices() - sphere.n_vertices());
  EXPECT_EQ(w.dropped_faces, 0u);
  EXPECT_FALSE(w.identity());
  const TopologyReport t = analyse_topology(w.mesh);
  EXPECT_TRUE(t.is_closed_manifold());
  EXPECT_EQ(t.n_components, 1u);
  EXPECT_EQ(t.euler_characteristic, 2);
  EXPECT_TRUE(t.orientable);
  EXPECT_EQ(analyse_topology(s).n_components, s.n_faces()); // before: one piece per face
}

TEST(Weld, MapsPointToTheirLowestIndexRepresentative)
{
  const TriangleMesh s = soup(make_icosphere(1));
  const WeldResult w = weld_points(s);
  ASSERT_EQ(w.point_map.size(), s.n_vertices());
  ASSERT_EQ(w.representative.size(), w.mesh.n_vertices());
  for (std::size_t i = 0; i < s.n_vertices(); ++i)
  {
    const std::uint32_t v = w.point_map[i];
    EXPECT_EQ(w.mesh.points[v], s.points[i]); // exact weld: same coordinates
    EXPECT_LE(w.representative[v], i);
    EXPECT_EQ(w.point_map[w.representative[v]], v);
  }
  for (std::size_t v = 1; v < w.representative.size(); ++v)
  {
    EXPECT_LT(w.representative[v - 1], w.representative[v]); // in input order
  }
  for (std::size_t f = 0; f < w.mesh.n_faces(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_EQ(w.mesh.triangles[f][k], w.point_map[s.triangles[w.face_origin[f]][k]]);
    }
  }
}

TEST(Weld, CleanMeshIsUnchanged)
{
  const TriangleMesh m = make_torus(1.0, 0.3, 16, 8);
  for (double tol : { 0.0, 1e-6 })
  {
    const WeldResult w = weld_points(m, tol);
    EXPECT_TRUE(w.identity());
    EXPECT_EQ(w.mesh.points, m.points);
    EXPECT_EQ(w.mesh.triangles, m.triangles);
    EXPECT_EQ(w.face_origin.size(), m.n_faces());
  }
}

TEST(Weld, ToleranceMergesNearPointsOnly)
{
  // The soup with every copy of a point moved by up to 1e-7 of the diagonal.
  const TriangleMesh sphere = make_icosphere(2);
  TriangleMesh s = soup(sphere);
  const double diag = bounding_box(s).diagonal();
  for (std::size_t i = 0; i < s.n_vertices(); ++i)
  {
    const double d = 1e-7 * diag * std::sin(1.0 + static_cast<double>(i)) / std::sqrt(3.0);
    s.points[i] += Vec3{ d, -d, d };
  }
  EXPECT_EQ(weld_points(s, 0.0).welded_points, 0u);
  const WeldResult w = weld_points(s, 1e-5);
  EXPECT_EQ(w.mesh.n_vertices(), sphere.n_vertices());
  EXPECT_TRUE(analyse_topology(w.mesh).is_closed_manifold());
  // The radius is inclusive: points exactly at t * diagonal merge.
  EXPECT_EQ(weld_points(points_on_axis({ 0, 1 }), 0.1).welded_points, 1u);
  EXPECT_EQ(weld_points(points_on_axis({ 0, 1 }), 0.099).welded_points, 0u);
}

TEST(Weld, SnapsToTheFirstPointInsteadOfChaining)
{
  // Radius 1 (0.1 of the diagonal 10): 0 takes 0.6 but not 1.2, which starts its own
  // cluster and takes 1.8. Single linkage would make one cluster of the four.
  const WeldResult w = weld_points(points_on_axis({ 0, 0.6, 1.2, 1.8 }), 0.1);
  ASSERT_EQ(w.mesh.n_vertices(), 3u);
  EXPECT_EQ(w.point_map[0], w.point_map[1]);
  EXPECT_NE(w.point_map[1], w.point_map[2]);
  EXPECT_EQ(w.point_map[2], w.point_map[3]);
  EXPECT_EQ(w.representative[w.point_map[3]], 2u);
  EXPECT_EQ(w.mesh.points[w.point_map[3]].x, 1.2); // the representative keeps its position
}

TEST(Weld, DropsFacesThatLoseACorner)
{
  TriangleMesh m;
  m.points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 1, 0, 0 }, { 1, 1, 0 } };
  // Face 1 uses both copies of (1,0,0); face 2 repeats an index; face 0 and 3 survive.
  m.triangles = { { 0, 1, 2 }, { 1, 3, 4 }, { 2, 2, 4 }, { 3, 4, 2 } };
  const WeldResult w = weld_points(m);
  EXPECT_EQ(w.welded_points, 1u);
  EXPECT_EQ(w.dropped_faces, 2u);
  ASSERT_EQ(w.mesh.n_faces(), 2u);
  EXPECT_EQ(w.face_origin, (std::vector<std::uint32_t>{ 0, 3 }));
  EXPECT_EQ(w.mesh.triangles[1], (Triangle{ 1, 3, 2 })); // 3 -> 1, 4 -> 3, 2 -> 2
  EXPECT_EQ(analyse_topology(w.mesh).n_components, 1u);
}

TEST(Weld, IsDeterministic)
{
  TriangleMesh s = soup(make_icosphere(2));
  for (std::size_t i = 0; i < s.n_vertices(); i += 3)
  {
    s.points[i] += Vec3{ 1e-9, 0, 0 };
  }
  for (double tol : { 0.0, 1e-6 })
  {
    const WeldResult a = weld_points(s, tol), b = weld_points(s, tol);
    EXPECT_EQ(a.point_map, b.point_map);
    EXPECT_EQ(a.mesh.points, b.mesh.points);
    EXPECT_EQ(a.mesh.triangles, b.mesh.triangles);
  }
}

TEST(Weld, SignedZerosAreEqualAndNaNsNeverMerge)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  TriangleMesh m;
  m.points = { { 0.0, 1, 2 }, { -0.0, 1, 2 }, { nan, 0, 0 }, { nan, 0, 0 } };
  const WeldResult w = weld_points(m);
  EXPECT_EQ(w.welded_points, 1u);
  EXPECT_NE(w.point_map[2], w.point_map[3]);
  EXPECT_EQ(weld_points(m, 0.5).welded_points, 1u);
}

TEST(Weld, LeavesInvalidMeshesToTheStagesAndRejectsBadTolerances)
{
  TriangleMesh m;
  m.points = { { 0, 0, 0 }, { 0, 0, 0 }, { 1, 0, 0 } };
  m.triangles = { { 0, 2, 7 } };
  const WeldResult w = weld_points(m);
  EXPECT_TRUE(w.identity());
  EXPECT_EQ(w.mesh.triangles, m.triangles);
  EXPECT_THROW(weld_points(m, -1.0), InvalidInput);
  EXPECT_THROW(weld_points(m, std::numeric_limits<double>::infinity()), InvalidInput);
}
