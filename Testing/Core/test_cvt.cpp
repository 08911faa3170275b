// Restricted CVT + RDT: quality on a plane, topology on a sphere, determinism, the thin-slab
// failure the project is about, repair, and bad input.
#include "kcvt/cvt.h"
#include "kcvt/errors.h"
#include "kcvt/primitives.h"
#include "kcvt/rdt.h"
#include "kcvt/sampling.h"
#include "kcvt/topology.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

using namespace kcvt;

namespace
{

// Q = 6/sqrt(3) * inradius / longest edge (1 for an equilateral triangle), averaged.
double mean_quality(const TriangleMesh& m)
{
  double s = 0;
  for (std::size_t f = 0; f < m.n_faces(); ++f)
  {
    const Vec3 &a = m.corner(f, 0), &b = m.corner(f, 1), &c = m.corner(f, 2);
    const double la = distance(b, c), lb = distance(a, c), lc = distance(a, b);
    const double area = 0.5 * norm(cross(b - a, c - a));
    const double r_in = 2 * area / (la + lb + lc);
    s += 6.0 / std::sqrt(3.0) * r_in / std::max({ la, lb, lc });
  }
  return s / static_cast<double>(m.n_faces());
}

} // namespace

TEST(CVT, PlanarSquareConvergesToNearHexagonalCells)
{
  const TriangleMesh square = make_grid(40);
  CVTParams p;
  p.n_samples = 300;
  p.random_seed = 3;
  // The unconstrained optimiser: with preserve_boundary the seeds put on the border make the
  // energy jump between passes (test_boundary.cpp covers that schedule).
  p.preserve_boundary = false;
  const CVTResult r = run_cvt(square, p);
  ASSERT_EQ(r.seeds.size(), 300u);
  EXPECT_GT(mean_quality(r.mesh), 0.9);
  // Energy decreases along L-BFGS and the gradient shrinks by orders of magnitude.
  const CVTHistory& h = r.history;
  ASSERT_EQ(h.energy.size(), h.stage.size());
  for (std::size_t k = 1; k < h.energy.size(); ++k)
  {
    if (h.stage[k] == 1 && h.stage[k - 1] == 1)
    {
      EXPECT_LE(h.energy[k], h.energy[k - 1]);
    }
  }
  EXPECT_LT(h.gradient_norm.back(), 0.1 * h.gradient_norm.front());
  EXPECT_LT(h.energy.back(), h.energy.front());
  // All seeds stay in the plane; the RDT of a disk is an open disk.
  for (const Vec3& s : r.seeds)
  {
    EXPECT_NEAR(s.z, 0.0, 1e-12);
  }
  const TopologyReport t = analyse_topology(r.mesh);
  EXPECT_EQ(t.n_boundary_loops, 1u);
  EXPECT_EQ(t.euler_characteristic, 1);
  EXPECT_TRUE(t.is_manifold());
  EXPECT_EQ(r.n_tbp_violations, 0u);
}

TEST(CVT, LloydAloneDescendsAndLBFGSGoesFurther)
{
  const TriangleMesh square = make_grid(40);
  CVTParams p;
  p.n_samples = 300;
  p.random_seed = 3;
  p.lloyd_iterations = 100;
  p.lbfgs_iterations = 0;
  p.preserve_boundary = false; // plain Lloyd (preserve_boundary adds its own iterations)
  const CVTResult lloyd = run_cvt(square, p);
  const CVTHistory& h = lloyd.history;
  ASSERT_EQ(h.energy.size(), 101u); // 100 Lloyd entries + the final point
  for (std::size_t k = 1; k < h.energy.size(); ++k)
  {
    EXPECT_LE(h.energy[k], h.energy[k - 1] * (1 + 1e-12)); // Lloyd never increases F
  }
  EXPECT_GT(mean_quality(lloyd.mesh), 0.9);
  // The default schedule (5 Lloyd + 30 L-BFGS) reaches a lower energy with far fewer passes.
  p.lloyd_iterations = 5;
  p.lbfgs_iterations = 30;
  const CVTResult fast = run_cvt(square, p);
  EXPECT_LT(fast.history.energy.back(), h.energy.back());
  EXPECT_LT(fast.history.n_evaluations, 50u);
}

