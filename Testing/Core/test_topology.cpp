// Topological invariants on shapes whose answer is known exactly.
#include "kcvt/errors.h"
#include "kcvt/parallel.h"
#include "kcvt/primitives.h"
#include "kcvt/topology.h"
#include "util/edge_key.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <utility>
#include <vector>

using namespace kcvt;

TEST(Topology, SphereIsClosedGenusZero)
{
  const TopologyReport r = analyse_topology(make_icosphere(2));
  EXPECT_TRUE(r.is_closed_manifold());
  EXPECT_EQ(r.euler_characteristic, 2);
  EXPECT_EQ(r.n_components, 1u);
  EXPECT_EQ(r.n_boundary_loops, 0u);
  EXPECT_TRUE(r.consistently_oriented);
  EXPECT_EQ(r.n_error_faces, 0u);
  EXPECT_DOUBLE_EQ(r.genus(), 0.0);
}

TEST(Topology, TorusIsGenusOneAndNotHomeomorphicToSphere)
{
  const TopologyReport t = analyse_topology(make_torus(1, 0.3, 20, 10));
  const TopologyReport s = analyse_topology(make_icosphere(2));
  EXPECT_EQ(t.euler_characteristic, 0);
  EXPECT_DOUBLE_EQ(t.genus(), 1.0);
  EXPECT_TRUE(homeomorphic(t, analyse_topology(make_torus(2, 0.5, 7, 5))));
  EXPECT_TRUE(homeomorphic(t, t));
  EXPECT_FALSE(homeomorphic(t, s));
  EXPECT_FALSE(homeomorphic(s, t));
}

TEST(Topology, BoxIsClosedAndOriented)
{
  const TopologyReport r = analyse_topology(make_box(1, 1, 0.02, 0.05));
  EXPECT_TRUE(r.is_closed_manifold());
  EXPECT_TRUE(r.consistently_oriented);
  EXPECT_EQ(r.euler_characteristic, 2);
  EXPECT_EQ(r.n_degenerate_faces, 0u);
}

TEST(Topology, GridWithHoleHasOneBoundaryLoopAndCylinderTwo)
{
  const TopologyReport g = analyse_topology(make_grid(5));
  EXPECT_EQ(g.n_boundary_loops, 1u);
  EXPECT_EQ(g.n_boundary_edges, 20u);
  EXPECT_EQ(g.euler_characteristic, 1);
  const TopologyReport c = analyse_topology(make_open_cylinder(1, 2, 12, 4));
  EXPECT_EQ(c.n_boundary_loops, 2u);
  EXPECT_EQ(c.euler_characteristic, 0);
  EXPECT_FALSE(homeomorphic(g, c));
  // A sphere with one face removed is a disk.
  TriangleMesh s = make_icosphere(1);
  s.triangles.pop_back();
  EXPECT_TRUE(homeomorphic(analyse_topology(s), g));
}

TEST(Topology, BowTieVertexGivesExactErrorCount)
{
  // Two triangles sharing only vertex 0.
  TriangleMesh m;
  m.points = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { -1, 0, 0 }, { -1, -1, 0 } };
  m.triangles = { { 0, 1, 2 }, { 0, 3, 4 } };
  const TopologyReport r = analyse_topology(m);
  EXPECT_EQ(r.n_nonmanifold_vertices, 1u);
  EXPECT_EQ(r.n_nonmanifold_edges, 0u);
  EXPECT_EQ(r.n_error_faces, 2u);
  EXPECT_FALSE(r.is_manifold());
  EXPECT_EQ(r.n_components, 1u);
}

TEST(Topology, ThreeFaceEdgeGivesExactErrorCount)
{
  // A fin: three triangles on edge (0,1), plus one unrelated triangle away from it.
  TriangleMesh m;
  m.points = { { 0, 0, 0 },
    { 1, 0, 0 },
    { 0.5, 1, 0 },
    { 0.5, -1, 0 },
    { 0.5, 0, 1 },
    { 5, 5, 5 },
    { 6, 5, 5 },
    { 5, 6, 5 } };
  m.triangles = { { 0, 1, 2 }, { 1, 0, 3 }, { 0, 1, 4 }, { 5, 6, 7 } };
  const TopologyReport r = analyse_topology(m);
  EXPECT_EQ(r.n_nonmanifold_edges, 1u);
  EXPECT_EQ(r.n_error_faces, 3u);
  EXPECT_EQ(r.error_face[3], 0);
  EXPECT_EQ(r.n_components, 2u);
}

