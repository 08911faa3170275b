// JUNCTIONS table and boundary arcs (DESIGN §4.6) on hand-labelled spheres, a cylinder and a
// grid, where the junctions, their cyclic order and the arcs are known exactly.
#include "kcvt/errors.h"
#include "kcvt/junctions.h"
#include "kcvt/primitives.h"
#include "kcvt/topology.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>

using namespace kcvt;

namespace
{

const double kPi = 3.14159265358979323846;

// Latitude-longitude sphere with one vertex at each pole; face_column[f] = longitude column
// and face_row[f] = latitude row (0 = north fan, nlat-1 = south fan).
struct UVSphere
{
  TriangleMesh mesh;
  std::vector<int> column, row;
  std::uint32_t north = 0, south = 0;
};

UVSphere make_uv_sphere(int nlat, int nlon)
{
  UVSphere s;
  TriangleMesh& m = s.mesh;
  m.points.push_back({ 0, 0, 1 });
  for (int i = 1; i < nlat; ++i)
  {
    const double th = kPi * i / nlat;
    for (int j = 0; j < nlon; ++j)
    {
      const double ph = 2 * kPi * j / nlon;
      m.points.push_back(
        { std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th) });
    }
  }
  m.points.push_back({ 0, 0, -1 });
  s.south = std::uint32_t(m.points.size() - 1);
  auto ring = [&](int i, int j) { return std::uint32_t(1 + (i - 1) * nlon + (j % nlon)); };
  for (int j = 0; j < nlon; ++j)
  {
    m.triangles.push_back({ s.north, ring(1, j), ring(1, j + 1) });
    s.column.push_back(j);
    s.row.push_back(0);
    for (int i = 1; i + 1 < nlat; ++i)
    {
      m.triangles.push_back({ ring(i, j), ring(i + 1, j), ring(i + 1, j + 1) });
      m.triangles.push_back({ ring(i, j), ring(i + 1, j + 1), ring(i, j + 1) });
      s.column.insert(s.column.end(), { j, j });
      s.row.insert(s.row.end(), { i, i });
    }
    m.triangles.push_back({ s.south, ring(nlat - 1, j + 1), ring(nlat - 1, j) });
    s.column.push_back(j);
    s.row.push_back(nlat - 1);
  }
  return s;
}

// Rotation of a cyclic sequence that starts with its smallest element.
std::vector<std::int32_t> canonical(std::vector<std::int32_t> c)
{
  std::rotate(c.begin(), std::min_element(c.begin(), c.end()), c.end());
  return c;
}

// Invariants of any boundary set: every region-boundary edge is in exactly one arc, once;
// halfedges belong to region_a and face region_b; polylines follow the halfedges in their
// corner order (consistently oriented input); open arcs end at their junctions.
void expect_consistent(const TriangleMesh& mesh,
  const std::vector<std::uint32_t>& labels,
  const SegmentBoundaries& b)
{
  const FaceAdjacency adj = compute_face_adjacency(mesh);
  auto label = [&](std::uint32_t f) { return f == kNone ? kOutside : std::int32_t(labels[f]); };
  std::set<std::uint32_t> expected, seen;
  for (std::uint32_t h = 0; h < 3 * mesh.n_faces(); ++h)
  {
    const std::int32_t la = label(h / 3), lb = label(adj.adjacent[h]);
    if (la != lb && (lb == kOutside || la < lb))
    {
      expected.insert(h);
    }
  }
  std::map<std::pair<int, int>, std::set<std::uint32_t>> components;
  for (const Arc& a : b.arcs)
  {
    EXPECT_GE(a.region_a, 0);
    EXPECT_TRUE(a.region_b == kOutside || a.region_b > a.region_a);
    EXPECT_TRUE((components[{ a.region_a, a.region_b }].insert(a.component).second));
    ASSERT_EQ(a.polyline.size(), a.halfedges.size() + (a.closed ? 0 : 1));
    for (std::size_t i = 0; i < a.halfedges.size(); ++i)
    {
      const std::uint32_t h = a.halfedges[i];
      EXPECT_TRUE(seen.insert(h).second) << "halfedge in two arcs";
      EXPECT_EQ(label(h / 3), a.region_a);
      EXPECT_EQ(label(adj.adjacent[h]), a.region_b);
      const Triangle& t = mesh.triangles[h / 3];
      EXPECT_EQ(t[h % 3], a.polyline[i]);
      EXPECT_EQ(t[(h % 3 + 1) % 3], a.polyline[(i + 1) % a.polyline.size()]);
    }
    if (a.closed)
    {
      EXPECT_EQ(a.junction_begin, kNone);
      EXPECT_EQ(a.junction_end, kNone);
    }
    else
    {
      ASSERT_LT(a.junction_begin, b.junctions.size());
      ASSERT_LT(a.junction_end, b.junctions.size());
      EXPECT_EQ(b.junctions[a.junction_begin].vertex, a.polyline.front());
      EXPECT_EQ(b.junctions[a.junction_end].vertex, a.polyline.back());
      // Interior polyline vertices are not junctions.
      for (std::size_t i = 1; i + 1 < a.polyline.size(); ++i)
      {
        for (const Junction& j : b.junctions)
        {
          EXPECT_NE(j.vertex, a.polyline[i]);
        }
      }
    }
  }
  EXPECT_EQ(seen, expected);
}

