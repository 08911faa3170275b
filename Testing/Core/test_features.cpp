// Feature lines (features.h, DESIGN §21): exact counts of sharp edges, corners and
// polylines on generated shapes, no false features on smooth or degenerate input, and the
// feature distance of the metrics against its closed form on a chamfered cube.
#include "kcvt/errors.h"
#include "kcvt/features.h"
#include "kcvt/metrics.h"
#include "kcvt/primitives.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

using namespace kcvt;

namespace
{

constexpr double kPi = 3.14159265358979323846;

// Adds a planar convex polygon (vertex indices in cyclic order) as a triangle fan, turned
// so that its normal points away from `inside`.
void add_polygon(TriangleMesh& m, std::vector<std::uint32_t> loop, const Vec3& inside)
{
  const Vec3 n =
    cross(m.points[loop[1]] - m.points[loop[0]], m.points[loop[2]] - m.points[loop[0]]);
  if (dot(n, m.points[loop[0]] - inside) < 0)
  {
    std::reverse(loop.begin(), loop.end());
  }
  for (std::size_t k = 1; k + 1 < loop.size(); ++k)
  {
    m.triangles.push_back({ loop[0], loop[k], loop[k + 1] });
  }
}

// Closed surface of revolution around z: a ring of nu points at each of the (radius, z)
// profile points, side quads between consecutive rings, and a fan cap on the first and
// last ring (a centre vertex on the axis).
TriangleMesh capped_revolution(const std::vector<std::array<double, 2>>& profile, int nu)
{
  TriangleMesh m;
  for (const auto& rz : profile)
  {
    for (int i = 0; i < nu; ++i)
    {
      const double t = 2 * kPi * i / nu;
      m.points.push_back({ rz[0] * std::cos(t), rz[0] * std::sin(t), rz[1] });
    }
  }
  const Vec3 inside{ 0, 0, 0.5 * (profile.front()[1] + profile.back()[1]) };
  const auto ring = [&](std::size_t r, int i)
  { return static_cast<std::uint32_t>(r * nu + (i % nu)); };
  for (std::size_t r = 0; r + 1 < profile.size(); ++r)
  {
    for (int i = 0; i < nu; ++i)
    {
      add_polygon(m, { ring(r, i), ring(r, i + 1), ring(r + 1, i + 1) }, inside);
      add_polygon(m, { ring(r, i), ring(r + 1, i + 1), ring(r + 1, i) }, inside);
    }
  }
  for (std::size_t r : { std::size_t{ 0 }, profile.size() - 1 })
  {
    const auto c = static_cast<std::uint32_t>(m.points.size());
    m.points.push_back({ 0, 0, profile[r][1] });
    for (int i = 0; i < nu; ++i)
    {
      add_polygon(m, { c, ring(r, i), ring(r, i + 1) }, inside);
    }
  }
  return m;
}

// The unit cube with its edge {x = 1, y = 1} chamfered by d: both faces cut back by d, the
// plane x + y = 2 - d in between. Ten vertices, faces fanned.
TriangleMesh chamfered_cube(double d)
{
  TriangleMesh m;
  m.points = { { 0, 0, 0 },
    { 1, 0, 0 },
    { 1, 1 - d, 0 },
    { 1 - d, 1, 0 },
    { 0, 1, 0 },
    { 0, 0, 1 },
    { 1, 0, 1 },
    { 1, 1 - d, 1 },
    { 1 - d, 1, 1 },
    { 0, 1, 1 } };
  const Vec3 c{ 0.5, 0.5, 0.5 };
  add_polygon(m, { 0, 1, 2, 3, 4 }, c); // z = 0
  add_polygon(m, { 5, 6, 7, 8, 9 }, c); // z = 1
  add_polygon(m, { 0, 1, 6, 5 }, c);    // y = 0
  add_polygon(m, { 1, 2, 7, 6 }, c);    // x = 1
  add_polygon(m, { 2, 3, 8, 7 }, c);    // the chamfer
  add_polygon(m, { 3, 4, 9, 8 }, c);    // y = 1
  add_polygon(m, { 4, 0, 5, 9 }, c);    // x = 0
  return m;
}

bool is_corner(const FeatureSet& f, std::uint32_t v)
{
  return std::binary_search(f.corners.begin(), f.corners.end(), v);
}

// Every polyline is a chain of sharp edges; open ones end at corners, closed ones do not
// touch any; every sharp edge is on exactly one polyline.
void expect_consistent_polylines(const FeatureSet& f)
{
  std::vector<MeshEdge> walked;
  for (const FeaturePolyline& line : f.polylines)
  {
    ASSERT_GE(line.vertices.size(), 2u);
    if (line.closed)
    {
      EXPECT_EQ(line.vertices.front(), line.vertices.back());
    }
    else
    {
      EXPECT_TRUE(is_corner(f, line.vertices.front()));
      EXPECT_TRUE(is_corner(f, line.vertices.back()));
    }
    for (std::size_t k = 0; k + 1 < line.vertices.size(); ++k)
    {
      const std::uint32_t a = line.vertices[k], b = line.vertices[k + 1];
      walked.push_back({ std::min(a, b), std::max(a, b) });
      if (k > 0)
      {
        EXPECT_FALSE(is_corner(f, a)) << "a line runs through a corner";
      }
    }
  }
  std::sort(walked.begin(), walked.end());
  EXPECT_EQ(walked, f.sharp_edges);
}

} // namespace

