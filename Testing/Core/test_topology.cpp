// Topological invariants on shapes whose answer is known exactly.
#include "kcvt/errors.h"
#include "kcvt/parallel.h"
#include "kcvt/primitives.h"
#include "kcvt/topology.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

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
}

TEST(Topology, FlippedFaceIsOrientableButNotConsistent)
{
  TriangleMesh m = make_icosphere(1);
  std::swap(m.triangles[3][0], m.triangles[3][1]);
  const TopologyReport r = analyse_topology(m);
  EXPECT_TRUE(r.orientable);
  EXPECT_FALSE(r.consistently_oriented);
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