TEST(CVT, SphereGivesAClosedGenusZeroManifoldWithOneVertexPerSeed)
{
  const TriangleMesh sphere = make_icosphere(4);
  CVTParams p;
  p.n_samples = 500;
  const CVTResult r = run_cvt(sphere, p);
  const TopologyReport t = analyse_topology(r.mesh);
  EXPECT_EQ(r.mesh.n_vertices(), 500u);
  EXPECT_EQ(t.n_vertices, 500u);
  EXPECT_TRUE(t.is_closed_manifold());
  EXPECT_EQ(t.euler_characteristic, 2);
  EXPECT_EQ(t.n_error_faces, 0u);
  EXPECT_TRUE(t.consistently_oriented);
  EXPECT_EQ(r.n_tbp_violations, 0u);
  EXPECT_EQ(r.n_duplicate_triangles, 0u);
  EXPECT_EQ(t.n_faces, 2 * 500u - 4u);
  EXPECT_GT(mean_quality(r.mesh), 0.9);
  // The outward orientation follows the input's: signed volume > 0.
  double vol = 0;
  for (const Triangle& f : r.mesh.triangles)
  {
    vol += dot(r.mesh.points[f[0]], cross(r.mesh.points[f[1]], r.mesh.points[f[2]])) / 6.0;
  }
  EXPECT_GT(vol, 0.0);
}

TEST(CVT, ProjectionPutsTheVerticesOnTheSurface)
{
  const TriangleMesh sphere = make_icosphere(3, 2.0);
  CVTParams p;
  p.n_samples = 100;
  p.lbfgs_iterations = 5;
  p.project_to_surface = true;
  const CVTResult r = run_cvt(sphere, p);
  for (const Vec3& v : r.mesh.points)
  {
    EXPECT_LE(norm(v), 2.0 + 1e-9);
    EXPECT_GT(norm(v), 1.98); // on a facet of the level-3 icosphere
  }
  // Unprojected RCVT seeds sit inside the convex sphere.
  EXPECT_LT(norm(r.seeds[0]), norm(r.mesh.points[0]));
}

TEST(CVT, IdenticalForOneAndTwoThreads)
{
  const TriangleMesh torus = make_torus(1, 0.3, 60, 24);
  CVTParams p;
  p.n_samples = 400;
  p.lbfgs_iterations = 10;
  p.threads = 1;
  const CVTResult a = run_cvt(torus, p);
  p.threads = 2;
  const CVTResult b = run_cvt(torus, p);
  EXPECT_EQ(a.seeds, b.seeds);
  EXPECT_EQ(a.mesh.triangles, b.mesh.triangles);
  EXPECT_EQ(a.history.energy, b.history.energy);
}

TEST(CVT, DensityAttractsSeeds)
{
  // rho = 16 on x > 0.5 of the unit square, 1 elsewhere. A 2D CVT has seed density
  // ~ rho^(1/2): as N grows the dense half holds sqrt(16) = 4 times as many seeds as the
  // other (80%). With 300 seeds the cells along the border and the density step pull the
  // optimum below that (about 72% here), so the test asks for at least 2:1 and at most 4:1.
  // The seeds are given (initial_seeds): only the optimisation can move them into the
  // dense half; with the density ignored they stay split about evenly.
  const TriangleMesh square = make_grid(30);
  std::vector<double> rho(square.n_vertices()), mirrored(square.n_vertices());
  for (std::size_t v = 0; v < rho.size(); ++v)
  {
    rho[v] = square.points[v].x > 0.5 + 1e-9 ? 16.0 : 1.0;
    mirrored[v] = square.points[v].x < 0.5 - 1e-9 ? 16.0 : 1.0;
  }
  auto dense_half = [](const std::vector<Vec3>& seeds)
  { return std::count_if(seeds.begin(), seeds.end(), [](const Vec3& s) { return s.x > 0.5; }); };
  CVTParams p;
  p.density = rho;
  p.lloyd_iterations = 5;
  p.lbfgs_iterations = 100; // the migration across the square is slow: near convergence
  // From seeds spread uniformly (half of them in the dense half).
  p.initial_seeds = sample_surface(square, 300, {}, 5);
  const auto uniform_start = dense_half(p.initial_seeds);
  ASSERT_GE(uniform_start, 140);
  ASSERT_LE(uniform_start, 160);
  const CVTResult from_uniform = run_cvt(square, p);
  ASSERT_EQ(from_uniform.seeds.size(), 300u);
  EXPECT_GE(dense_half(from_uniform.seeds), 200); // measured 215-217 over random seeds
  EXPECT_LE(dense_half(from_uniform.seeds), 240);
  // From seeds biased the wrong way (sampled with the mirrored density: 20% in the dense
  // half), which must cross over.
  p.initial_seeds = sample_surface(square, 300, mirrored, 5);
  ASSERT_LE(dense_half(p.initial_seeds), 75);
  const CVTResult from_wrong_side = run_cvt(square, p);
  EXPECT_GE(dense_half(from_wrong_side.seeds), 180); // measured 198-206 over random seeds
  EXPECT_LE(dense_half(from_wrong_side.seeds), 240);
}

