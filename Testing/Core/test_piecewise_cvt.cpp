// Densities, pieces and the per-piece CVT.
#include "kcvt/density.h"
#include "kcvt/errors.h"
#include "kcvt/piecewise_cvt.h"
#include "kcvt/primitives.h"
#include "kcvt/submesh.h"
#include "kcvt/topology.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numeric>

using namespace kcvt;

TEST(SeedAllocation, SumsExactlyAndFollowsWeights)
{
  const auto n = allocate_seeds({ 1.0, 2.0, 3.0, 4.0 }, 1000, 4);
  EXPECT_EQ(std::accumulate(n.begin(), n.end(), std::size_t{ 0 }), 1000u);
  EXPECT_EQ(n[0], 100u);
  EXPECT_EQ(n[3], 400u);
  // Remainders: 3 x 1/3 of 10 -> 3.33 each, the extra seed goes to the lowest index.
  const auto t = allocate_seeds({ 1.0, 1.0, 1.0 }, 10, 0);
  EXPECT_EQ(t, (std::vector<std::size_t>{ 4, 3, 3 }));
  // A tiny piece still gets its minimum; an empty one gets none.
  const auto m = allocate_seeds({ 1e-9, 1.0, 0.0 }, 100, 4);
  EXPECT_EQ(m[0], 4u);
  EXPECT_EQ(m[2], 0u);
}

TEST(Density, SqrtCurvatureIsClampedAndSqrt)
{
  const TriangleMesh m = make_icosphere(3, 2.0);
  std::vector<double> kappa(m.n_vertices(), 0.5); // 1/R
  const auto rho = sqrt_curvature_density(m, kappa);
  for (double r : rho)
  {
    EXPECT_DOUBLE_EQ(r, std::sqrt(0.5));
  }
  std::fill(kappa.begin(), kappa.end(), 0.0); // flat: the floor 2/diag
  const double floor = std::sqrt(2.0 / bounding_box(m).diagonal());
  for (double r : sqrt_curvature_density(m, kappa))
  {
    EXPECT_DOUBLE_EQ(r, floor);
  }
  std::fill(kappa.begin(), kappa.end(), 1e9); // a crease: the ceiling 1/(0.5 mean edge)
  const double ceil = std::sqrt(1.0 / (0.5 * mean_edge_length(m)));
  EXPECT_DOUBLE_EQ(sqrt_curvature_density(m, kappa)[0], ceil);
  kappa[3] = std::nan("");
  EXPECT_THROW(sqrt_curvature_density(m, kappa), InvalidInput);
  EXPECT_THROW(sqrt_curvature_density(m, std::vector<double>(3, 1.0)), InvalidInput);
}

TEST(Density, InverseLFSSquaredAndIntegrals)
{
  const TriangleMesh m = make_grid(4, 2.0);
  const auto rho = inverse_lfs_squared_density(m, std::vector<double>(m.n_vertices(), 0.5));
  EXPECT_DOUBLE_EQ(rho[0], 4.0);
  const auto fi = face_integrals(m, rho);
  EXPECT_NEAR(std::accumulate(fi.begin(), fi.end(), 0.0), 4.0 * 4.0, 1e-12); // area 4, rho 4
  EXPECT_THROW(
    inverse_lfs_squared_density(m, std::vector<double>(m.n_vertices(), 0.0)), InvalidInput);
  std::vector<double> r(m.n_vertices(), 9.0);
  apply_density_exponent(r, 0.5);
  EXPECT_DOUBLE_EQ(r[5], 3.0);
}

