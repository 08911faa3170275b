// Local feature size by poles against analytic values (DESIGN §3, §9.4).
#include "kcvt/errors.h"
#include "kcvt/lfs.h"
#include "kcvt/mesh_io.h"
#include "kcvt/primitives.h"
#include "kcvt/refine.h"

#include "test_helpers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <limits>
#include <random>
#include <string>

using namespace kcvt;

namespace
{

//! Uniform in [-1, 1) from the raw mt19937 stream (fixed by the standard).
double unit_noise(std::mt19937& g)
{
  return 2.0 * (static_cast<double>(g()) / 4294967296.0) - 1.0;
}

//! Largest |lfs/expected - 1| over the vertices selected by pick(point).
template <class Pick>
double worst_relative(const TriangleMesh& m,
  const LFSResult& r,
  double expected,
  Pick pick,
  std::size_t* n_picked = nullptr)
{
  double worst = 0;
  std::size_t n = 0;
  for (std::size_t v = 0; v < m.n_vertices(); ++v)
  {
    if (pick(m.points[v]))
    {
      worst = std::max(worst, std::fabs(r.lfs[v] / expected - 1));
      ++n;
    }
  }
  if (n_picked)
  {
    *n_picked = n;
  }
  return worst;
}

} // namespace

TEST(LFS, SphereIsTheRadius)
{
  const double R = 2.0;
  const TriangleMesh m = make_icosphere(4, R, { 1, -1, 3 });
  const LFSResult r = estimate_lfs(m);
  ASSERT_EQ(r.lfs.size(), m.n_vertices());
  const double worst = worst_relative(m, r, R, [](const Vec3&) { return true; });
  std::printf("[ measured ] sphere L4: max |lfs/R - 1| = %.3g, poles %zu, cells %zu, slivers %zu\n",
    worst,
    r.poles.size(),
    r.n_cells,
    r.n_slivers);
  EXPECT_LT(worst, 0.05);
  EXPECT_EQ(r.n_samples, m.n_vertices());
  EXPECT_EQ(r.n_merged_vertices, 0u);
  EXPECT_LE(r.min, r.median);
  EXPECT_LE(r.median, r.max);
  EXPECT_GT(r.poles.size(), 0u);
}

TEST(LFS, TorusIsTheMinorRadius)
{
  const double R = 1.0, r = 0.3;
  const TriangleMesh m = make_torus(R, r, 120, 40);
  const LFSResult res = estimate_lfs(m);
  auto outer = [&](const Vec3& p) { return std::hypot(p.x, p.y) >= R; };
  auto inner = [&](const Vec3& p) { return std::hypot(p.x, p.y) < R; };
  const double w_out = worst_relative(m, res, r, outer);
  const double w_in = worst_relative(m, res, r, inner);
  std::printf("[ measured ] torus: max |lfs/r - 1| outer %.3g, inner %.3g\n", w_out, w_in);
  EXPECT_LT(w_out, 0.10);
  // R - r = 0.7 > r, so the inner half's nearest medial axis is the core circle too.
  EXPECT_LT(w_in, 0.10);
}

TEST(LFS, ThinSlabBothSheetsGetHalfTheThickness)
{
  const double t = 0.05;
  const TriangleMesh m = make_box(1, 1, t, t / 4);
  const LFSResult r = estimate_lfs(m);
  std::size_t n_top = 0, n_bottom = 0;
  auto interior = [](const Vec3& p) { return p.x > 0.2 && p.x < 0.8 && p.y > 0.2 && p.y < 0.8; };
  const double w_top = worst_relative(
    m, r, t / 2, [&](const Vec3& p) { return interior(p) && p.z == t; }, &n_top);
  const double w_bottom = worst_relative(
    m, r, t / 2, [&](const Vec3& p) { return interior(p) && p.z == 0; }, &n_bottom);
  std::printf("[ measured ] slab t=%.3g h=t/4: max |lfs/(t/2) - 1| top %.3g, bottom %.3g\n",
    t,
    w_top,
    w_bottom);
  EXPECT_GT(n_top, 1000u);
  EXPECT_GT(n_bottom, 1000u);
  EXPECT_LT(w_top, 0.15);
  EXPECT_LT(w_bottom, 0.15);
  // Everything stays inside the clamps.
  for (std::size_t v = 0; v < m.n_vertices(); ++v)
  {
    EXPECT_GE(r.lfs[v], r.lower_clamp);
    EXPECT_LE(r.lfs[v], r.upper_clamp);
  }
}