TEST(Features, SpheresOfAnyResolutionHaveNone)
{
  // Level 0 (the icosahedron, dihedral deviation 41.8 deg) is sharp by the definition.
  for (int level = 1; level <= 5; ++level)
  {
    const FeatureSet f = detect_features(make_icosphere(level));
    EXPECT_TRUE(f.sharp_edges.empty()) << "level " << level;
    EXPECT_TRUE(f.corners.empty());
    EXPECT_TRUE(f.polylines.empty());
    EXPECT_TRUE(f.border_edges.empty());
  }
  EXPECT_EQ(detect_features(make_icosphere(0)).sharp_edges.size(), 30u);
  EXPECT_EQ(detect_features(make_icosphere(0)).corners.size(), 12u);
}

TEST(Features, TorusHasNone)
{
  const FeatureSet f = detect_features(make_torus(2, 0.5, 32, 16));
  EXPECT_TRUE(f.sharp_edges.empty());
  EXPECT_TRUE(f.polylines.empty());
}

TEST(Features, CubeHasTwelveLinesAndEightCorners)
{
  for (double h : { 1.0, 0.25 })
  {
    const TriangleMesh cube = make_box(1, 1, 1, h);
    const TriangleMesh copy = cube;
    const FeatureSet f = detect_features(cube);
    const std::size_t per_line = h == 1.0 ? 1 : 4;
    EXPECT_EQ(f.sharp_edges.size(), 12 * per_line);
    ASSERT_EQ(f.corners.size(), 8u);
    ASSERT_EQ(f.polylines.size(), 12u);
    for (const FeaturePolyline& line : f.polylines)
    {
      EXPECT_FALSE(line.closed);
      EXPECT_EQ(line.vertices.size(), per_line + 1);
    }
    for (std::uint32_t c : f.corners)
    {
      EXPECT_EQ(f.valence[c], 3u);
      const Vec3& p = cube.points[c];
      for (double x : { p.x, p.y, p.z })
      {
        EXPECT_TRUE(x == 0 || x == 1);
      }
    }
    EXPECT_TRUE(f.border_edges.empty());
    expect_consistent_polylines(f);
    // Lines leave the corners in ascending order: the first from the lowest corner.
    EXPECT_EQ(f.polylines.front().vertices.front(), f.corners.front());
    EXPECT_EQ(cube.points, copy.points);
    EXPECT_EQ(cube.triangles, copy.triangles);
  }
}

TEST(Features, InconsistentlyOrientedFaceGivesNoFalseCrease)
{
  TriangleMesh cube = make_box(1, 1, 1, 0.5);
  std::swap(cube.triangles[5][0], cube.triangles[5][1]);
  const FeatureSet f = detect_features(cube);
  EXPECT_EQ(f.sharp_edges.size(), 24u);
  EXPECT_EQ(f.corners.size(), 8u);
  EXPECT_EQ(f.polylines.size(), 12u);
}

