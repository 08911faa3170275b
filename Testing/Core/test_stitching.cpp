// Stitching of separately remeshed pieces (DESIGN §8): generated shapes cut into pieces,
// each piece remeshed with run_piecewise_cvt, then stitched back.
#include "kcvt/cvt.h"
#include "kcvt/errors.h"
#include "kcvt/metrics.h"
#include "kcvt/piecewise_cvt.h"
#include "kcvt/primitives.h"
#include "kcvt/stitching.h"
#include "kcvt/topology.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

using namespace kcvt;

namespace
{

constexpr double kPi = 3.14159265358979323846;

std::vector<int> label_faces(const TriangleMesh& m, const std::function<int(const Vec3&)>& f)
{
  std::vector<int> label(m.n_faces());
  for (std::size_t i = 0; i < m.n_faces(); ++i)
  {
    const Vec3 c = (m.corner(i, 0) + m.corner(i, 1) + m.corner(i, 2)) / 3.0;
    label[i] = f(c);
  }
  return label;
}

StitchResult remesh_and_stitch(const TriangleMesh& s,
  const std::vector<int>& label,
  std::size_t n,
  const StitchParams& sp = {})
{
  PiecewiseCVTParams params;
  params.cvt.n_samples = n;
  params.cvt.threads = 2;
  const PiecewiseCVTResult r = run_piecewise_cvt(s, label, {}, params);
  return stitch_pieces(s, r, sp);
}

//! The invariants every successful stitch must have.
void expect_closed_like(const StitchResult& r,
  const TriangleMesh& s,
  long long chi,
  std::size_t n_seeds,
  double max_from_s = 1.0)
{
  const TopologyReport& t = r.validation.topology;
  // Stitches span a gap of about one cell and never reach far: both one-sided Hausdorff
  // distances are below the cell size h = sqrt(area / N).
  const double h = std::sqrt(surface_area(s) / double(n_seeds));
  const DistanceStats to_s = one_way_distance(r.mesh, s, 20000, 2);
  const DistanceStats from_s = one_way_distance(s, r.mesh, 20000, 2);
  std::printf("  H(W->S) = %.3f h, H(S->W) = %.3f h, Q_min stitch %.3f (before relax %.3f), "
              "theta_min %.1f (%.1f) deg\n",
    to_s.max / h,
    from_s.max / h,
    r.stitch_q_min,
    r.stitch_q_min_before_relax,
    r.stitch_theta_min_deg,
    r.stitch_theta_min_before_relax_deg);
  EXPECT_LT(to_s.max, 0.5 * h);
  EXPECT_LT(from_s.max, max_from_s * h);
  EXPECT_TRUE(t.is_manifold()) << t.n_nonmanifold_edges << " nm edges, " << t.n_nonmanifold_vertices
                               << " nm vertices";
  EXPECT_EQ(t.n_boundary_edges, 0u);
  EXPECT_TRUE(t.consistently_oriented);
  EXPECT_EQ(t.euler_characteristic, chi);
  EXPECT_EQ(t.n_components, 1u);
  EXPECT_TRUE(r.validation.homeomorphic);
  EXPECT_EQ(r.n_open_holes, 0u);
  EXPECT_EQ(r.n_piece_mismatches, 0u);
  // Every edge has valence 2 on a closed result.
  for (std::size_t k = 0; k < r.validation.edge_valence.size(); ++k)
  {
    if (k != 2)
    {
      EXPECT_EQ(r.validation.edge_valence[k], 0u) << "valence " << k;
    }
  }
  EXPECT_EQ(r.face_kind.size(), r.mesh.n_faces());
  EXPECT_EQ(r.face_label.size(), r.mesh.n_faces());
}

std::size_t count_kind(const StitchResult& r, StitchFaceKind k)
{
  std::size_t n = 0;
  for (auto x : r.face_kind)
  {
    n += (x == k) ? 1 : 0;
  }
  return n;
}

} // namespace