TEST(LFS, SurfaceSamplesFixACoarseSlab)
{
  // Sampling spacing h = t: on the vertices alone the mid-plane Voronoi vertices are
  // sqrt(h^2/2 + t^2/4) away, 73% more than t/2. Extra samples bring it back.
  const double t = 0.04;
  const TriangleMesh m = make_box(1, 1, t, t);
  auto interior = [&](const Vec3& p)
  { return p.x > 0.2 && p.x < 0.8 && p.y > 0.2 && p.y < 0.8 && (p.z == 0 || p.z == t); };
  LFSParams p;
  p.add_surface_samples = false;
  const LFSResult plain = estimate_lfs(m, p);
  p.add_surface_samples = true;
  const LFSResult dense = estimate_lfs(m, p);
  const double w_plain = worst_relative(m, plain, t / 2, interior);
  const double w_dense = worst_relative(m, dense, t / 2, interior);
  std::printf("[ measured ] coarse slab h=t: max |lfs/(t/2) - 1| vertices only %.3g, with %zu "
              "surface samples %.3g\n",
    w_plain,
    dense.n_surface_samples,
    w_dense);
  EXPECT_GT(w_plain, 0.3);
  EXPECT_GT(dense.n_surface_samples, 0u);
  EXPECT_EQ(dense.n_samples, m.n_vertices() + dense.n_surface_samples);
  EXPECT_LT(w_dense, 0.15);
}

TEST(LFS, DefaultsAreRightOnASlabSampledCoarserThanItsThickness)
{
  // Issue 11: a 1 x 1 x t slab, t = 0.02, with spacing 1/64 = 0.78 t on its sheets (the
  // 12-triangle box subdivided 6 times). From the vertices alone the mid-plane poles are
  // sqrt(h^2/2 + t^2/4) away: +49%. The default densification brings it within 15%.
  const double t = 0.02;
  const TriangleMesh m = make_box(1, 1, t, 1.0 / 64);
  auto interior = [&](const Vec3& p)
  { return p.x > 0.2 && p.x < 0.8 && p.y > 0.2 && p.y < 0.8 && (p.z == 0 || p.z == t); };
  LFSParams vertices_only;
  vertices_only.add_surface_samples = false;
  const LFSResult plain = estimate_lfs(m, vertices_only);
  const LFSResult r = estimate_lfs(m);
  std::size_t n = 0;
  const double w_plain = worst_relative(m, plain, t / 2, interior);
  const double w = worst_relative(m, r, t / 2, interior, &n);
  std::printf("[ measured ] slab t=0.02 h=0.78t: max |lfs/(t/2) - 1| vertices only %.3g, "
              "default %.3g (%zu extra samples, %d passes, %.2f s)\n",
    w_plain,
    w,
    r.n_surface_samples,
    r.n_surface_passes,
    r.seconds);
  EXPECT_GT(n, 1000u);
  EXPECT_GT(w_plain, 0.4);
  EXPECT_LT(w, 0.15);
}