std::vector<std::uint32_t> lunes(const UVSphere& s, int nlon, int n)
{
  std::vector<std::uint32_t> l(s.mesh.n_faces());
  for (std::size_t f = 0; f < l.size(); ++f)
  {
    l[f] = std::uint32_t(s.column[f] * n / nlon);
  }
  return l;
}

} // namespace

TEST(Junctions, ThreeLunesMeetAtThePoles)
{
  const int nlat = 8, nlon = 24;
  const UVSphere s = make_uv_sphere(nlat, nlon);
  ASSERT_TRUE(analyse_topology(s.mesh).consistently_oriented);
  const std::vector<std::uint32_t> labels = lunes(s, nlon, 3);
  const SegmentBoundaries b =
    compute_segment_boundaries(s.mesh, compute_face_adjacency(s.mesh), labels);
  ASSERT_EQ(b.junctions.size(), 2u);
  EXPECT_EQ(b.n_clusters, 2u);
  // Sorted by vertex: north (0) first, then south.
  EXPECT_EQ(b.junctions[0].vertex, s.north);
  EXPECT_EQ(b.junctions[1].vertex, s.south);
  EXPECT_FALSE(b.junctions[0].on_border);
  // Counter-clockwise seen from outside: increasing longitude at the north pole,
  // decreasing at the south pole.
  EXPECT_EQ(canonical(b.junctions[0].labels), (std::vector<std::int32_t>{ 0, 1, 2 }));
  EXPECT_EQ(canonical(b.junctions[1].labels), (std::vector<std::int32_t>{ 0, 2, 1 }));
  ASSERT_EQ(b.arcs.size(), 3u);
  for (const Arc& a : b.arcs)
  {
    EXPECT_FALSE(a.closed);
    EXPECT_EQ(a.polyline.size(), std::size_t(nlat + 1)); // one meridian, pole to pole
    EXPECT_EQ(a.component, 0u);
    // region_a on the left: the 0|1 and 1|2 meridians run south to north, 0|2 north to south.
    const bool northward = a.region_b == a.region_a + 1;
    EXPECT_EQ(a.polyline.front(), northward ? s.south : s.north);
    EXPECT_EQ(a.polyline.back(), northward ? s.north : s.south);
  }
  expect_consistent(s.mesh, labels, b);
}