TEST(StitchPolygon, MinCostTriangulationOfConvexPolygon)
{
  // A regular hexagon: n-2 triangles, same orientation as the polygon, area preserved.
  std::vector<Vec3> p;
  std::vector<std::uint32_t> poly;
  for (int i = 0; i < 6; ++i)
  {
    p.push_back({ std::cos(i * kPi / 3), std::sin(i * kPi / 3), 0 });
    poly.push_back(static_cast<std::uint32_t>(i));
  }
  const auto t = triangulate_polygon_min_cost(p, poly);
  ASSERT_EQ(t.size(), 4u);
  double area = 0;
  for (const auto& tr : t)
  {
    const Vec3 n = cross(p[tr[1]] - p[tr[0]], p[tr[2]] - p[tr[0]]);
    EXPECT_GT(n.z, 0);
    area += 0.5 * n.z;
  }
  EXPECT_NEAR(area, 1.5 * std::sqrt(3.0), 1e-12);
  // An equilateral triangle costs its area (Q = 1).
  EXPECT_NEAR(stitch_triangle_cost(p[0], p[2], p[4]), 0.75 * std::sqrt(3.0), 1e-12);
}

TEST(Stitching, HemispheresOneClosedLoop)
{
  const TriangleMesh s = make_icosphere(4);
  const auto label = label_faces(s, [](const Vec3& c) { return c.z > 0 ? 1 : 0; });
  const StitchResult r = remesh_and_stitch(s, label, 500);
  expect_closed_like(r, s, 2, 500);
  EXPECT_EQ(r.n_cyclic_strips, 1u);
  EXPECT_EQ(r.n_connectors, 0u);
  EXPECT_EQ(
    count_kind(r, StitchFaceKind::Piece) + count_kind(r, StitchFaceKind::Strip), r.mesh.n_faces());
  EXPECT_EQ(r.n_fallback_holes, 0u);
  EXPECT_GT(count_kind(r, StitchFaceKind::Strip), 20u);
  EXPECT_GT(r.stitch_q_min, 0.05);
}

TEST(Stitching, SphereLunesJunctionsAtThePoles)
{
  const TriangleMesh s = make_icosphere(4);
  for (int k : { 3, 4 })
  {
    const auto label = label_faces(s,
      [k](const Vec3& c)
      {
        const double a = std::atan2(c.y, c.x) + kPi; // 0..2pi
        return std::min(k - 1, static_cast<int>(a / (2 * kPi / k)));
      });
    const StitchResult r = remesh_and_stitch(s, label, 600);
    SCOPED_TRACE(k);
    expect_closed_like(r, s, 2, 600);
    EXPECT_EQ(r.n_connectors, 2u); // one per pole
    EXPECT_EQ(r.n_strips, static_cast<std::size_t>(k));
    EXPECT_EQ(r.n_fallback_holes, 0u);
    EXPECT_EQ(count_kind(r, StitchFaceKind::Connector), 2u * (k - 2));
  }
}

TEST(Stitching, TorusRingsTwoLoopsEach)
{
  const TriangleMesh s = make_torus(1.0, 0.35, 64, 24);
  const auto label = label_faces(s, [](const Vec3& c) { return c.x > 0 ? 1 : 0; });
  const StitchResult r = remesh_and_stitch(s, label, 600);
  expect_closed_like(r, s, 0, 600);
  EXPECT_DOUBLE_EQ(r.validation.topology.genus(), 1.0);
  EXPECT_EQ(r.n_cyclic_strips, 2u);
}