TEST(Features, CappedCylinderHasTwoClosedCircles)
{
  const int nu = 32;
  const TriangleMesh cyl = capped_revolution({ { 1, 0 }, { 1, 0.5 }, { 1, 1 } }, nu);
  const FeatureSet f = detect_features(cyl);
  EXPECT_EQ(f.sharp_edges.size(), 2u * nu);
  EXPECT_TRUE(f.corners.empty());
  ASSERT_EQ(f.polylines.size(), 2u);
  for (const FeaturePolyline& line : f.polylines)
  {
    EXPECT_TRUE(line.closed);
    EXPECT_EQ(line.vertices.size(), nu + 1u);
  }
  // Loops start at their lowest vertex: the bottom ring is 0..nu-1, the top one above it.
  EXPECT_EQ(f.polylines[0].vertices.front(), 0u);
  EXPECT_EQ(f.polylines[0].vertices[1], 1u);
  EXPECT_EQ(f.polylines[1].vertices.front(), 2u * nu);
  expect_consistent_polylines(f);
}

TEST(Features, ALineTurningSharperThanTheAngleHasCorners)
{
  // A flat capped cone (radius 1, height 0.5, 8 sides): the rim is sharp (base against
  // sides), the sides meet at about 20 deg, and the rim turns by 45 deg at each vertex.
  const TriangleMesh cone = capped_revolution({ { 1, 0 }, { 0.5, 0.25 }, { 1e-3, 0.5 } }, 8);
  FeatureParams p;
  p.feature_angle_deg = 40;
  const FeatureSet f = detect_features(cone, p);
  EXPECT_EQ(f.sharp_edges.size(), 8u);
  EXPECT_EQ(f.corners.size(), 8u);
  EXPECT_EQ(f.polylines.size(), 8u);
  expect_consistent_polylines(f);
  // At 50 deg the rim (turn 45) is one loop without corners.
  p.feature_angle_deg = 50;
  const FeatureSet g = detect_features(cone, p);
  EXPECT_EQ(g.sharp_edges.size(), 8u);
  EXPECT_TRUE(g.corners.empty());
  ASSERT_EQ(g.polylines.size(), 1u);
  EXPECT_TRUE(g.polylines[0].closed);
}

TEST(Features, BorderEdgesAreReportedApart)
{
  // An open box (the cube without its top): the top rim is a border; the four vertical
  // edges end there, so the top corners have feature valence 1.
  TriangleMesh box = make_box(1, 1, 1, 1);
  std::vector<Triangle> kept;
  for (std::size_t f = 0; f < box.n_faces(); ++f)
  {
    if (face_normal(box, f).z < 0.5)
    {
      kept.push_back(box.triangles[f]);
    }
  }
  box.triangles = kept;
  const FeatureSet f = detect_features(box);
  EXPECT_EQ(f.border_edges.size(), 4u);
  EXPECT_EQ(f.sharp_edges.size(), 8u);
  EXPECT_EQ(f.corners.size(), 8u);
  EXPECT_EQ(f.polylines.size(), 8u);
  expect_consistent_polylines(f);

  const FeatureSet grid = detect_features(make_grid(4));
  EXPECT_EQ(grid.border_edges.size(), 16u);
  EXPECT_TRUE(grid.sharp_edges.empty());
}

TEST(Features, DegenerateFacesMakeNoFalseCreases)
{
  // A flat square in a tilted plane, its diagonal split by a zero-area triangle whose
  // normal is rounding noise.
  const Vec3 u = normalized(Vec3{ 1, 0.3, 0.7 }), v = normalized(cross(u, Vec3{ 0.2, 1, 0.1 }));
  TriangleMesh m;
  m.points = { u * 0, u * 1.3, u * 1.3 + v * 0.7, v * 0.7, (u * 1.3 + v * 0.7) * (1.0 / 3) };
  m.triangles = { { 0, 1, 2 }, { 0, 2, 4 }, { 0, 4, 3 }, { 4, 2, 3 } };
  const FeatureSet f = detect_features(m);
  EXPECT_TRUE(f.sharp_edges.empty());
  EXPECT_EQ(f.border_edges.size(), 4u);
  // A face with a repeated corner neither.
  m.triangles.push_back({ 0, 1, 1 });
  EXPECT_TRUE(detect_features(m).sharp_edges.empty());
}

