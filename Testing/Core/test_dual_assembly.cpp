// The dual of the piece-restricted Voronoi partition (dual_assembly.h, DESIGN §20): on
// generated shapes split into pieces, the certified dual is homeomorphic to the shape, and
// the closed-ball refinement converges where the first seeds break the property.
#include "kcvt/dual_assembly.h"

#include "kcvt/cvt.h"
#include "kcvt/errors.h"
#include "kcvt/primitives.h"
#include "kcvt/sampling.h"
#include "kcvt/submesh.h"
#include "kcvt/topology.h"

#include "test_helpers.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace kcvt;

namespace
{

// n CVT seeds per piece (sample, then a few Lloyd iterations on the piece alone), as the
// piecewise CVT gives them.
std::vector<std::vector<Vec3>> piece_seeds(const TriangleMesh& m,
  const std::vector<int>& label,
  int n_labels,
  std::size_t n_per_piece)
{
  std::vector<SubMesh> pieces = split_by_label(m, label, n_labels);
  std::vector<std::vector<Vec3>> seeds(static_cast<std::size_t>(n_labels));
  for (int l = 0; l < n_labels; ++l)
  {
    if (n_per_piece == 0)
    {
      continue;
    }
    CVTParams p;
    p.n_samples = std::max<std::size_t>(n_per_piece, 4);
    p.lbfgs_iterations = 0;
    p.lloyd_iterations = 10;
    p.random_seed = 7 + static_cast<std::uint64_t>(l);
    // The piece's border is a border between pieces, not the surface's (run_piecewise_cvt
    // would pass it as free_border_edges): its seeds stay free.
    p.preserve_boundary = false;
    std::vector<Vec3> s = run_cvt(pieces[l].mesh, p).seeds;
    s.resize(n_per_piece);
    seeds[l] = s;
  }
  return seeds;
}

void expect_homeomorphic(const DualAssemblyResult& r, const TriangleMesh& s)
{
  const TopologyReport w = analyse_topology(r.mesh), t = analyse_topology(s);
  EXPECT_TRUE(r.certified);
  for (const std::string& m : r.messages)
  {
    ADD_FAILURE() << m;
  }
  EXPECT_TRUE(homeomorphic(w, t)) << "chi " << w.euler_characteristic << "/"
                                  << t.euler_characteristic << ", components " << w.n_components
                                  << ", loops " << w.n_boundary_loops;
  EXPECT_TRUE(w.consistently_oriented);
  EXPECT_EQ(r.face_label.size(), r.mesh.n_faces());
  EXPECT_EQ(r.vertex_label.size(), r.mesh.n_vertices());
}

// Labels by the sign of x (two pieces).
std::vector<int> halves(const TriangleMesh& m)
{
  std::vector<int> label(m.n_faces());
  for (std::size_t f = 0; f < m.n_faces(); ++f)
  {
    label[f] = (m.corner(f, 0).x + m.corner(f, 1).x + m.corner(f, 2).x) > 0 ? 1 : 0;
  }
  return label;
}

} // namespace

TEST(DualAssembly, BoxOfSixPiecesIsASphere)
{
  const TriangleMesh box = make_box(1, 1, 1, 0.05);
  const std::vector<int> label = kcvt_test::label_by_normal(box);
  const DualAssemblyResult r = assemble_dual(box, label, {}, piece_seeds(box, label, 6, 40));
  expect_homeomorphic(r, box);
  EXPECT_EQ(r.n_input_seeds, 240u);
  // Every junction (the 8 corners, where three faces meet) is one triangle of three pieces.
  std::size_t junctions = 0;
  for (DualFaceKind k : r.face_kind)
  {
    junctions += k == DualFaceKind::Junction ? 1 : 0;
  }
  EXPECT_GE(junctions, 8u);
}

TEST(DualAssembly, ThinSlabKeepsBothSheetsApart)
{
  // Top and bottom 0.02 apart, seeds 0.1 apart: one CVT would merge the sheets; the
  // pieces keep them apart and the dual closes the rim.
  const TriangleMesh slab = make_box(1, 1, 0.02, 0.02);
  const std::vector<int> label = kcvt_test::label_by_normal(slab);
  const DualAssemblyResult r = assemble_dual(slab, label, {}, piece_seeds(slab, label, 6, 50));
  expect_homeomorphic(r, slab);
}

TEST(DualAssembly, OneSeedPerHemisphereIsRefined)
{
  // Two cells meeting along a circle: no triangle at all. The refinement must add seeds.
  const TriangleMesh sphere = make_icosphere(3);
  const std::vector<int> label = halves(sphere);
  const DualAssemblyResult r = assemble_dual(sphere, label, {}, piece_seeds(sphere, label, 2, 1));
  expect_homeomorphic(r, sphere);
  EXPECT_GT(r.n_inserted_seeds, 0u);
  EXPECT_GT(r.n_rounds, 0);
}