TEST(Stitching, ThinSlabTopBottomRim)
{
  const double t = 0.05;
  const TriangleMesh s = make_box(1, 1, t, 0.02);
  std::vector<int> label(s.n_faces());
  for (std::size_t f = 0; f < s.n_faces(); ++f)
  {
    const Vec3 n = face_normal(s, f);
    label[f] = n.z > 0.5 ? 0 : (n.z < -0.5 ? 1 : 2);
  }
  const StitchResult r = remesh_and_stitch(s, label, 300);
  // The slab's corners are cut by about one cell (no feature preservation): 1.5 h.
  expect_closed_like(r, s, 2, 300, 1.5);
  EXPECT_DOUBLE_EQ(r.validation.topology.genus(), 0.0);
  std::printf(
    "slab: Q_min stitch %.3f -> %.3f, theta_min %.1f -> %.1f deg, degenerate pieces %zu\n",
    r.stitch_q_min_before_relax,
    r.stitch_q_min,
    r.stitch_theta_min_before_relax_deg,
    r.stitch_theta_min_deg,
    r.n_empty_pieces);
  // The same budget without segmentation is not homeomorphic (the motivating example).
  CVTParams u;
  u.n_samples = 300;
  u.threads = 2;
  EXPECT_FALSE(homeomorphic(analyse_topology(run_cvt(s, u).mesh), analyse_topology(s)));
}

TEST(Stitching, CubeFacesEightThreeWayConnectors)
{
  // Six faces of a cube: 8 corner junctions (3-way), 12 arcs.
  const TriangleMesh s = make_box(1, 1, 1, 0.05);
  const std::vector<int> label = kcvt_test::label_by_normal(s);
  const StitchResult r = remesh_and_stitch(s, label, 600);
  expect_closed_like(r, s, 2, 600);
  EXPECT_EQ(r.n_connectors, 8u);
  EXPECT_EQ(r.n_strips, 12u);
  EXPECT_EQ(count_kind(r, StitchFaceKind::Connector), 8u);
  EXPECT_EQ(r.n_fallback_holes, 0u);
}

TEST(Stitching, ThickSlabRimIsAnAnnulus)
{
  // The rim is wide enough for its own RDT: two closed arcs, two cyclic zippers.
  const TriangleMesh s = make_box(1, 1, 0.3, 0.04);
  std::vector<int> label(s.n_faces());
  for (std::size_t f = 0; f < s.n_faces(); ++f)
  {
    const Vec3 n = face_normal(s, f);
    label[f] = n.z > 0.5 ? 0 : (n.z < -0.5 ? 1 : 2);
  }
  const StitchResult r = remesh_and_stitch(s, label, 600);
  expect_closed_like(r, s, 2, 600);
  EXPECT_EQ(r.n_empty_pieces, 0u);
  EXPECT_EQ(r.n_cyclic_strips, 2u);
}

TEST(Stitching, OpenGridKeepsItsBorder)
{
  // Two halves of an open square: the cut arc is zipped, the border stays open.
  const TriangleMesh s = make_grid(40, 1.0);
  const auto label = label_faces(s, [](const Vec3& c) { return c.x > 0.5 ? 1 : 0; });
  const StitchResult r = remesh_and_stitch(s, label, 400);
  const TopologyReport& t = r.validation.topology;
  EXPECT_TRUE(t.is_manifold());
  EXPECT_TRUE(t.consistently_oriented);
  EXPECT_EQ(t.n_boundary_loops, 1u);
  EXPECT_EQ(t.euler_characteristic, 1);
  EXPECT_TRUE(r.validation.homeomorphic);
  EXPECT_EQ(r.n_strips, 1u);
}

TEST(Stitching, GreedyZipAlsoCloses)
{
  const TriangleMesh s = make_icosphere(4);
  const auto label = label_faces(s, [](const Vec3& c) { return c.z > 0 ? 1 : 0; });
  StitchParams sp;
  sp.zip = ZipMethod::Greedy;
  sp.relax_iterations = 0;
  sp.flip_edges = false;
  sp.fit_to_surface = false; // nothing may move the stitch vertices
  const StitchResult r = remesh_and_stitch(s, label, 400, sp);
  expect_closed_like(r, s, 2, 400);
  EXPECT_EQ(r.stitch_q_min, r.stitch_q_min_before_relax);
}