TEST(LFS, A12TriangleBoxIsRightOnItsRefinement)
{
  // A box of thickness t made of 12 triangles has its 8 corners as vertices, where lfs is
  // 0. The pipeline refines such an input to the output's spacing (here N = 2000: spacing
  // 1.6 t, DESIGN §19); its lfs, densified by default, is t/2 inside the sheets.
  const double t = 0.02;
  const TriangleMesh box = make_box(1, 1, t, 1);
  ASSERT_EQ(box.n_faces(), 12u);
  CoarseRefineParams rp;
  rp.n_samples = 2000;
  const CoarseRefinement refined = refine_coarse_input(box, rp);
  ASSERT_TRUE(refined.refined);
  const TriangleMesh& m = refined.mesh;
  auto interior = [&](const Vec3& p)
  { return p.x > 0.2 && p.x < 0.8 && p.y > 0.2 && p.y < 0.8 && (p.z == 0 || p.z == t); };
  LFSParams vertices_only;
  vertices_only.add_surface_samples = false;
  const double w_plain = worst_relative(m, estimate_lfs(m, vertices_only), t / 2, interior);
  std::size_t n = 0;
  const LFSResult r = estimate_lfs(m);
  const double w = worst_relative(m, r, t / 2, interior, &n);
  std::printf("[ measured ] 12-triangle box t=0.02 refined for N=2000 (%zu vertices, edges <= "
              "%.3g): max |lfs/(t/2) - 1| vertices only %.3g, default %.3g (%d passes)\n",
    m.n_vertices(),
    refined.max_edge_length,
    w_plain,
    w,
    r.n_surface_passes);
  EXPECT_GT(n, 200u);
  EXPECT_GT(w_plain, 0.4);
  EXPECT_LT(w, 0.15);
}

TEST(LFS, AFineMeshGetsNoExtraSamples)
{
  const LFSResult r = estimate_lfs(make_icosphere(4));
  EXPECT_EQ(r.n_surface_samples, 0u);
  EXPECT_EQ(r.n_surface_passes, 0);
}

TEST(LFS, SurfaceSampleCapIsHonoured)
{
  const TriangleMesh m = make_box(1, 1, 0.04, 0.04);
  LFSParams p;
  p.add_surface_samples = true;
  p.max_surface_samples = 5000;
  const LFSResult r = estimate_lfs(m, p);
  // The first pass would add about 40000: it is not made.
  EXPECT_EQ(r.n_capped_passes, 1);
  EXPECT_EQ(r.n_surface_passes, 0);
  EXPECT_LE(r.n_surface_samples, 5000u);
  p.max_surface_samples = 0;
  const LFSResult free = estimate_lfs(m, p);
  EXPECT_GT(free.n_surface_samples, 5000u);
  EXPECT_EQ(free.n_capped_passes, 0);
}

TEST(LFS, DuplicateVerticesAreMerged)
{
  const TriangleMesh m = make_icosphere(3);
  TriangleMesh d = m;
  // Every face gets its own copy of its first corner: many exact duplicates.
  for (Triangle& t : d.triangles)
  {
    const std::uint32_t original = t[0];
    t[0] = static_cast<std::uint32_t>(d.points.size());
    d.points.push_back(m.points[original]);
  }
  const LFSResult a = estimate_lfs(m);
  const LFSResult b = estimate_lfs(d);
  EXPECT_EQ(b.n_samples, m.n_vertices());
  std::vector<std::uint8_t> used(d.n_vertices(), 0);
  for (const Triangle& t : d.triangles)
  {
    used[t[0]] = used[t[1]] = used[t[2]] = 1;
  }
  const auto n_ref = static_cast<std::size_t>(std::count(used.begin(), used.end(), 1));
  EXPECT_EQ(b.n_merged_vertices, n_ref - m.n_vertices());
  for (std::size_t f = 0; f < m.n_faces(); ++f)
  {
    EXPECT_NEAR(b.lfs[d.triangles[f][0]], a.lfs[m.triangles[f][0]], 1e-9);
  }
}

TEST(LFS, UnreferencedVertexGetsZero)
{
  TriangleMesh m = make_icosphere(3);
  m.points.push_back({ 10, 10, 10 });
  const LFSResult r = estimate_lfs(m);
  EXPECT_EQ(r.lfs.back(), 0.0);
  EXPECT_EQ(r.n_samples, m.n_vertices() - 1);
  EXPECT_NEAR(r.lfs[0], 1.0, 0.05); // the far point takes no part
}