TEST(Junctions, FourLunesGiveTwoFourWayJunctions)
{
  const int nlat = 6, nlon = 16;
  const UVSphere s = make_uv_sphere(nlat, nlon);
  const std::vector<std::uint32_t> labels = lunes(s, nlon, 4);
  const SegmentBoundaries b =
    compute_segment_boundaries(s.mesh, compute_face_adjacency(s.mesh), labels);
  ASSERT_EQ(b.junctions.size(), 2u);
  EXPECT_EQ(canonical(b.junctions[0].labels), (std::vector<std::int32_t>{ 0, 1, 2, 3 }));
  EXPECT_EQ(canonical(b.junctions[1].labels), (std::vector<std::int32_t>{ 0, 3, 2, 1 }));
  EXPECT_EQ(b.arcs.size(), 4u);
  expect_consistent(s.mesh, labels, b);
}

TEST(Junctions, HemispheresShareOneClosedArc)
{
  const int nlat = 8, nlon = 20;
  const UVSphere s = make_uv_sphere(nlat, nlon);
  std::vector<std::uint32_t> labels(s.mesh.n_faces());
  for (std::size_t f = 0; f < labels.size(); ++f)
  {
    labels[f] = s.row[f] < nlat / 2 ? 0u : 1u;
  }
  const SegmentBoundaries b =
    compute_segment_boundaries(s.mesh, compute_face_adjacency(s.mesh), labels);
  EXPECT_TRUE(b.junctions.empty());
  ASSERT_EQ(b.arcs.size(), 1u);
  EXPECT_TRUE(b.arcs[0].closed);
  EXPECT_EQ(b.arcs[0].polyline.size(), std::size_t(nlon));
  for (std::uint32_t v : b.arcs[0].polyline)
  {
    EXPECT_NEAR(s.mesh.points[v].z, 0.0, 1e-12); // the equator
  }
  expect_consistent(s.mesh, labels, b);
}

TEST(Junctions, OffsetLunesGiveFourThreeWayJunctionsOnTheEquator)
{
  const int nlat = 8, nlon = 16;
  const UVSphere s = make_uv_sphere(nlat, nlon);
  // North: 0 for longitude in [0, pi), 1 in [pi, 2 pi). South: 2 in [pi/2, 3pi/2), else 3.
  std::vector<std::uint32_t> labels(s.mesh.n_faces());
  for (std::size_t f = 0; f < labels.size(); ++f)
  {
    const int q = s.column[f] * 4 / nlon; // quarter 0..3
    labels[f] = s.row[f] < nlat / 2 ? (q < 2 ? 0u : 1u) : ((q == 1 || q == 2) ? 2u : 3u);
  }
  const SegmentBoundaries b =
    compute_segment_boundaries(s.mesh, compute_face_adjacency(s.mesh), labels);
  ASSERT_EQ(b.junctions.size(), 4u);
  std::map<int, std::vector<std::int32_t>> by_quarter;
  for (const Junction& j : b.junctions)
  {
    EXPECT_NEAR(j.position.z, 0.0, 1e-12);
    EXPECT_EQ(j.labels.size(), 3u);
    const double ph = std::atan2(j.position.y, j.position.x);
    const int q = int(std::lround((ph < 0 ? ph + 2 * kPi : ph) / (kPi / 2))) % 4;
    by_quarter[q] = canonical(j.labels);
  }
  // At longitude 0, counter-clockwise seen from outside: east-north (0), west-north (1),
  // south (3).
  EXPECT_EQ(by_quarter[0], (std::vector<std::int32_t>{ 0, 1, 3 }));
  EXPECT_EQ(by_quarter[1], (std::vector<std::int32_t>{ 0, 3, 2 }));
  EXPECT_EQ(by_quarter[2], (std::vector<std::int32_t>{ 0, 2, 1 }));
  EXPECT_EQ(by_quarter[3], (std::vector<std::int32_t>{ 1, 2, 3 }));
  // V - E + F = 4 - 6 + 4 = 2: two meridian arcs through the poles, four equator arcs.
  EXPECT_EQ(b.arcs.size(), 6u);
  expect_consistent(s.mesh, labels, b);
}