TEST(Stitching, MissingPieceIsReportedAndBridged)
{
  // Three bands of a sphere; the middle band comes without a remesh: it is reported,
  // merged into a neighbour, and the two caps are zipped across the gap.
  const TriangleMesh s = make_icosphere(4);
  const auto label =
    label_faces(s, [](const Vec3& c) { return c.z > 0.15 ? 0 : (c.z < -0.15 ? 2 : 1); });
  PiecewiseCVTParams params;
  params.cvt.n_samples = 500;
  params.cvt.threads = 2;
  const PiecewiseCVTResult rem = run_piecewise_cvt(s, label, {}, params);
  std::vector<PieceInput> pieces;
  for (const PieceResult& p : rem.pieces)
  {
    if (p.label != 1)
    {
      pieces.push_back({ p.label, p.cvt.mesh });
    }
  }
  const StitchResult r = stitch_pieces(s, label, pieces);
  EXPECT_EQ(r.n_empty_pieces, 1u);
  EXPECT_FALSE(r.validation.messages.empty());
  EXPECT_EQ(r.n_cyclic_strips, 1u);
  EXPECT_TRUE(r.validation.topology.is_closed_manifold());
  EXPECT_TRUE(r.validation.homeomorphic);
  // Without the merge the gap cannot be bridged: two caps closed separately.
  StitchParams keep;
  keep.degenerate_area_ratio = 0;
  const StitchResult k = stitch_pieces(s, label, pieces, keep);
  EXPECT_FALSE(k.validation.homeomorphic);
}

TEST(Stitching, RelaxationKeepsConnectivityAndRaisesTheWorstTriangle)
{
  const TriangleMesh s = make_icosphere(4);
  const auto label = label_faces(s, [](const Vec3& c) { return c.y > 0.2 ? 1 : 0; });
  PiecewiseCVTParams params;
  params.cvt.n_samples = 400;
  params.cvt.threads = 2;
  const PiecewiseCVTResult rem = run_piecewise_cvt(s, label, {}, params);
  StitchParams off;
  off.relax_iterations = 0;
  off.flip_edges = false; // flips change the connectivity on purpose: tested below
  StitchParams relax;
  relax.flip_edges = false;
  const StitchResult a = stitch_pieces(s, rem, off);
  const StitchResult b = stitch_pieces(s, rem, relax);
  ASSERT_EQ(a.mesh.triangles, b.mesh.triangles);
  auto worst = [](const TriangleMesh& m)
  {
    double q = 1, th = 60;
    for (std::size_t f = 0; f < m.n_faces(); ++f)
    {
      q = std::min(q, triangle_quality(m.corner(f, 0), m.corner(f, 1), m.corner(f, 2)));
      th = std::min(th, triangle_min_angle_deg(m.corner(f, 0), m.corner(f, 1), m.corner(f, 2)));
    }
    return std::make_pair(q, th);
  };
  EXPECT_GE(worst(b.mesh).first, worst(a.mesh).first);
  EXPECT_GE(worst(b.mesh).second, worst(a.mesh).second);
  EXPECT_GT(b.stitch_theta_min_deg, a.stitch_theta_min_deg);
  EXPECT_TRUE(b.validation.homeomorphic);
}

TEST(Stitching, RejectsBadInput)
{
  const TriangleMesh s = make_icosphere(1);
  std::vector<int> label(s.n_faces(), 0);
  EXPECT_THROW(stitch_pieces(s, std::vector<int>(3, 0), {}), InvalidInput);
  label[0] = -2;
  EXPECT_THROW(stitch_pieces(s, label, {}), InvalidInput);
  label[0] = 0;
  EXPECT_THROW(stitch_pieces(s, label, { PieceInput{ 0, s }, PieceInput{ 0, s } }), InvalidInput);
  // A single piece that is S itself: nothing to stitch, result = S.
  const StitchResult r = stitch_pieces(s, label, { PieceInput{ 0, s } });
  EXPECT_EQ(r.mesh.n_faces(), s.n_faces());
  EXPECT_TRUE(r.validation.homeomorphic);
}