TEST(SubMesh, SplitBoxIntoSidesKeepsLinksAndOpensBorders)
{
  const TriangleMesh box = make_box(1, 1, 1, 0.25);
  const auto pieces = split_by_label(box, kcvt_test::label_by_normal(box), 6);
  ASSERT_EQ(pieces.size(), 6u);
  std::size_t faces = 0;
  for (const SubMesh& p : pieces)
  {
    faces += p.mesh.n_faces();
    const TopologyReport t = analyse_topology(p.mesh);
    EXPECT_EQ(t.n_boundary_loops, 1u); // a square side is a disk
    EXPECT_EQ(t.euler_characteristic, 1);
    EXPECT_EQ(p.mesh.n_vertices(), 25u);
    for (std::size_t f = 0; f < p.mesh.n_faces(); ++f)
    {
      for (int k = 0; k < 3; ++k)
      {
        EXPECT_EQ(p.mesh.corner(f, k), box.corner(p.face_to_parent[f], k));
      }
    }
  }
  EXPECT_EQ(faces, box.n_faces());
  EXPECT_THROW(split_by_label(box, { 0, 1 }, 2), InvalidInput);
}

TEST(PiecewiseCVT, ThinSlabPiecesAreDisksWithTheirShareOfSeeds)
{
  // Top, bottom and the four rim sides of a thin slab, each remeshed alone.
  const TriangleMesh slab = make_box(1, 1, 0.05, 0.025);
  const std::vector<int> label = kcvt_test::label_by_normal(slab);
  PiecewiseCVTParams params;
  params.cvt.n_samples = 400;
  params.cvt.threads = 2;
  const PiecewiseCVTResult r = run_piecewise_cvt(slab, label, {}, params);
  ASSERT_EQ(r.pieces.size(), 6u);
  EXPECT_EQ(r.n_seeds, 400u);
  // Uniform density: seeds follow area (top and bottom hold 1/1.2 of it).
  const PieceResult& top = r.pieces[5];
  EXPECT_EQ(top.label, 5);
  EXPECT_NEAR(static_cast<double>(top.n_seeds), 400.0 / 2.2, 1.0);
  for (const PieceResult& p : r.pieces)
  {
    EXPECT_EQ(p.cvt.seeds.size(), p.n_seeds);
  }
  // The big flat pieces are remeshed into disks (one boundary loop, chi = 1).
  for (int side : { 4, 5 })
  {
    const TopologyReport t = analyse_topology(r.pieces[side].cvt.mesh);
    EXPECT_TRUE(t.is_manifold());
    EXPECT_EQ(t.n_boundary_loops, 1u);
    EXPECT_EQ(t.euler_characteristic, 1);
  }
  EXPECT_EQ(r.face_label.size(), r.mesh.n_faces());
  EXPECT_THROW(run_piecewise_cvt(slab, { 0, 1 }, {}, params), InvalidInput);
}

TEST(PiecewiseCVT, ConcurrentPiecesGiveTheSameResult)
{
  const TriangleMesh slab = make_box(1, 1, 0.05, 0.025);
  const std::vector<int> label = kcvt_test::label_by_normal(slab);
  PiecewiseCVTParams params;
  params.cvt.n_samples = 300;
  params.cvt.threads = 1;
  params.concurrent_pieces = false;
  const PiecewiseCVTResult serial = run_piecewise_cvt(slab, label, {}, params);
  params.cvt.threads = 2;
  params.concurrent_pieces = true;
  double last = 0;
  bool monotone = true;
  params.cvt.progress = [&](double f, const std::string&)
  {
    monotone = monotone && f >= last - 1e-12;
    last = f;
    return true;
  };
  const PiecewiseCVTResult concurrent = run_piecewise_cvt(slab, label, {}, params);
  ASSERT_EQ(serial.pieces.size(), concurrent.pieces.size());
  for (std::size_t i = 0; i < serial.pieces.size(); ++i)
  {
    EXPECT_EQ(serial.pieces[i].label, concurrent.pieces[i].label);
  }
  EXPECT_EQ(serial.mesh.triangles, concurrent.mesh.triangles);
  ASSERT_EQ(serial.mesh.points.size(), concurrent.mesh.points.size());
  for (std::size_t v = 0; v < serial.mesh.points.size(); ++v)
  {
    EXPECT_EQ(serial.mesh.points[v], concurrent.mesh.points[v]);
  }
  EXPECT_TRUE(monotone);
  EXPECT_NEAR(last, 1.0, 1e-9);
  // Abort from the callback stops every piece.
  params.cvt.progress = [](double f, const std::string&) { return f < 0.3; };
  EXPECT_THROW(run_piecewise_cvt(slab, label, {}, params), Aborted);
}