TEST(DualAssembly, EmptyPieceGetsASeed)
{
  const TriangleMesh sphere = make_icosphere(3);
  const std::vector<int> label = halves(sphere);
  std::vector<std::vector<Vec3>> seeds = piece_seeds(sphere, label, 2, 30);
  seeds[1].clear();
  const DualAssemblyResult r = assemble_dual(sphere, label, {}, seeds);
  expect_homeomorphic(r, sphere);
}

TEST(DualAssembly, OpenGridInTwoPieces)
{
  const TriangleMesh grid = make_grid(30);
  std::vector<int> label(grid.n_faces());
  for (std::size_t f = 0; f < grid.n_faces(); ++f)
  {
    label[f] = (grid.corner(f, 0).x + grid.corner(f, 1).x + grid.corner(f, 2).x) > 1.5 ? 1 : 0;
  }
  const DualAssemblyResult r = assemble_dual(grid, label, {}, piece_seeds(grid, label, 2, 30));
  expect_homeomorphic(r, grid);
}

TEST(DualAssembly, CellsAroundAThinTubeAreSplit)
{
  // A torus whose tube (radius 0.1) is far thinner than the seed spacing: the first cells
  // wrap around the tube (annuli, not disks). The closed-ball refinement splits them until
  // the dual is a torus.
  const TriangleMesh torus = make_torus(1.0, 0.1, 120, 24);
  const std::vector<int> label(torus.n_faces(), 0);
  DualAssemblyParams p;
  p.max_inserted_fraction = 20; // 12 seeds cannot cover the tube: the refinement needs more
  p.max_rounds = 40;
  const DualAssemblyResult r = assemble_dual(torus, label, {}, piece_seeds(torus, label, 1, 12), p);
  expect_homeomorphic(r, torus);
  EXPECT_GT(r.n_inserted_seeds, 12u);
}

TEST(DualAssembly, TorusInFourPieces)
{
  const TriangleMesh torus = make_torus(1.0, 0.3, 64, 24);
  std::vector<int> label(torus.n_faces());
  for (std::size_t f = 0; f < torus.n_faces(); ++f)
  {
    const Vec3 c = (torus.corner(f, 0) + torus.corner(f, 1) + torus.corner(f, 2)) / 3.0;
    label[f] = (c.x > 0 ? 1 : 0) + (c.y > 0 ? 2 : 0);
  }
  const DualAssemblyResult r = assemble_dual(torus, label, {}, piece_seeds(torus, label, 4, 40));
  expect_homeomorphic(r, torus);
}

TEST(DualAssembly, SameResultOnOneAndTwoThreads)
{
  const TriangleMesh box = make_box(1, 1, 0.1, 0.05);
  const std::vector<int> label = kcvt_test::label_by_normal(box);
  const auto seeds = piece_seeds(box, label, 6, 30);
  DualAssemblyParams p1, p2;
  p1.threads = 1;
  p2.threads = 2;
  const DualAssemblyResult a = assemble_dual(box, label, {}, seeds, p1);
  const DualAssemblyResult b = assemble_dual(box, label, {}, seeds, p2);
  ASSERT_EQ(a.mesh.points.size(), b.mesh.points.size());
  EXPECT_EQ(a.mesh.triangles, b.mesh.triangles);
  for (std::size_t i = 0; i < a.mesh.points.size(); ++i)
  {
    EXPECT_EQ(a.mesh.points[i], b.mesh.points[i]);
  }
}

TEST(DualAssembly, ThinnerTubeConvergesWithBudget)
{
  // Half as thick, coarser around: 12 seeds become about 390 before every cell is a disk
  // and the dual a torus (each round only inserts, so the cells only shrink).
  const TriangleMesh torus = make_torus(1.0, 0.05, 120, 12);
  const std::vector<int> label(torus.n_faces(), 0);
  DualAssemblyParams p;
  p.max_inserted_fraction = 40;
  p.max_rounds = 40;
  const DualAssemblyResult r = assemble_dual(torus, label, {}, piece_seeds(torus, label, 1, 12), p);
  expect_homeomorphic(r, torus);
  EXPECT_GT(r.n_rounds, 3);
}

TEST(DualAssembly, OnePieceOfTwoCloseSheetsIsCut)
{
  // The whole slab as one piece: its cells reach from the top to the bottom 0.02 below.
  // Cutting it into geodesic clusters keeps each cell on its sheet.
  const TriangleMesh slab = make_box(1, 1, 0.02, 0.02);
  const std::vector<int> label(slab.n_faces(), 0);
  DualAssemblyParams p;
  p.seeds_per_cluster = 8;
  p.max_rounds = 30;
  p.max_inserted_fraction = 4;
  const DualAssemblyResult r = assemble_dual(slab, label, {}, piece_seeds(slab, label, 1, 100), p);
  expect_homeomorphic(r, slab);
  EXPECT_GT(r.n_split_pieces, 0u);
}

