// kcvt::repair_mesh (DESIGN §19) on meshes broken in known ways: exact counts, and the
// pipeline's refusal of a non-manifold input without RepairInput.
#include "kcvt/errors.h"
#include "kcvt/metrics.h"
#include "kcvt/names.h"
#include "kcvt/primitives.h"
#include "kcvt/remesh.h"
#include "kcvt/repair.h"
#include "kcvt/topology.h"

#include <gtest/gtest.h>

#include <string>

using namespace kcvt;

namespace
{

//! Appends a tetrahedron (outward) with corners a, b and two new points c, d.
void add_tetrahedron(TriangleMesh& m, std::uint32_t a, std::uint32_t b, Vec3 c, Vec3 d)
{
  const auto ic = static_cast<std::uint32_t>(m.points.size());
  m.points.push_back(c);
  m.points.push_back(d);
  const std::uint32_t id = ic + 1;
  std::vector<Triangle> t = { { a, b, ic }, { a, id, b }, { a, ic, id }, { b, id, ic } };
  // Outward: flip all when the signed volume is negative.
  double vol = 0;
  for (const Triangle& f : t)
  {
    vol += dot(m.points[f[0]], cross(m.points[f[1]], m.points[f[2]]));
  }
  for (Triangle f : t)
  {
    if (vol < 0)
    {
      std::swap(f[1], f[2]);
    }
    m.triangles.push_back(f);
  }
}

//! Two tetrahedra sharing the edge (0, 1): one non-manifold edge.
TriangleMesh two_tetrahedra_on_an_edge()
{
  TriangleMesh m;
  m.points = { { 0, 0, 0 }, { 1, 0, 0 } };
  add_tetrahedron(m, 0, 1, { 0.5, 1, 0 }, { 0.5, 0.5, 1 });
  add_tetrahedron(m, 0, 1, { 0.5, -1, 0 }, { 0.5, -0.5, -1 });
  return m;
}

//! Two unit cubes touching at one corner: one non-manifold vertex.
TriangleMesh two_cubes_on_a_corner()
{
  TriangleMesh a = make_box(1, 1, 1, 1);
  TriangleMesh b = a;
  const auto offset = static_cast<std::uint32_t>(a.n_vertices());
  std::uint32_t corner_in_b = kNone;
  for (std::size_t v = 0; v < b.n_vertices(); ++v)
  {
    b.points[v] = b.points[v] + Vec3{ 1, 1, 1 };
    if (b.points[v] == Vec3{ 1, 1, 1 })
    {
      corner_in_b = static_cast<std::uint32_t>(v);
    }
  }
  std::uint32_t corner_in_a = kNone;
  for (std::size_t v = 0; v < a.n_vertices(); ++v)
  {
    if (a.points[v] == Vec3{ 1, 1, 1 })
    {
      corner_in_a = static_cast<std::uint32_t>(v);
    }
  }
  TriangleMesh m = a;
  m.points.insert(m.points.end(), b.points.begin(), b.points.end());
  for (Triangle t : b.triangles)
  {
    for (std::uint32_t& v : t)
    {
      v = v == corner_in_b ? corner_in_a : v + offset; // share the corner
    }
    m.triangles.push_back(t);
  }
  return m;
}

} // namespace

TEST(Repair, TwoTetrahedraOnAnEdgeAreCutApart)
{
  const TriangleMesh m = two_tetrahedra_on_an_edge();
  ASSERT_EQ(analyse_topology(m).n_nonmanifold_edges, 1u);
  const RepairResult r = repair_mesh(m);
  EXPECT_EQ(r.counts.nonmanifold_edges, 1u);
  EXPECT_EQ(r.counts.duplicated_vertices, 2u); // the edge's two ends, once each
  EXPECT_EQ(r.counts.degenerate_faces, 0u);
  EXPECT_EQ(r.counts.stitched_edges, 0u);
  EXPECT_EQ(r.counts.reoriented_components, 0u);
  const TopologyReport t = analyse_topology(r.mesh);
  EXPECT_TRUE(t.is_closed_manifold());
  EXPECT_EQ(t.n_components, 2u);
  EXPECT_EQ(t.euler_characteristic, 4);
  EXPECT_EQ(r.mesh.n_vertices(), 8u);
  EXPECT_EQ(r.mesh.n_faces(), 8u);
}