TEST(PiecewiseCVT, PartitionsTogetherGiveTheSerialResult)
{
  // 50 -> 0, 30 -> 1, 20 -> 1 (30 < 50), 10 -> 0 (a 50/50 tie goes to the lower index).
  EXPECT_EQ(assign_pieces({ 10, 50, 20, 0, 30 }, 2), (std::vector<int>{ 0, 0, 1, -1, 1 }));
  EXPECT_THROW(assign_pieces({ 1 }, 0), InvalidInput);

  const TriangleMesh slab = make_box(1, 1, 0.05, 0.025);
  const std::vector<int> label = kcvt_test::label_by_normal(slab);
  PiecewiseCVTParams params;
  params.cvt.n_samples = 300;
  const PiecewiseCVTResult serial = run_piecewise_cvt(slab, label, {}, params);
  std::map<int, const PieceResult*> by_label;
  for (const PieceResult& p : serial.pieces)
  {
    by_label[p.label] = &p;
  }
  std::size_t seen = 0;
  params.partition_count = 3;
  for (int w = 0; w < 3; ++w)
  {
    params.partition_index = w;
    const PiecewiseCVTResult part = run_piecewise_cvt(slab, label, {}, params);
    for (const PieceResult& p : part.pieces)
    {
      ++seen;
      ASSERT_TRUE(by_label.count(p.label));
      EXPECT_EQ(p.n_seeds, by_label[p.label]->n_seeds);
      EXPECT_EQ(p.cvt.mesh.triangles, by_label[p.label]->cvt.mesh.triangles);
      EXPECT_EQ(p.cvt.seeds.size(), by_label[p.label]->cvt.seeds.size());
      for (std::size_t v = 0; v < p.cvt.mesh.points.size(); ++v)
      {
        ASSERT_EQ(p.cvt.mesh.points[v], by_label[p.label]->cvt.mesh.points[v]);
      }
    }
  }
  EXPECT_EQ(seen, serial.pieces.size());
  params.partition_index = 3;
  EXPECT_THROW(run_piecewise_cvt(slab, label, {}, params), InvalidInput);
}

namespace
{
//! The unit grid with the faces inside the square of half-side r around (cx, cy) removed:
//! one hole of perimeter about 8 r.
TriangleMesh grid_with_hole(int n, double r, double cx = 0.5, double cy = 0.5)
{
  const TriangleMesh g = make_grid(n);
  TriangleMesh m;
  m.points = g.points;
  for (std::size_t f = 0; f < g.n_faces(); ++f)
  {
    // Whole quads go (the centre of the quad holding the centroid): no pinched corners.
    const Vec3 c = (g.corner(f, 0) + g.corner(f, 1) + g.corner(f, 2)) / 3.0;
    const double qx = (std::floor(c.x * n) + 0.5) / n, qy = (std::floor(c.y * n) + 0.5) / n;
    if (std::fabs(qx - cx) > r || std::fabs(qy - cy) > r)
    {
      m.triangles.push_back(g.triangles[f]);
    }
  }
  return m;
}
} // namespace

TEST(PiecewiseCVT, PieceTopologyCheck)
{
  const TriangleMesh grid = make_grid(10), holed = grid_with_hole(10, 0.1);
  EXPECT_TRUE(piece_topology_matches(grid, grid));
  EXPECT_FALSE(piece_topology_matches(holed, grid)); // 2 loops vs 1
  EXPECT_FALSE(piece_topology_matches(grid, TriangleMesh{}));
  EXPECT_TRUE(piece_topology_matches(TriangleMesh{}, TriangleMesh{}));
}

