// Mesh basics: generated shapes, adjacency, OFF round trip.
#include "kcvt/errors.h"
#include "kcvt/mesh.h"
#include "kcvt/mesh_io.h"
#include "kcvt/primitives.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

using namespace kcvt;

TEST(Mesh, IcosphereCountsAndArea)
{
  const TriangleMesh m = make_icosphere(3, 2.0);
  EXPECT_EQ(m.n_faces(), 20u * 64u);
  EXPECT_EQ(m.n_vertices(), 642u); // 10*4^3 + 2
  const double exact = 4 * M_PI * 4.0;
  EXPECT_NEAR(surface_area(m), exact, 0.02 * exact);
  EXPECT_LT(surface_area(m), exact); // inscribed
  EXPECT_NEAR(bounding_box(m).diagonal(), 2.0 * std::sqrt(3.0) * 2.0, 1e-9);
}

TEST(Mesh, FaceAdjacencyIsSymmetricOnClosedMesh)
{
  const TriangleMesh m = make_torus(1.0, 0.3, 24, 12);
  const FaceAdjacency adj = compute_face_adjacency(m);
  for (std::size_t f = 0; f < m.n_faces(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      const std::uint32_t g = adj.across(f, k);
      ASSERT_NE(g, kNone);
      int back = 0;
      for (int j = 0; j < 3; ++j)
      {
        back += adj.across(g, j) == f ? 1 : 0;
      }
      EXPECT_EQ(back, 1);
    }
  }
}

TEST(Mesh, GridBorderHasNoNeighbour)
{
  const TriangleMesh m = make_grid(4);
  const FaceAdjacency adj = compute_face_adjacency(m);
  std::size_t border = 0;
  for (std::uint32_t a : adj.adjacent)
  {
    border += a == kNone ? 1 : 0;
  }
  EXPECT_EQ(border, 16u); // 4 sides x 4 edges
}

TEST(Mesh, VertexNormalsPointOutwardOnSphere)
{
  const TriangleMesh m = make_icosphere(2);
  const auto n = vertex_normals(m);
  for (std::size_t v = 0; v < m.n_vertices(); ++v)
  {
    EXPECT_GT(dot(n[v], normalized(m.points[v])), 0.99);
  }
}

TEST(Mesh, VertexNeighborsOfGridCorner)
{
  const TriangleMesh m = make_grid(2);
  const VertexNeighbors vn = compute_vertex_neighbors(m);
  // Vertex 0 at the corner touches one triangle (0,1,4) ... and (0,4,3): neighbours 1,3,4.
  EXPECT_EQ(vn.offsets[1] - vn.offsets[0], 3u);
  // The centre vertex (4) has 6 neighbours on this diagonal split.
  EXPECT_EQ(vn.offsets[5] - vn.offsets[4], 6u);
}

TEST(MeshIO, OffRoundTrip)
{
  const TriangleMesh m = make_torus(2.0, 0.5, 10, 6);
  const std::string path = ::testing::TempDir() + "kcvt_roundtrip.off";
  write_off(m, path);
  const TriangleMesh r = read_off(path);
  ASSERT_EQ(r.n_vertices(), m.n_vertices());
  ASSERT_EQ(r.n_faces(), m.n_faces());
  for (std::size_t i = 0; i < m.n_vertices(); ++i)
  {
    EXPECT_EQ(r.points[i], m.points[i]);
  }
  EXPECT_EQ(r.triangles, m.triangles);
  std::remove(path.c_str());
}

TEST(MeshIO, OffQuadsAreTriangulated)
{
  const std::string path = ::testing::TempDir() + "kcvt_quad.off";
  {
    std::ofstream f(path);
    f << "OFF\n# a comment\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n";
  }
  std::size_t split = 0;
  const TriangleMesh r = read_off(path, &split);
  EXPECT_EQ(r.n_faces(), 2u);
  EXPECT_EQ(split, 1u);
  std::remove(path.c_str());
}

TEST(MeshIO, BadFilesThrowIOErrorNamingTheFile)
{
  EXPECT_THROW(read_off("/nonexistent/file.off"), IOError);
  const std::string path = ::testing::TempDir() + "kcvt_bad.off";
  {
    std::ofstream f(path);
    f << "OFF\n3 1 0\n0 0 0\n1 0 0\n"; // truncated
  }
  try
  {
    read_off(path);
    FAIL() << "no exception";
  }
  catch (const IOError& e)
  {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos);
  }
  {
    std::ofstream f(path);
    f << "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"; // index out of range
  }
  EXPECT_THROW(read_off(path), IOError);
  std::remove(path.c_str());
}