TEST(CVT, ThinSlabBreaksTheRawRDT)
{
  // 1 x 1 x 0.02 slab, seed spacing about 0.06 > thickness: cells wrap around both sheets.
  const TriangleMesh slab = make_box(1, 1, 0.02, 0.03);
  ASSERT_GT(slab.n_faces(), 2000u);
  ASSERT_LT(slab.n_faces(), 8000u);
  CVTParams p;
  p.n_samples = 500;
  const CVTResult r = run_cvt(slab, p);
  EXPECT_GT(r.n_tbp_violations, 0u);
  EXPECT_GT(r.n_multi_component_cells, 0u);
  EXPECT_FALSE(homeomorphic(analyse_topology(r.mesh), analyse_topology(slab)));
}

TEST(CVT, RepairAddsSeedsUntilTheSlabRDTIsHomeomorphic)
{
  const TriangleMesh slab = make_box(1, 1, 0.02, 0.03);
  CVTParams p;
  p.n_samples = 500;
  p.repair_topology = true;
  p.max_repair_rounds = 5;
  const CVTResult rep = run_cvt(slab, p);
  EXPECT_GT(rep.n_seeds_added, 0u);
  EXPECT_EQ(rep.seeds.size(), 500u + rep.n_seeds_added);
  EXPECT_EQ(rep.mesh.n_vertices(), rep.seeds.size());
  EXPECT_GE(rep.n_repair_rounds, 1);
  EXPECT_EQ(rep.n_tbp_violations, 0u);
  EXPECT_EQ(rep.n_duplicate_triangles, 0u);
  EXPECT_TRUE(homeomorphic(analyse_topology(rep.mesh), analyse_topology(slab)));
}

TEST(CVT, RDTOfFewSeedsOnATetrahedronLikeSphere)
{
  // Four seeds at the vertices of a regular tetrahedron inscribed in the sphere: the RDT is
  // exactly the tetrahedron (4 triangles).
  const TriangleMesh sphere = make_icosphere(3);
  const double a = 1.0 / std::sqrt(3.0);
  RestrictedVoronoiDiagram rvd(sphere);
  rvd.set_seeds({ { a, a, a }, { a, -a, -a }, { -a, a, -a }, { -a, -a, a } });
  const RDTResult r = compute_rdt(rvd);
  EXPECT_EQ(r.mesh.n_faces(), 4u);
  EXPECT_EQ(r.n_violating_cells, 0u);
  const TopologyReport t = analyse_topology(r.mesh);
  EXPECT_TRUE(t.is_closed_manifold());
  EXPECT_TRUE(t.consistently_oriented);
  for (const CellTopology& c : r.cells)
  {
    EXPECT_EQ(c.components, 1u);
    EXPECT_EQ(c.boundary_loops, 1u);
  }
}