TEST(Junctions, BorderArcsAndBorderJunctions)
{
  // Open cylinder split into two halves: a|b meridians end on the two border loops.
  const int nu = 16, nh = 5;
  const TriangleMesh cyl = make_open_cylinder(1.0, 1.0, nu, nh);
  const FaceAdjacency adj = compute_face_adjacency(cyl);
  std::vector<std::uint32_t> labels(cyl.n_faces());
  for (std::size_t f = 0; f < labels.size(); ++f)
  {
    const Vec3 c = (cyl.corner(f, 0) + cyl.corner(f, 1) + cyl.corner(f, 2)) / 3.0;
    labels[f] = c.y >= 0 ? 0u : 1u;
  }
  const SegmentBoundaries b = compute_segment_boundaries(cyl, adj, labels);
  ASSERT_EQ(b.junctions.size(), 4u);
  for (const Junction& j : b.junctions)
  {
    EXPECT_TRUE(j.on_border);
    ASSERT_EQ(j.labels.size(), 3u);
    EXPECT_EQ(j.labels[0], kOutside);
  }
  std::size_t border = 0, inner = 0;
  for (const Arc& a : b.arcs)
  {
    EXPECT_FALSE(a.closed);
    (a.region_b == kOutside ? border : inner)++;
    if (a.region_b != kOutside)
    {
      EXPECT_EQ(a.polyline.size(), std::size_t(nh + 1));
    }
  }
  EXPECT_EQ(inner, 2u);
  EXPECT_EQ(border, 4u);
  expect_consistent(cyl, labels, b);

  // One region on a square: its border is one closed arc with the outside.
  const int n = 6;
  const TriangleMesh grid = make_grid(n);
  const std::vector<std::uint32_t> one(grid.n_faces(), 0);
  const SegmentBoundaries g = compute_segment_boundaries(grid, compute_face_adjacency(grid), one);
  EXPECT_TRUE(g.junctions.empty());
  ASSERT_EQ(g.arcs.size(), 1u);
  EXPECT_TRUE(g.arcs[0].closed);
  EXPECT_EQ(g.arcs[0].region_b, kOutside);
  EXPECT_EQ(g.arcs[0].polyline.size(), std::size_t(4 * n));
  expect_consistent(grid, one, g);
}

TEST(Junctions, JunctionsOnOneEdgeFormOneCluster)
{
  // Region 2 is a single quad touching the 0|1 boundary along one edge: its two corners on
  // that boundary are junctions with the same label set, so they form one cluster.
  const int n = 6;
  const TriangleMesh grid = make_grid(n, 1.0);
  std::vector<std::uint32_t> labels(grid.n_faces());
  for (std::size_t f = 0; f < labels.size(); ++f)
  {
    const Vec3 c = (grid.corner(f, 0) + grid.corner(f, 1) + grid.corner(f, 2)) / 3.0;
    const int i = int(c.x * n), j = int(c.y * n);
    labels[f] = (i == 2 && j == 2) ? 2u : (j < 3 ? 0u : 1u);
  }
  const SegmentBoundaries b =
    compute_segment_boundaries(grid, compute_face_adjacency(grid), labels);
  std::size_t interior = 0;
  std::set<std::uint32_t> clusters;
  for (const Junction& j : b.junctions)
  {
    if (!j.on_border)
    {
      ++interior;
      clusters.insert(j.cluster);
    }
  }
  EXPECT_EQ(interior, 2u);
  EXPECT_EQ(clusters.size(), 1u);
  EXPECT_EQ(b.n_clusters, b.junctions.size() - 1);
  expect_consistent(grid, labels, b);
}

TEST(Junctions, RejectsMismatchedLabels)
{
  const TriangleMesh s = make_icosphere(1);
  const FaceAdjacency adj = compute_face_adjacency(s);
  EXPECT_THROW(compute_segment_boundaries(s, adj, std::vector<std::uint32_t>(3, 0)), InvalidInput);
  EXPECT_THROW(
    compute_segment_boundaries(s, adj, std::vector<std::uint32_t>(s.n_faces(), 0x80000000u)),
    InvalidInput);
}