// A hole of perimeter about one seed spacing: the cells swallow it (or keep it by the luck
// of a Voronoi vertex falling in it) unless the density is raised around it; with the
// refinement the remesh keeps both boundary loops and only the hole's neighbourhood gets
// the extra seeds.
TEST(PiecewiseCVT, ShortLoopRefinementKeepsASmallHole)
{
  const TriangleMesh s = grid_with_hole(80, 0.01);
  ASSERT_EQ(analyse_topology(s).n_boundary_loops, 2u);
  ASSERT_EQ(analyse_topology(s).euler_characteristic, 0)
    << analyse_topology(s).n_nonmanifold_vertices;
  const std::vector<int> label(s.n_faces(), 0);
  PiecewiseCVTParams p;
  p.cvt.n_samples = 100; // spacing about 0.11, hole perimeter 0.1
  p.cvt.threads = 2;
  {
    // preserve_boundary (the default) keeps the hole with three seeds on its loop, no
    // refinement needed; the refinement is tested on the paper's CVT.
    const PiecewiseCVTResult kept = run_piecewise_cvt(s, label, {}, p);
    EXPECT_TRUE(kept.pieces[0].topology_matches);
    EXPECT_EQ(analyse_topology(kept.mesh).n_boundary_loops, 2u);
  }
  p.cvt.preserve_boundary = false;
  const PiecewiseCVTResult plain = run_piecewise_cvt(s, label, {}, p);
  EXPECT_EQ(plain.n_short_loops, 0u);
  p.refine_short_loops = true;
  const PiecewiseCVTResult refined = run_piecewise_cvt(s, label, {}, p);
  EXPECT_EQ(refined.n_short_loops, 1u);
  {
    const TopologyReport t = analyse_topology(refined.mesh);
    EXPECT_TRUE(refined.pieces[0].topology_matches)
      << "chi " << t.euler_characteristic << ", " << t.n_nonmanifold_vertices
      << " non-manifold vertices, " << refined.n_seeds << " seeds";
  }
  EXPECT_EQ(analyse_topology(refined.mesh).n_boundary_loops, 2u);
  EXPECT_GT(refined.n_loop_seeds, 0u);
  EXPECT_LE(refined.n_seeds, 150u); // max_loop_seed_factor 1.5
  EXPECT_EQ(refined.n_seeds, 100u + refined.n_loop_seeds);
  // Around the hole the cells shrink to about perimeter / 4: the ring of radius 0.05
  // around it holds a handful of seeds instead of about one.
  const auto near_hole = [](const PiecewiseCVTResult& r)
  {
    std::size_t k = 0;
    for (const Vec3& x : r.pieces[0].cvt.seeds)
    {
      k += std::hypot(x.x - 0.5, x.y - 0.5) < 0.05;
    }
    return k;
  };
  EXPECT_LE(near_hole(plain), 2u);
  EXPECT_GE(near_hole(refined), 6u);
  // Far from the hole the spacing stays: as many seeds outside the central third as
  // without refinement, within 15%.
  const auto outside = [](const PiecewiseCVTResult& r)
  {
    std::size_t k = 0;
    for (const Vec3& x : r.pieces[0].cvt.seeds)
    {
      k += std::fabs(x.x - 0.5) > 1.0 / 3 || std::fabs(x.y - 0.5) > 1.0 / 3;
    }
    return static_cast<double>(k);
  };
  EXPECT_NEAR(outside(refined), outside(plain), 0.15 * outside(plain));
}