TEST(Topology, MobiusStripIsNotOrientable)
{
  // A Moebius strip from a 6 x 1 quad strip with a half twist.
  const int n = 6;
  TriangleMesh m;
  for (int i = 0; i < n; ++i)
  {
    const double u = 2 * M_PI * i / n;
    for (int s = -1; s <= 1; s += 2)
    {
      const double w = 0.3 * s;
      m.points.push_back({ (1 + w * std::cos(u / 2)) * std::cos(u),
        (1 + w * std::cos(u / 2)) * std::sin(u),
        w * std::sin(u / 2) });
    }
  }
  for (int i = 0; i < n; ++i)
  {
    const std::uint32_t a = 2 * i, b = 2 * i + 1;
    std::uint32_t c = 2 * ((i + 1) % n), d = c + 1;
    if (i == n - 1)
    {
      std::swap(c, d); // the twist
    }
    m.triangles.push_back({ a, c, d });
    m.triangles.push_back({ a, d, b });
  }
  const TopologyReport r = analyse_topology(m);
  EXPECT_TRUE(r.is_manifold());
  EXPECT_FALSE(r.orientable);
  EXPECT_EQ(r.n_boundary_loops, 1u);
  EXPECT_EQ(r.euler_characteristic, 0);
  // No orientation to agree on: orient_faces leaves it.
  const OrientResult o = orient_faces(m);
  EXPECT_EQ(o.reversed_faces, 0u);
  EXPECT_EQ(o.mesh.triangles, m.triangles);
}

TEST(Topology, FlippedFaceIsOrientableButNotConsistent)
{
  TriangleMesh m = make_icosphere(1);
  std::swap(m.triangles[3][0], m.triangles[3][1]);
  const TopologyReport r = analyse_topology(m);
  EXPECT_TRUE(r.orientable);
  EXPECT_FALSE(r.consistently_oriented);
}

namespace
{
double signed_volume(const TriangleMesh& m)
{
  double v = 0;
  for (std::size_t f = 0; f < m.n_faces(); ++f)
  {
    v += dot(m.corner(f, 0), cross(m.corner(f, 1), m.corner(f, 2))) / 6.0;
  }
  return v;
}

// Reverses the faces for which \p pick(centroid) holds; returns how many.
std::size_t reverse_faces(TriangleMesh& m, const std::function<bool(const Vec3&)>& pick)
{
  std::size_t n = 0;
  for (std::size_t f = 0; f < m.n_faces(); ++f)
  {
    if (pick((m.corner(f, 0) + m.corner(f, 1) + m.corner(f, 2)) / 3.0))
    {
      std::swap(m.triangles[f][1], m.triangles[f][2]);
      ++n;
    }
  }
  return n;
}
} // namespace

TEST(Topology, OrientFacesTurnsAClosedPatchOutward)
{
  // Inward everywhere but on x < -0.3: the faces to reverse are the inward ones, however
  // many they are.
  TriangleMesh m = make_icosphere(2);
  const double volume = signed_volume(m);
  ASSERT_GT(volume, 0);
  reverse_faces(m, [](const Vec3&) { return true; });
  const std::size_t outward = reverse_faces(m, [](const Vec3& c) { return c.x < -0.3; });
  ASSERT_FALSE(analyse_topology(m).consistently_oriented);
  const OrientResult o = orient_faces(m);
  EXPECT_EQ(o.reversed_faces, m.n_faces() - outward);
  EXPECT_EQ(o.patches, 1u);
  EXPECT_TRUE(analyse_topology(o.mesh).consistently_oriented);
  EXPECT_NEAR(signed_volume(o.mesh), volume, 1e-12 * volume);
  EXPECT_EQ(o.mesh.points, m.points);
}

TEST(Topology, OrientFacesKeepsConsistentMeshesAndTurnsTheSmallerPart)
{
  // A consistently oriented mesh comes back identical, even inward.
  TriangleMesh inward = make_torus(1, 0.3, 24, 8);
  reverse_faces(inward, [](const Vec3&) { return true; });
  const OrientResult a = orient_faces(inward);
  EXPECT_EQ(a.reversed_faces, 0u);
  EXPECT_EQ(a.patches, 0u);
  EXPECT_EQ(a.mesh.triangles, inward.triangles);
  // An open grid keeps the orientation of most of its area: the faces of the smaller part
  // are the ones reversed.
  TriangleMesh grid = make_grid(8);
  const std::size_t few = reverse_faces(grid, [](const Vec3& c) { return c.x < 0.3; });
  const OrientResult b = orient_faces(grid);
  EXPECT_EQ(b.reversed_faces, few);
  EXPECT_EQ(b.mesh.triangles, make_grid(8).triangles);
  // A closed component and a mixed one beside it: only the mixed one changes.
  TriangleMesh two = make_icosphere(1);
  const TriangleMesh other = make_icosphere(1, 1.0, { 3, 0, 0 });
  const auto offset = static_cast<std::uint32_t>(two.points.size());
  two.points.insert(two.points.end(), other.points.begin(), other.points.end());
  for (const Triangle& t : other.triangles)
  {
    two.triangles.push_back({ t[0] + offset, t[2] + offset, t[1] + offset }); // inward
  }
  std::swap(two.triangles[0][1], two.triangles[0][2]);
  const OrientResult c = orient_faces(two);
  EXPECT_EQ(c.reversed_faces, 1u);
  EXPECT_EQ(c.patches, 1u);
}