TEST(Features, AngleZeroTurnsDetectionOff)
{
  FeatureParams p;
  p.feature_angle_deg = 0;
  const FeatureSet f = detect_features(make_box(1, 1, 1, 0.5), p);
  EXPECT_TRUE(f.sharp_edges.empty());
  EXPECT_TRUE(f.corners.empty());
  EXPECT_TRUE(f.polylines.empty());
}

TEST(Features, BadInputThrows)
{
  const TriangleMesh good = make_box(1, 1, 1, 0.5);
  EXPECT_THROW(detect_features(TriangleMesh{}), InvalidInput);
  TriangleMesh bad_index = good;
  bad_index.triangles[0][1] = static_cast<std::uint32_t>(good.n_vertices());
  EXPECT_THROW(detect_features(bad_index), InvalidInput);
  TriangleMesh nan_point = good;
  nan_point.points[3].x = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(detect_features(nan_point), InvalidInput);
  for (double a : { -1.0, 181.0, std::numeric_limits<double>::quiet_NaN() })
  {
    FeatureParams p;
    p.feature_angle_deg = a;
    EXPECT_THROW(detect_features(good, p), InvalidInput);
    MetricsParams mp;
    mp.feature_angle_deg = a;
    EXPECT_THROW(evaluate_remesh(good, good, mp), InvalidInput);
  }
}

TEST(FeatureDistance, AMeshAgainstItselfIsZero)
{
  const TriangleMesh cube = make_box(1, 1, 1, 0.25);
  const RemeshMetrics m = evaluate_remesh(cube, cube);
  EXPECT_EQ(m.n_feature_edges, 48u);
  EXPECT_LT(m.feature_distance.max, 1e-12);
  EXPECT_LT(m.feature_distance.mean, 1e-12);
  EXPECT_NEAR(m.feature_distance.sampled_area, 12.0, 1e-12); // the lines' length
}

TEST(FeatureDistance, NoFeatureEdgesGiveZero)
{
  const TriangleMesh s = make_icosphere(3), w = make_icosphere(2);
  const RemeshMetrics m = evaluate_remesh(w, s);
  EXPECT_EQ(m.n_feature_edges, 0u);
  EXPECT_EQ(m.feature_distance.mean, 0.0);
  EXPECT_EQ(m.feature_distance.max, 0.0);
  MetricsParams off;
  off.feature_angle_deg = 0;
  const TriangleMesh cube = make_box(1, 1, 1, 1);
  const RemeshMetrics c = evaluate_remesh(chamfered_cube(0.1), cube, off);
  EXPECT_EQ(c.n_feature_edges, 0u);
  EXPECT_EQ(c.feature_distance.max, 0.0);
}

TEST(FeatureDistance, ChamferedEdgeMatchesTheClosedForm)
{
  // Every point of the chamfered edge is d / sqrt(2) from the chamfer plane; the four
  // edges that end on it leave the result over their last d, where the distance grows
  // linearly to d / sqrt(2): mean over the 12 unit edges (d + 2 d^2) / (12 sqrt(2)). The
  // midpoint rule is exact on the linear parts; on the one sub-segment of length h with
  // the kink of each of these four edges it errs by at most slope * h^2 / 8.
  const double d = 0.1, diag = std::sqrt(3.0);
  const TriangleMesh w = chamfered_cube(d);
  for (const TriangleMesh& s : { make_box(1, 1, 1, 1), make_box(1, 1, 1, 0.25) })
  {
    MetricsParams p;
    p.samples_per_face = 1000;
    const RemeshMetrics m = evaluate_remesh(w, s, p);
    EXPECT_EQ(m.n_feature_edges, s.n_faces() == 12 ? 12u : 48u);
    EXPECT_NEAR(m.feature_distance.max, d / std::sqrt(2.0) / diag, 1e-12);
    // Sub-segments per unit length: ceil(L sqrt(T / A)), L the edge's length.
    const double t = p.samples_per_face * static_cast<double>(std::max(s.n_faces(), w.n_faces()));
    const double edge = s.n_faces() == 12 ? 1.0 : 0.25;
    const double h = edge / std::ceil(edge * std::sqrt(t / 6.0));
    const double bound = 4 * h * h / (8 * std::sqrt(2.0)) / 12 / diag;
    EXPECT_NEAR(
      m.feature_distance.mean, (d + 2 * d * d) / (12 * std::sqrt(2.0)) / diag, bound + 1e-15);
    EXPECT_LE(m.feature_distance.mean, m.feature_distance.rms);
  }
}