TEST(LFS, FlatGridIsAcceptedAndClamped)
{
  const TriangleMesh m = make_grid(20);
  const LFSResult r = estimate_lfs(m);
  for (std::size_t v = 0; v < m.n_vertices(); ++v)
  {
    EXPECT_GE(r.lfs[v], r.lower_clamp);
    EXPECT_LE(r.lfs[v], r.upper_clamp);
  }
  EXPECT_NEAR(r.upper_clamp, std::sqrt(2.0), 1e-12);
}

TEST(LFS, NoisySphereNeedsTheAngleFilter)
{
  // Jitter of 1% of the mean edge length h (uniform per coordinate, fixed seed). The
  // circumsphere of a few nearby samples is very sensitive to noise, so plain poles
  // (min_pole_angle_deg = 0) spread around the centre and lfs drops by about a third; the
  // default angle filter keeps only wide balls.
  TriangleMesh m = make_icosphere(4);
  std::mt19937 g(4242u);
  const double a = 0.01 * 0.076;
  for (Vec3& p : m.points)
  {
    p += Vec3{ unit_noise(g), unit_noise(g), unit_noise(g) } * a;
  }
  auto errors = [&](const LFSResult& r)
  {
    std::vector<double> err;
    for (double l : r.lfs)
    {
      err.push_back(std::fabs(l - 1.0));
    }
    std::sort(err.begin(), err.end());
    return std::make_pair(err[err.size() / 2], err.back());
  };
  LFSParams plain;
  plain.min_pole_angle_deg = 0;
  const LFSResult r0 = estimate_lfs(m, plain);
  const LFSResult r = estimate_lfs(m);
  const auto [med0, max0] = errors(r0);
  const auto [med, worst] = errors(r);
  std::printf("[ measured ] sphere L4 + 1%% h jitter: |lfs/R - 1| median %.3g max %.3g "
              "(plain poles: %.3g, %.3g)\n",
    med,
    worst,
    med0,
    max0);
  EXPECT_EQ(r0.n_narrow_poles, 0u);
  EXPECT_GT(r.n_narrow_poles, 0u);
  EXPECT_LT(worst, 0.03);
  EXPECT_GT(med0, 0.2);
}

TEST(LFS, MoreDensificationPassesForAVeryCoarseSlab)
{
  // h = 2t: the first estimate is about 3x too large, one pass of extra samples at half
  // of it is still too coarse, a second pass from the better estimate converges.
  const double t = 0.04;
  const TriangleMesh m = make_box(1, 1, t, 2 * t);
  auto interior = [&](const Vec3& p)
  { return p.x > 0.2 && p.x < 0.8 && p.y > 0.2 && p.y < 0.8 && (p.z == 0 || p.z == t); };
  LFSParams p;
  p.add_surface_samples = true;
  p.surface_sample_passes = 1;
  const LFSResult one = estimate_lfs(m, p);
  p.surface_sample_passes = 2;
  const LFSResult two = estimate_lfs(m, p);
  const double w1 = worst_relative(m, one, t / 2, interior);
  const double w2 = worst_relative(m, two, t / 2, interior);
  std::printf("[ measured ] slab h=2t: max |lfs/(t/2) - 1| one pass %.3g (%zu samples), two "
              "passes %.3g (%zu samples)\n",
    w1,
    one.n_surface_samples,
    w2,
    two.n_surface_samples);
  EXPECT_LT(w2, 0.15);
  EXPECT_LT(w2, w1);
}