// Flips and needle collapses after the relaxation: the same topology, a worst stitch
// quality at least as good, a few of them done, the vertex count down by the collapses.
// The cube's greedy strips fold over its edges.
TEST(Stitching, FlipsAndCollapsesKeepTopologyAndImproveQuality)
{
  const TriangleMesh s = make_box(1, 1, 1, 0.05);
  const std::vector<int> label = kcvt_test::label_by_normal(s);
  StitchParams off; // the paper's greedy stitches, then with flips and collapses only
  off.zip = ZipMethod::Greedy;
  off.flip_edges = false;
  off.relax_iterations = 0;
  StitchParams on = off;
  on.flip_edges = true;
  const StitchResult a = remesh_and_stitch(s, label, 300, off);
  const StitchResult b = remesh_and_stitch(s, label, 300, on);
  EXPECT_TRUE(b.validation.homeomorphic);
  EXPECT_EQ(analyse_topology(b.mesh).euler_characteristic, 2);
  EXPECT_EQ(a.n_flips + a.n_collapses, 0u);
  EXPECT_GT(b.n_flips + b.n_collapses, 0u);
  EXPECT_GE(b.stitch_q_min, a.stitch_q_min);
  EXPECT_EQ(
    analyse_topology(b.mesh).n_vertices + b.n_collapses, analyse_topology(a.mesh).n_vertices);
  EXPECT_EQ(b.mesh.n_vertices(), analyse_topology(b.mesh).n_vertices); // no orphan left
  std::printf("  %zu flips, %zu collapses, stitch Q_min %.3f -> %.3f\n",
    b.n_flips,
    b.n_collapses,
    a.stitch_q_min,
    b.stitch_q_min);
}

// The clean-up thresholds are parameters whose defaults are the values the stitcher was
// tuned with; no sweep of collapses or flips is the same as no clean-up at all.
TEST(Stitching, CleanUpParametersHaveTheirDefaultsAndZeroSweepsDoNothing)
{
  const StitchParams d;
  EXPECT_EQ(d.connector_max_candidates, 4096);
  EXPECT_EQ(d.prefill_max_loop_size, 12u);
  EXPECT_EQ(d.fallback_zip_gap, 1.5);
  EXPECT_EQ(d.fallback_zip_max_gaps, 200u);
  EXPECT_EQ(d.fill_max_loop_size, 600u);
  EXPECT_EQ(d.needle_angle_deg, 20.0);
  EXPECT_EQ(d.needle_edge_ratio, 0.6);
  EXPECT_EQ(d.collapse_max_sweeps, 5);
  EXPECT_EQ(d.flip_candidate_quality, 0.7);
  EXPECT_EQ(d.flip_max_fold_deg, 25.0);
  EXPECT_EQ(d.flip_max_sweeps, 10);

  const TriangleMesh s = make_box(1, 1, 1, 0.05);
  const std::vector<int> label = kcvt_test::label_by_normal(s);
  PiecewiseCVTParams params;
  params.cvt.n_samples = 300;
  params.cvt.threads = 2;
  const PiecewiseCVTResult rem = run_piecewise_cvt(s, label, {}, params);
  StitchParams off;
  off.zip = ZipMethod::Greedy;
  off.flip_edges = false;
  StitchParams none = off;
  none.flip_edges = true;
  none.collapse_max_sweeps = 0;
  none.flip_max_sweeps = 0;
  const StitchResult a = stitch_pieces(s, rem, off);
  const StitchResult b = stitch_pieces(s, rem, none);
  EXPECT_EQ(b.n_flips + b.n_collapses, 0u);
  EXPECT_EQ(a.mesh.triangles, b.mesh.triangles);
  EXPECT_EQ(a.face_kind, b.face_kind);
  EXPECT_EQ(a.mesh.points.size(), b.mesh.points.size());
}