TEST(FeatureDistance, BitIdenticalAcrossThreadCounts)
{
  const TriangleMesh s = make_box(1, 1, 1, 0.1), w = chamfered_cube(0.2);
  MetricsParams one, four;
  one.threads = 1;
  four.threads = 4;
  const RemeshMetrics a = evaluate_remesh(w, s, one), b = evaluate_remesh(w, s, four);
  EXPECT_EQ(a.feature_distance.mean, b.feature_distance.mean);
  EXPECT_EQ(a.feature_distance.max, b.feature_distance.max);
  EXPECT_EQ(a.feature_distance.n_samples, b.feature_distance.n_samples);
}

TEST(FeatureThinning, CornersCloserThanTheSpacingKeepTheHighestValence)
{
  // The 12-triangle cube's corners are 1, sqrt 2 or sqrt 3 apart (all of valence 3: by
  // index). Spacing 1 (radius 0.5): all kept. Spacing 2.1 (radius 1.05): a tetrahedron of
  // corners sqrt 2 apart. Spacing 3 (radius 1.5): a corner and its antipode. Spacing 4: one.
  const TriangleMesh cube = make_box(1, 1, 1, 1);
  const FeatureSet f = detect_features(cube);
  ASSERT_EQ(f.corners.size(), 8u);
  const auto kept = [&](double h)
  { return thin_corners(cube, f, std::vector<double>(cube.n_vertices(), h), 0.5); };
  EXPECT_EQ(kept(1.0), f.corners);
  EXPECT_EQ(kept(2.1).size(), 4u);
  const std::vector<std::uint32_t> two = kept(3.0);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_NEAR(distance(cube.points[two[0]], cube.points[two[1]]), std::sqrt(3.0), 1e-12);
  ASSERT_EQ(kept(4.0).size(), 1u);
  EXPECT_EQ(kept(4.0)[0], f.corners[0]);
}

TEST(FeatureThinning, TheShorterOfTwoCloseLinesGoesButNotWhereTheyMeet)
{
  // A cube: its 12 lines meet at the corners only, so none is dropped at any spacing (the
  // edges of two lines are near each other only around the corner they share).
  const TriangleMesh cube = make_box(1, 1, 1, 0.25);
  const FeatureSet f = detect_features(cube);
  EXPECT_EQ(
    thin_feature_lines(cube, f, std::vector<double>(cube.n_vertices(), 0.4), 0.5), f.sharp_edges);
  // A thin slab 1 x 1 x 0.02: the 4 creases of the top face are 0.02 from the 4 of the
  // bottom face; at spacing 0.1 (0.05 apart counts as close) each pair keeps one line.
  const TriangleMesh slab = make_box(1, 1, 0.02, 0.02);
  const FeatureSet s = detect_features(slab);
  const std::vector<MeshEdge> kept =
    thin_feature_lines(slab, s, std::vector<double>(slab.n_vertices(), 0.1), 0.5);
  double top = 0, bottom = 0;
  for (const MeshEdge& e : kept)
  {
    const Vec3 &a = slab.points[e[0]], &b = slab.points[e[1]];
    const bool vertical = std::abs(a.z - b.z) > 1e-12;
    if (!vertical)
    {
      (a.z > 0.01 ? top : bottom) += distance(a, b);
    }
  }
  EXPECT_LT(kept.size(), s.sharp_edges.size());
  // One side keeps (nearly) all its length, the other only what is near the corners.
  EXPECT_GT(std::max(top, bottom), 3.9);
  EXPECT_LT(std::min(top, bottom), 1.0);
  // At a spacing finer than the thickness nothing goes.
  EXPECT_EQ(
    thin_feature_lines(slab, s, std::vector<double>(slab.n_vertices(), 0.01), 0.5), s.sharp_edges);
}