TEST(Repair, APinchedCornerIsSplit)
{
  const TriangleMesh m = two_cubes_on_a_corner();
  ASSERT_EQ(analyse_topology(m).n_nonmanifold_vertices, 1u);
  const RepairResult r = repair_mesh(m);
  EXPECT_EQ(r.counts.nonmanifold_edges, 0u);
  EXPECT_EQ(r.counts.nonmanifold_vertices, 1u);
  EXPECT_EQ(r.counts.duplicated_vertices, 1u);
  const TopologyReport t = analyse_topology(r.mesh);
  EXPECT_TRUE(t.is_closed_manifold());
  EXPECT_EQ(t.n_components, 2u);
  EXPECT_EQ(r.mesh.n_vertices(), 16u);
}

TEST(Repair, DegenerateFlippedAndUnstitchedFacesAreFixed)
{
  TriangleMesh m = make_box(1, 1, 1, 1);
  const std::size_t nf = m.n_faces();
  // The last face flipped, one face with a repeated corner, and the first face on its own
  // copies of its corners (a seam: three coincident border edges).
  std::swap(m.triangles[nf - 1][1], m.triangles[nf - 1][2]);
  const Triangle first = m.triangles[0];
  for (int k = 0; k < 3; ++k)
  {
    m.points.push_back(m.points[first[k]]);
    m.triangles[0][k] = static_cast<std::uint32_t>(m.points.size() - 1);
  }
  m.triangles.push_back({ 1, 1, 2 });
  const RepairResult r = repair_mesh(m);
  EXPECT_EQ(r.counts.degenerate_faces, 1u);
  EXPECT_EQ(r.counts.reversed_faces, 1u);
  EXPECT_EQ(r.counts.stitched_edges, 3u);
  EXPECT_EQ(r.counts.nonmanifold_edges, 0u);
  EXPECT_EQ(r.counts.nonmanifold_vertices, 0u);
  EXPECT_EQ(r.counts.reoriented_components, 0u);
  const TopologyReport t = analyse_topology(r.mesh);
  EXPECT_TRUE(t.is_closed_manifold());
  EXPECT_TRUE(t.consistently_oriented);
  EXPECT_EQ(r.mesh.n_vertices(), 8u);
  EXPECT_EQ(r.mesh.n_faces(), 12u);
  EXPECT_NEAR(surface_area(r.mesh), 6.0, 1e-12);
}

TEST(Repair, AnInsideOutCubeIsTurnedOutward)
{
  TriangleMesh m = make_box(1, 1, 1, 1);
  for (Triangle& t : m.triangles)
  {
    std::swap(t[1], t[2]);
  }
  const RepairResult r = repair_mesh(m);
  EXPECT_EQ(r.counts.reoriented_components, 1u);
  EXPECT_EQ(r.counts.reversed_faces, 0u);
  double vol = 0;
  for (std::size_t f = 0; f < r.mesh.n_faces(); ++f)
  {
    vol += dot(r.mesh.corner(f, 0), cross(r.mesh.corner(f, 1), r.mesh.corner(f, 2))) / 6;
  }
  EXPECT_NEAR(vol, 1.0, 1e-12);
}

TEST(Repair, ACleanMeshIsLeftAsItIs)
{
  const TriangleMesh m = make_icosphere(2);
  const RepairResult r = repair_mesh(m);
  EXPECT_EQ(r.counts.degenerate_faces + r.counts.nonmanifold_edges + r.counts.nonmanifold_vertices +
      r.counts.duplicated_vertices + r.counts.stitched_edges + r.counts.reversed_faces +
      r.counts.reoriented_components,
    0u);
  EXPECT_EQ(r.mesh.n_vertices(), m.n_vertices());
  EXPECT_EQ(r.mesh.n_faces(), m.n_faces());
}

TEST(Repair, TheRemeshRefusesANonManifoldInputWithItsCountsAndTheHint)
{
  RemeshParams p;
  p.n_samples = 200;
  p.threads = 2;
  const TriangleMesh m = two_tetrahedra_on_an_edge();
  try
  {
    remesh(m, p);
    ADD_FAILURE() << "no error";
  }
  catch (const InvalidInput& e)
  {
    const std::string what = e.what();
    EXPECT_NE(what.find("1 non-manifold edges, 0 non-manifold vertices"), std::string::npos)
      << what;
    EXPECT_NE(what.find("RepairInput (kcvt --repair)"), std::string::npos) << what;
  }
  p.repair_input = true;
  const RemeshResult r = remesh(m, p);
  EXPECT_EQ(r.report.value(names::RepairNonManifoldEdges, -1), 1.0);
  ASSERT_FALSE(r.reference.triangles.empty());
  const RemeshMetrics q = evaluate_remesh(r.mesh, r.reference);
  EXPECT_TRUE(homeomorphic(q.result_topology, q.reference_topology));
  EXPECT_EQ(q.result_topology.n_components, 2u);
}