TEST(Topology, DegenerateDuplicateAndNonFinite)
{
  TriangleMesh m = make_icosphere(0);
  m.triangles.push_back(m.triangles[0]); // duplicate
  m.triangles.push_back({ 0, 0, 1 });    // repeated corner
  m.points.push_back({ std::numeric_limits<double>::quiet_NaN(), 0, 0 });
  const TopologyReport r = analyse_topology(m);
  EXPECT_EQ(r.n_duplicate_faces, 1u);
  EXPECT_EQ(r.n_degenerate_faces, 1u);
  EXPECT_EQ(r.n_nonfinite_points, 1u);
  EXPECT_EQ(r.n_unreferenced_vertices, 1u);
  EXPECT_FALSE(input_problems(m).empty());
  EXPECT_THROW(require_valid_input(m, "test"), InvalidInput);
  EXPECT_THROW(require_valid_input(TriangleMesh{}, "empty"), InvalidInput);
  EXPECT_NO_THROW(require_valid_input(make_icosphere(0), "ok"));
}

TEST(Parallel, ChunksCoverRangeOnceForAnyThreadCount)
{
  for (int threads : { 1, 2, 0 })
  {
    std::vector<std::atomic<int>> hit(1000);
    parallel_chunks(1000,
      37,
      threads,
      [&](std::size_t c, std::size_t b, std::size_t e)
      {
        EXPECT_EQ(b, c * 37);
        for (std::size_t i = b; i < e; ++i)
        {
          hit[i]++;
        }
      });
    for (auto& h : hit)
    {
      EXPECT_EQ(h.load(), 1);
    }
  }
  EXPECT_EQ(chunk_count(1000, 37), 28u);
  EXPECT_THROW(parallel_for(
                 10,
                 2,
                 [](std::size_t i)
                 {
                   if (i == 7)
                   {
                     throw InvalidInput("x");
                   }
                 },
                 1),
    InvalidInput);
}

TEST(Topology, VertexFansSeparateABowtie)
{
  // Two triangles sharing only vertex 0: two fans there; a closed fan of four: one.
  TriangleMesh bowtie;
  bowtie.points = {
    Vec3{ 0, 0, 0 }, Vec3{ 1, 0, 0 }, Vec3{ 1, 1, 0 }, Vec3{ -1, 0, 0 }, Vec3{ -1, -1, 0 }
  };
  bowtie.triangles = { Triangle{ 0, 1, 2 }, Triangle{ 0, 3, 4 } };
  const VertexFaces vf = compute_vertex_faces(bowtie);
  const std::vector<std::uint32_t> fan = vertex_fans(bowtie, vf, 0);
  ASSERT_EQ(fan.size(), 2u);
  EXPECT_EQ(fan[0], 0u);
  EXPECT_EQ(fan[1], 1u);
  EXPECT_EQ(analyse_topology(bowtie).n_nonmanifold_vertices, 1u);

  const TriangleMesh sphere = make_icosphere(1);
  const VertexFaces sf = compute_vertex_faces(sphere);
  for (std::size_t v = 0; v < sphere.n_vertices(); ++v)
  {
    const std::vector<std::uint32_t> f = vertex_fans(sphere, sf, v);
    EXPECT_EQ(*std::max_element(f.begin(), f.end()), 0u);
  }
}

// The edge sorts' counting sort (DESIGN §7.4) gives std::sort's order: keys of few and of
// many (> the insertion-sort bound) edges per vertex, with repeats, paired with an index.
TEST(Topology, SortByLowVertexIsStdSortOrder)
{
  std::mt19937 rng(7);
  for (const std::uint32_t n_vertices : { 1u, 5u, 300u })
  {
    std::uniform_int_distribution<std::uint32_t> vertex(0, n_vertices - 1);
    std::vector<std::pair<std::uint64_t, std::uint32_t>> items;
    for (std::uint32_t i = 0; i < 2000; ++i)
    {
      items.push_back({ detail::edge_key(vertex(rng), vertex(rng)), i % 7 });
    }
    auto expected = items;
    std::sort(expected.begin(), expected.end());
    detail::sort_by_low_vertex(
      items,
      n_vertices,
      [](const std::pair<std::uint64_t, std::uint32_t>& x)
      { return detail::edge_key_first(x.first); },
      [](const std::pair<std::uint64_t, std::uint32_t>& a,
        const std::pair<std::uint64_t, std::uint32_t>& b) { return a < b; });
    EXPECT_EQ(items, expected);
  }
}