TEST(FeatureThinning, ALineCutByTheThinningEndsHalfASpacingFromTheOther)
{
  // Line A along the x axis (x from -2 to 12, unit edges); line B above it at x = 0 .. 10,
  // at height 1 and then coming down to 0.2 (heights 1 1 1 0.8 0.6 0.45 0.2 0.2 0.2 0.2 0.2).
  // At spacing 1 and factor 0.3, B's edges whose midpoints are under 0.3 from A go (the last
  // four); the cut end (6, 0.2) is 0.2 from A, so it goes back to (5, 0.45) with an end factor
  // of 0.3 (or less), and to (4, 0.6), the first vertex at least 0.5 from A, with 0.5.
  TriangleMesh m;
  FeatureSet f;
  FeaturePolyline a, b;
  for (int i = -2; i <= 12; ++i)
  {
    a.vertices.push_back(static_cast<std::uint32_t>(m.points.size()));
    m.points.push_back({ double(i), 0, 0 });
  }
  const double height[] = { 1, 1, 1, 0.8, 0.6, 0.45, 0.2, 0.2, 0.2, 0.2, 0.2 };
  for (int i = 0; i <= 10; ++i)
  {
    b.vertices.push_back(static_cast<std::uint32_t>(m.points.size()));
    m.points.push_back({ double(i), height[i], 0 });
  }
  f.polylines = { a, b };
  const std::vector<double> spacing(m.n_vertices(), 1.0);
  const auto kept_of_b = [&](double end_factor)
  {
    std::size_t n = 0;
    for (const MeshEdge& e : thin_feature_lines(m, f, spacing, 0.3, end_factor))
    {
      n += e[0] >= 15 ? 1 : 0; // B's vertices are 15 .. 25
    }
    return n;
  };
  EXPECT_EQ(kept_of_b(0.0), 5u);
  EXPECT_EQ(kept_of_b(0.3), 5u);
  EXPECT_EQ(kept_of_b(0.5), 4u);
  // A, the longer, is kept whole.
  std::size_t n_a = 0;
  for (const MeshEdge& e : thin_feature_lines(m, f, spacing, 0.3, 0.5))
  {
    n_a += e[1] < 15 ? 1 : 0;
  }
  EXPECT_EQ(n_a, 14u);
}

TEST(FeatureThinning, KnotsAreTheBendsThatTheSpacingResolves)
{
  // A 12-sided prism: its rims are two closed lines turning by 30 degrees at each of their
  // 12 vertices (edges 2 sin 15 = 0.518 long, the rims 1 apart), no corner (30 < 40). A bend
  // is a knot when the bends next to it are at least 2/3 of the spacing away.
  const int nu = 12;
  const TriangleMesh prism = capped_revolution({ { 1, 0 }, { 1, 0.5 }, { 1, 1 } }, nu);
  const FeatureSet f = detect_features(prism);
  ASSERT_TRUE(f.corners.empty());
  ASSERT_EQ(f.polylines.size(), 2u);
  const auto knots = [&](double h, double min_turn)
  {
    return add_line_knots(
      prism, f, std::vector<double>(prism.n_vertices(), h), 2.0 / 3.0, min_turn);
  };
  // Spacing 0.3 (radius 0.2): every bend is a knot, the bottom ring 0..11, the top 24..35.
  const std::vector<std::uint32_t> all = knots(0.3, 1.0);
  ASSERT_EQ(all.size(), 2u * nu);
  EXPECT_EQ(all.front(), 0u);
  EXPECT_EQ(all.back(), 3u * nu - 1);
  // A line that turns by less than the turn asked for has none.
  EXPECT_TRUE(knots(0.3, 31.0).empty());
  // Spacing 1 (radius 2/3): the bends are 0.518 apart, finer than the radius: they are the
  // arc's own sampling, and none is a knot. At 0.77 (radius 0.513) all are again.
  EXPECT_TRUE(knots(1.0, 1.0).empty());
  EXPECT_EQ(knots(0.77, 1.0).size(), 2u * nu);
}

TEST(FeatureThinning, StraightLinesHaveNoKnotsAndCornersAreNotKnots)
{
  // A cube meshed at a quarter: its 12 lines run straight through 3 vertices each, and a
  // knot near a corner is dropped for it (the cube's corners are not returned).
  const TriangleMesh cube = make_box(1, 1, 1, 0.25);
  const FeatureSet f = detect_features(cube);
  ASSERT_EQ(f.corners.size(), 8u);
  EXPECT_TRUE(
    add_line_knots(cube, f, std::vector<double>(cube.n_vertices(), 0.1), 2.0 / 3.0, 0.0).empty());
}