TEST(CVT, CellTopologyOfASingleCellIsTheSurfaceTopology)
{
  // With one seed the only cell is the whole surface: its Euler characteristic, components
  // and boundary loops are the surface's.
  struct Case
  {
    TriangleMesh mesh;
    int chi;
    unsigned loops;
  };
  const Case cases[] = {
    { make_icosphere(2), 2, 0 }, { make_grid(6), 1, 1 }, { make_open_cylinder(1, 2, 16, 6), 0, 2 }
  };
  for (const Case& c : cases)
  {
    RestrictedVoronoiDiagram rvd(c.mesh);
    rvd.set_seeds({ Vec3{ 0.1, 0.2, 0.3 } });
    const RDTResult r = compute_rdt(rvd);
    ASSERT_EQ(r.cells.size(), 1u);
    EXPECT_EQ(r.cells[0].components, 1u);
    EXPECT_EQ(r.cells[0].euler_characteristic, c.chi);
    EXPECT_EQ(r.cells[0].boundary_loops, c.loops);
    EXPECT_EQ(r.cells[0].is_disk(), c.chi == 1);
    EXPECT_NEAR(r.cells[0].area, surface_area(c.mesh), 1e-9 * surface_area(c.mesh));
    EXPECT_EQ(r.mesh.n_faces(), 0u);
  }
  // Two seeds above and below a thin slab: the bisector z = 0.01 cuts the rim at mid-height,
  // so each cell is one sheet plus half the rim, a disk.
  const TriangleMesh slab = make_box(1, 1, 0.02, 0.1);
  RestrictedVoronoiDiagram rvd(slab);
  rvd.set_seeds({ Vec3{ 0.5, 0.5, 0.51 }, Vec3{ 0.5, 0.5, -0.49 } });
  const RDTResult r = compute_rdt(rvd);
  for (const CellTopology& c : r.cells)
  {
    EXPECT_EQ(c.components, 1u);
    EXPECT_EQ(c.euler_characteristic, 1);
    EXPECT_EQ(c.boundary_loops, 1u);
  }
  // Two seeds above the slab, left and right (bisector x = 0.5): each cell is half of the
  // box surface, wrapping both sheets, still a disk.
  rvd.set_seeds({ Vec3{ 0.25, 0.5, 3 }, Vec3{ 0.75, 0.5, 3 } });
  EXPECT_EQ(compute_rdt(rvd).n_violating_cells, 0u);
  // Three seeds in a row above the slab: the middle cell is the band 1/3 < x < 2/3 around
  // the slab, an annulus (chi 0, two loops).
  rvd.set_seeds({ Vec3{ 1.0 / 6, 0.5, 3 }, Vec3{ 0.5, 0.5, 3 }, Vec3{ 5.0 / 6, 0.5, 3 } });
  const RDTResult a = compute_rdt(rvd);
  EXPECT_EQ(a.cells[1].components, 1u);
  EXPECT_EQ(a.cells[1].euler_characteristic, 0);
  EXPECT_EQ(a.cells[1].boundary_loops, 2u);
  EXPECT_EQ(a.n_violating_cells, 1u);
}

TEST(CVT, BadInputThrows)
{
  const TriangleMesh m = make_grid(4);
  CVTParams p;
  p.n_samples = 3;
  EXPECT_THROW(run_cvt(m, p), InvalidInput);
  p.n_samples = 10;
  p.density.assign(m.n_vertices(), 1.0);
  p.density[0] = -1;
  EXPECT_THROW(run_cvt(m, p), InvalidInput);
  p.density[0] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(run_cvt(m, p), InvalidInput);
  p.density.assign(5, 1.0);
  EXPECT_THROW(run_cvt(m, p), InvalidInput);
  p.density.clear();
  p.lloyd_iterations = -1;
  EXPECT_THROW(run_cvt(m, p), InvalidInput);
  p.lloyd_iterations = 5;
  p.n_neighbors = 0;
  EXPECT_THROW(run_cvt(m, p), InvalidInput);
  p.n_neighbors = 20;
  p.initial_seeds = { { 0, 0, 0 }, { 1, 0, 0 } };
  EXPECT_THROW(run_cvt(m, p), InvalidInput);
  p.initial_seeds.clear();
  TriangleMesh bad = m;
  bad.triangles[0][0] = 9999;
  EXPECT_THROW(run_cvt(bad, p), InvalidInput);
  EXPECT_THROW(run_cvt(TriangleMesh{}, p), InvalidInput);
}

TEST(CVT, ProgressCallbackCanAbort)
{
  CVTParams p;
  p.n_samples = 50;
  int calls = 0;
  p.progress = [&](double, const std::string&) { return ++calls < 3; };
  EXPECT_THROW(run_cvt(make_icosphere(2), p), Aborted);
  EXPECT_EQ(calls, 3);
}