TEST(DualAssembly, SaysWhenItsBudgetIsSpent)
{
  const TriangleMesh torus = make_torus(1.0, 0.05, 120, 12);
  const std::vector<int> label(torus.n_faces(), 0);
  DualAssemblyParams p;
  p.max_inserted_fraction = 0.5;
  p.budget_up_to_input = false;
  const DualAssemblyResult r = assemble_dual(torus, label, {}, piece_seeds(torus, label, 1, 12), p);
  EXPECT_FALSE(r.certified);
  EXPECT_LE(r.n_inserted_seeds, 12u);
  ASSERT_FALSE(r.messages.empty());
  EXPECT_NE(r.messages.back().find("budget"), std::string::npos);

  // With the budget up to S's vertex count (1440 here) the same 12 seeds get certified.
  p.budget_up_to_input = true;
  p.max_rounds = 60;
  const DualAssemblyResult up =
    assemble_dual(torus, label, {}, piece_seeds(torus, label, 1, 12), p);
  expect_homeomorphic(up, torus);
  EXPECT_GT(up.n_inserted_seeds, 6u);
}

TEST(DualAssembly, CellsBetweenHolesCloserThanTheSpacingAreSplit)
{
  // A unit plate (30 x 30 squares) with k square holes of one grid square in a row along
  // y = 0.5, `gap` squares apart, in one piece or cut along the row into two, the seeds
  // spaced 5-7 squares: the first cells each reach several holes. A cell on two border
  // loops has two open fans in the dual (a non-manifold vertex) while each loop alone sees
  // it in one run; a hole with three cells around it can be closed off by a triangle of
  // those three; a non-manifold vertex's seeds on the other piece never split it. With the
  // placements of DESIGN §20.3 every case is certified (the old ones left the first and the
  // third uncertified, the second stalled with no seed to insert).
  struct Case
  {
    int pieces, k, gap;
    std::size_t seeds;
  };
  for (const Case& c : { Case{ 1, 8, 2, 20 }, Case{ 2, 2, 1, 40 }, Case{ 2, 8, 2, 40 } })
  {
    const TriangleMesh grid = make_grid(30);
    TriangleMesh plate;
    plate.points = grid.points;
    const double h = 1.0 / 30;
    for (std::size_t f = 0; f < grid.n_faces(); ++f)
    {
      const Vec3 m = (grid.corner(f, 0) + grid.corner(f, 1) + grid.corner(f, 2)) / 3.0;
      const int i = static_cast<int>(m.x / h), j = static_cast<int>(m.y / h);
      const bool hole =
        j == 15 && i >= 6 && i < 6 + (c.gap + 1) * c.k && (i - 6) % (c.gap + 1) == 0;
      if (!hole)
      {
        plate.triangles.push_back(grid.triangles[f]);
      }
    }
    std::vector<int> label(plate.n_faces(), 0);
    for (std::size_t f = 0; c.pieces == 2 && f < plate.n_faces(); ++f)
    {
      const double y = (plate.corner(f, 0).y + plate.corner(f, 1).y + plate.corner(f, 2).y) / 3;
      label[f] = y > 0.5 + h / 2 ? 1 : 0;
    }
    DualAssemblyParams p;
    p.max_inserted_fraction = 20;
    const DualAssemblyResult r =
      assemble_dual(plate, label, {}, piece_seeds(plate, label, c.pieces, c.seeds), p);
    expect_homeomorphic(r, plate);
    EXPECT_EQ(analyse_topology(r.mesh).n_boundary_loops, static_cast<std::size_t>(c.k + 1));
    EXPECT_GT(r.n_inserted_seeds, 0u);
  }
}

TEST(DualAssembly, PieceOfOneFacetAndOneSeedIsSplit)
{
  // One facet of a sphere is a piece of its own, with one seed at its centroid; one cell
  // of the other piece runs all around it, so the facet's cell has no triangle. Its
  // farthest polygon's centroid is its own seed, where no seed can be inserted: the seed goes
  // half way to the cell's farthest corner instead, and the refinement goes on.
  const TriangleMesh sphere = make_icosphere(2);
  std::vector<int> label(sphere.n_faces(), 0);
  label[0] = 1;
  std::vector<std::vector<Vec3>> seeds = piece_seeds(sphere, label, 2, 0);
  seeds[0] = { Vec3{ 0, 0, 1 },
    Vec3{ 0, 0, -1 },
    Vec3{ 1, 0, 0 },
    Vec3{ -1, 0, 0 },
    Vec3{ 0, 1, 0 },
    Vec3{ 0, -1, 0 } };
  seeds[1] = { (sphere.corner(0, 0) + sphere.corner(0, 1) + sphere.corner(0, 2)) / 3.0 };
  DualAssemblyParams p;
  p.max_inserted_fraction = 20;
  const DualAssemblyResult r = assemble_dual(sphere, label, {}, seeds, p);
  expect_homeomorphic(r, sphere);
  EXPECT_GT(r.n_inserted_seeds, 0u);
}

TEST(DualAssembly, RefusesLabelsWithoutSeedLists)
{
  const TriangleMesh sphere = make_icosphere(2);
  const std::vector<int> label = halves(sphere);
  EXPECT_THROW(assemble_dual(sphere, label, {}, { { Vec3{ 0, 0, 1 } } }), InvalidInput);
}