// A band narrower than a cell (an open cylinder 0.1 high, 6.3 around) pinches with 100
// seeds; the retries remesh it with 1.5x more seeds until it is an annulus again.
TEST(PiecewiseCVT, TopologyRetriesFixAPinchedBand)
{
  const TriangleMesh band = make_open_cylinder(1.0, 0.1, 400, 6);
  const std::vector<int> label(band.n_faces(), 0);
  PiecewiseCVTParams p;
  p.cvt.n_samples = 100;
  p.cvt.threads = 2;
  // With its seeds on both border loops (preserve_boundary, the default) the band does not
  // pinch at all; the retries are tested on the paper's CVT, whose border cells sit inside.
  EXPECT_TRUE(run_piecewise_cvt(band, label, {}, p).pieces[0].topology_matches);
  p.cvt.preserve_boundary = false;
  const PiecewiseCVTResult plain = run_piecewise_cvt(band, label, {}, p);
  EXPECT_FALSE(plain.pieces[0].topology_matches);
  p.topology_retries = 4;
  const PiecewiseCVTResult retried = run_piecewise_cvt(band, label, {}, p);
  ASSERT_TRUE(retried.pieces[0].topology_matches);
  EXPECT_GT(retried.pieces[0].n_topology_retries, 0);
  EXPECT_EQ(retried.n_retried_pieces, 1u);
  EXPECT_EQ(retried.n_seeds, 100u + retried.n_retry_seeds);
  const TopologyReport t = analyse_topology(retried.mesh);
  EXPECT_EQ(t.n_boundary_loops, 2u);
  EXPECT_EQ(t.euler_characteristic, 0);
  // Hopeless retries keep the first try: 1 retry of 1.5x is not enough here.
  p.topology_retries = 1;
  p.retry_growth = 1.01;
  const PiecewiseCVTResult kept = run_piecewise_cvt(band, label, {}, p);
  EXPECT_EQ(kept.n_seeds, 100u);
  EXPECT_EQ(kept.mesh.triangles, plain.mesh.triangles);
  p.retry_growth = 1.0;
  EXPECT_THROW(run_piecewise_cvt(band, label, {}, p), InvalidInput);
}

// A hole of six spacings' perimeter 0.06 from the outer border (about half a spacing): the
// band between them is refined (its border vertices on both loops), and the remesh keeps
// the band, hence both loops.
TEST(PiecewiseCVT, NarrowBandBetweenTwoLoopsIsRefined)
{
  const TriangleMesh s = grid_with_hole(80, 0.08, 0.15, 0.5);
  ASSERT_EQ(analyse_topology(s).n_boundary_loops, 2u);
  const std::vector<int> label(s.n_faces(), 0);
  PiecewiseCVTParams p;
  p.cvt.n_samples = 100;
  p.cvt.threads = 2;
  p.refine_short_loops = true;
  p.cells_across_band = 0; // short loops only: this hole is not short
  const PiecewiseCVTResult loops_only = run_piecewise_cvt(s, label, {}, p);
  EXPECT_EQ(loops_only.n_short_loops, 0u);
  EXPECT_EQ(loops_only.n_narrow_points, 0u);
  EXPECT_EQ(loops_only.n_seeds, 100u);
  p.cells_across_band = 2;
  const PiecewiseCVTResult r = run_piecewise_cvt(s, label, {}, p);
  EXPECT_GT(r.n_narrow_points, 0u);
  EXPECT_GT(r.n_loop_seeds, 0u);
  EXPECT_TRUE(r.pieces[0].topology_matches);
  EXPECT_EQ(analyse_topology(r.mesh).n_boundary_loops, 2u);
  // The band (x < 0.07 beside the hole) holds more seeds, several of them.
  const auto in_band = [](const PiecewiseCVTResult& res)
  {
    std::size_t k = 0;
    for (const Vec3& x : res.pieces[0].cvt.seeds)
    {
      k += x.x < 0.07 && std::fabs(x.y - 0.5) < 0.08;
    }
    return k;
  };
  EXPECT_GE(in_band(r), 3u);
  EXPECT_GT(in_band(r), in_band(loops_only));
}