TEST(LFS, NoiseFilterFactorDecidesWhichBallsCount)
{
  // Slab t = 0.05, h = t/4: the mid-plane polar balls have radius ~0.0265 ~ 2.1 h. The
  // default factor 0.5 keeps them; a factor of 3 calls them noise and drops them, and the
  // two sheets then no longer see each other (which is why the factor must stay small).
  const double t = 0.05;
  const TriangleMesh m = make_box(1, 1, t, t / 4);
  auto interior = [&](const Vec3& p)
  { return p.x > 0.2 && p.x < 0.8 && p.y > 0.2 && p.y < 0.8 && (p.z == 0 || p.z == t); };
  LFSParams off, big;
  off.noise_filter_factor = 0;
  big.noise_filter_factor = 3;
  const LFSResult a = estimate_lfs(m, off);
  const LFSResult b = estimate_lfs(m);
  const LFSResult c = estimate_lfs(m, big);
  EXPECT_EQ(a.n_filtered_poles, 0u);
  EXPECT_LT(worst_relative(m, a, t / 2, interior), 0.15);
  EXPECT_LT(worst_relative(m, b, t / 2, interior), 0.15);
  EXPECT_GT(c.n_filtered_poles, 1000u);
  std::size_t n = 0, far = 0;
  for (std::size_t v = 0; v < m.n_vertices(); ++v)
  {
    if (interior(m.points[v]))
    {
      ++n;
      far += c.lfs[v] > t ? 1 : 0;
    }
  }
  EXPECT_GT(far, n / 2);
}

TEST(LFS, DeterministicAcrossThreadCounts)
{
  const TriangleMesh m = make_torus(1.0, 0.3, 60, 20);
  LFSParams p;
  p.add_surface_samples = true;
  p.threads = 1;
  const LFSResult a = estimate_lfs(m, p);
  p.threads = 2;
  const LFSResult b = estimate_lfs(m, p);
  ASSERT_EQ(a.poles.size(), b.poles.size());
  for (std::size_t i = 0; i < a.poles.size(); ++i)
  {
    EXPECT_EQ(a.poles[i], b.poles[i]);
  }
  for (std::size_t v = 0; v < m.n_vertices(); ++v)
  {
    EXPECT_EQ(a.lfs[v], b.lfs[v]);
  }
}

TEST(LFS, BadInputThrows)
{
  TriangleMesh tiny;
  tiny.points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } };
  tiny.triangles = { { 0, 1, 2 } };
  EXPECT_THROW(estimate_lfs(tiny), InvalidInput);

  TriangleMesh collapsed = tiny; // 4 vertices, but only 3 distinct points
  collapsed.points.push_back({ 1, 0, 0 });
  collapsed.triangles.push_back({ 0, 3, 2 });
  EXPECT_THROW(estimate_lfs(collapsed), InvalidInput);

  TriangleMesh inf = make_icosphere(1);
  inf.points[2].z = std::numeric_limits<double>::infinity();
  EXPECT_THROW(estimate_lfs(inf), InvalidInput);

  EXPECT_THROW(estimate_lfs(TriangleMesh{}), InvalidInput);

  LFSParams p;
  p.sliver_angle_deg = -1;
  EXPECT_THROW(estimate_lfs(make_icosphere(1), p), InvalidInput);
  p = {};
  p.surface_sample_spacing = 0;
  EXPECT_THROW(estimate_lfs(make_icosphere(1), p), InvalidInput);
}

TEST(LFS, ProgressCanAbort)
{
  LFSParams p;
  int calls = 0;
  p.progress = [&](double, const std::string&) { return ++calls < 2; };
  EXPECT_THROW(estimate_lfs(make_icosphere(2), p), Aborted);
  EXPECT_EQ(calls, 2);
}

TEST(LFS, RealMeshScalesWithLength)
{
  // fandisk (CAD, sharp creases): scaling by 2 (exact in floating point) doubles lfs and
  // keeps the same poles and clamps.
  KCVT_READ_SHARED_MESH_OR_SKIP(m, "fandisk_cgal.off");
  const TriangleMesh m2 = kcvt_test::scaled(m, 2.0);
  const LFSResult a = estimate_lfs(m);
  const LFSResult b = estimate_lfs(m2);
  ASSERT_EQ(a.poles.size(), b.poles.size());
  EXPECT_EQ(a.n_clamped_low, b.n_clamped_low);
  for (std::size_t v = 0; v < m.n_vertices(); ++v)
  {
    EXPECT_NEAR(b.lfs[v], 2.0 * a.lfs[v], 1e-9 * a.lfs[v]);
    EXPECT_GE(a.lfs[v], a.lower_clamp);
    EXPECT_LE(a.lfs[v], a.upper_clamp);
  }
}
