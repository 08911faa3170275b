// The clean-up of the dual's triangles against S's normals (DESIGN §20.8): a pair of
// triangles folded onto each other is flipped apart, and a vertex dragged across its fan
// is moved back, on a flat S whose normal is +z. These use the private kernels of
// Core/src/stitching directly.
#include "stitching/stitch_detail.h"
#include "stitching/surface_normals.h"

#include "kcvt/metrics.h"
#include "kcvt/primitives.h"
#include "kcvt/topology.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

using namespace kcvt;
using namespace kcvt::stitch_detail;

namespace
{

// S: a 4 x 4 square at z = 0, centred at the origin.
TriangleMesh flat_surface()
{
  TriangleMesh s = make_grid(8, 4.0);
  for (Vec3& p : s.points)
  {
    p = p - Vec3{ 2.0, 2.0, 0.0 };
  }
  return s;
}

// flat_surface()'s grid edges on y = 0 as a feature line (8 edges, -2 <= x <= 2).
detail::BorderChains line_y0(const TriangleMesh& s)
{
  detail::ChainInput input;
  input.border = false;
  for (std::uint32_t v = 0; v < s.n_vertices(); ++v)
  {
    for (std::uint32_t w = v + 1; w < s.n_vertices(); ++w)
    {
      const Vec3 &p = s.points[v], &q = s.points[w];
      if (p.y == 0 && q.y == 0 && std::fabs(q.x - p.x) < 0.51)
      {
        input.feature_edges.push_back({ v, w });
      }
    }
  }
  EXPECT_EQ(input.feature_edges.size(), 8u);
  return detail::BorderChains(s, input);
}

// Faces of one kind and label 0 on these points, as an assembly.
Assembly assembly_of(std::vector<Vec3> points,
  const std::vector<Triangle>& faces,
  StitchFaceKind kind)
{
  Assembly a;
  a.points = std::move(points);
  for (const Triangle& t : faces)
  {
    a.add_face(t, 0, kind);
  }
  a.vertex_piece.assign(a.points.size(), 0);
  return a;
}

// A mesh as an assembly of piece faces of one label.
Assembly as_assembly(const TriangleMesh& m)
{
  Assembly a;
  a.points = m.points;
  for (const Triangle& t : m.triangles)
  {
    a.add_face(t, 0, StitchFaceKind::Piece);
  }
  a.vertex_piece.assign(a.points.size(), 0);
  return a;
}

int inverted_faces(const Assembly& a)
{
  int n = 0;
  for (const Triangle& t : a.triangles)
  {
    const Vec3 &p = a.points[t[0]], &q = a.points[t[1]], &r = a.points[t[2]];
    n += cross(q - p, r - p).z < 0 ? 1 : 0;
  }
  return n;
}

// Two triangles on edge (a, b) with their third corners on the same side of it: the second
// faces -z, folded onto the first.
Assembly folded_pair()
{
  Assembly a;
  a.points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0.5, 1, 0 }, { 0.5, 0.3, 0 } };
  a.add_face({ 0, 1, 2 }, 0, StitchFaceKind::Piece);
  a.add_face({ 1, 0, 3 }, 0, StitchFaceKind::Piece);
  a.vertex_piece.assign(4, 0);
  return a;
}

// A fan of six Strip faces around points[0] (its neighbours 1..6 counter-clockwise).
Assembly hexagon_fan(std::vector<Vec3> points)
{
  Assembly a;
  a.points = std::move(points);
  for (std::uint32_t k = 0; k < 6; ++k)
  {
    a.add_face({ 0, 1 + k, 1 + (k + 1) % 6 }, 0, StitchFaceKind::Strip);
  }
  a.vertex_piece.assign(a.points.size(), 0);
  return a;
}

// The smallest measure(a, b, c) over the triangles of m.
template <class Measure>
double worst(const Assembly& m, Measure measure)
{
  double w = std::numeric_limits<double>::infinity();
  for (const Triangle& t : m.triangles)
  {
    w = std::min(w, measure(m.points[t[0]], m.points[t[1]], m.points[t[2]]));
  }
  return w;
}

} // namespace

TEST(DualCleanUp, SurfaceNormalIsTheNearestTrianglesNormal)
{
  const TriangleMesh s = flat_surface();
  const SurfaceNormals normals(s);
  const Vec3 n = normals.at({ 0.3, -0.2, 0.7 });
  EXPECT_NEAR(std::abs(n.z), 1.0, 1e-12);
  EXPECT_NEAR(n.x, 0.0, 1e-12);
  EXPECT_NEAR(n.y, 0.0, 1e-12);
}

TEST(DualCleanUp, FoldedPairIsFlippedApartOnlyAgainstS)
{
  const TriangleMesh s = flat_surface();
  const SurfaceNormals normals(s);
  ASSERT_GT(normals.at({ 0, 0, 0 }).z, 0); // make_grid's faces face +z
  const StitchParams params;

  // The pair's own mean normal is meaningless (the normals cancel): no flip without S.
  Assembly alone = folded_pair();
  EXPECT_EQ(flip_stitch_edges(alone, params), 0u);
  EXPECT_EQ(inverted_faces(alone), 1);

  Assembly against_s = folded_pair();
  EXPECT_EQ(flip_stitch_edges(against_s, params, &normals), 1u);
  EXPECT_EQ(inverted_faces(against_s), 0);
  ASSERT_EQ(against_s.triangles.size(), 2u);
  // The new edge joins the two third corners; V, E and F are unchanged.
  for (const Triangle& t : against_s.triangles)
  {
    EXPECT_TRUE((t[0] == 2 || t[1] == 2 || t[2] == 2) && (t[0] == 3 || t[1] == 3 || t[2] == 3));
  }
}

TEST(DualCleanUp, VertexDraggedAcrossItsFanIsUntangled)
{
  const TriangleMesh s = flat_surface();
  const SurfaceNormals normals(s);
  // A hexagon fan around vertex 0, with vertex 0 dragged outside the hexagon: the fan
  // triangles on the far side face -z.
  Assembly a;
  a.points.push_back({ 1.3, 0.1, 0 });
  for (int k = 0; k < 6; ++k)
  {
    const double t = k * M_PI / 3.0;
    a.points.push_back({ std::cos(t), std::sin(t), 0 });
  }
  for (std::uint32_t k = 0; k < 6; ++k)
  {
    a.add_face({ 0, 1 + k, 1 + (k + 1) % 6 }, 0, StitchFaceKind::Strip);
  }
  a.vertex_piece.assign(a.points.size(), 0);
  ASSERT_GT(inverted_faces(a), 0);

  // Without S's normals the relaxation only accepts moves that raise the worst angle and
  // turn no face by 60 degrees: the tangle stays.
  Assembly alone = a;
  relax_stitch_vertices(alone, s, 3);
  EXPECT_GT(inverted_faces(alone), 0);

  relax_stitch_vertices(a, s, 3, nullptr, &normals);
  EXPECT_EQ(inverted_faces(a), 0);
  EXPECT_LT(norm(a.points[0]), 0.2); // near the hexagon's centre, on S
  EXPECT_NEAR(a.points[0].z, 0.0, 1e-12);
}

TEST(DualCleanUp, RefusedLaplacianStepIsRetriedShorter)
{
  // A star-shaped fan whose neighbours' centroid (0.45, -0.117) lies where the fan's worst
  // angle drops from 9.1 to 3.5 degrees: the whole step is refused. In the dual's clean-up
  // (with S's normals) half of it raises the worst angle to 12.4 degrees, and is taken.
  const TriangleMesh s = flat_surface();
  Assembly a = hexagon_fan({ { -0.3, 0.3, 0 },
    { 1.8, 0.2, 0 },
    { 1.5, 0.5, 0 },
    { -1.4, 0.7, 0 },
    { -0.8, -1.5, 0 },
    { 0.8, -0.5, 0 },
    { 0.8, -0.1, 0 } });
  const auto worst_angle = [](const Assembly& m) { return worst(m, triangle_min_angle_deg); };
  ASSERT_NEAR(worst_angle(a), 9.07, 0.01);
  // The stitcher's relaxation (no S normals) keeps its single step: the vertex stays.
  Assembly alone = a;
  relax_stitch_vertices(alone, s, 1);
  EXPECT_EQ(alone.points[0], a.points[0]);
  const SurfaceNormals normals(s);
  relax_stitch_vertices(a, s, 1, nullptr, &normals);
  EXPECT_NEAR(worst_angle(a), 12.40, 0.01);
  EXPECT_NEAR(a.points[0].x, -0.3 + 0.5 * (0.45 + 0.3), 1e-12); // half way to the centroid
  EXPECT_NEAR(a.points[0].z, 0.0, 1e-12);
  EXPECT_EQ(inverted_faces(a), 0);
}

TEST(DualCleanUp, PoorFanMovesToItsBestWorstQuality)
{
  // A hexagon fan with its vertex at its neighbours' centroid: the Laplacian target is the
  // vertex itself, and its worst Q is 0.151. The best worst Q over a 0.005 grid of positions
  // is 0.493, at (0.105, 0.675) (computed aside): the pattern search of optimize_poor_fans
  // gets there.
  const TriangleMesh s = flat_surface();
  Assembly a = hexagon_fan({ {},
    { 1.3, 0.1, 0 },
    { 0.6, 0.9, 0 },
    { 0.6, 1.3, 0 },
    { -0.1, 1.0, 0 },
    { -0.7, 0.1, 0 },
    { 0.7, -1.2, 0 } });
  for (std::uint32_t k = 1; k <= 6; ++k)
  {
    a.points[0] = a.points[0] + a.points[k] / 6.0;
  }
  const auto worst_q = [](const Assembly& m) { return worst(m, triangle_quality); };
  ASSERT_NEAR(worst_q(a), 0.151, 0.001);
  const SurfaceNormals normals(s);
  Assembly relaxed = a;
  relax_stitch_vertices(relaxed, s, 3, nullptr, &normals);
  EXPECT_NEAR(norm(relaxed.points[0] - a.points[0]), 0.0, 1e-12); // the centroid already
  // Locked (on a crease), it stays.
  Assembly locked = a;
  locked.locked.assign(a.points.size(), 0);
  locked.locked[0] = Assembly::kOnLine;
  EXPECT_EQ(optimize_poor_fans(locked, normals), 0u);
  EXPECT_EQ(locked.points, a.points);
  EXPECT_GE(optimize_poor_fans(a, normals), 1u);
  EXPECT_GT(worst_q(a), 0.48);
  EXPECT_LT(worst_q(a), 0.4930 + 0.005); // the grid's best, give or take its spacing
  EXPECT_NEAR(a.points[0].x, 0.105, 0.03);
  EXPECT_NEAR(a.points[0].y, 0.675, 0.03);
  EXPECT_NEAR(a.points[0].z, 0.0, 1e-12); // on S
  EXPECT_EQ(inverted_faces(a), 0);
  for (std::size_t k = 1; k < a.points.size(); ++k)
  {
    EXPECT_EQ(a.points[k], relaxed.points[k]); // only poor fans' free vertices move: the
  }                                            // neighbours are on the fan's border
}

TEST(DualCleanUp, PoorFanOnALineSlidesAlongIt)
{
  // S's line y = 0 (its grid edges as a feature line), and a vertex on it at x = 0.7 between
  // its line neighbours (-1, 0) and (1, 0) in a hexagon fan: worst Q 0.41. It slides along
  // the line to the fan's best worst Q, at x = 0 by symmetry (Q 0.99), and stays on it.
  const TriangleMesh s = flat_surface();
  const detail::BorderChains lines = line_y0(s);
  Assembly a = hexagon_fan({ { 0.7, 0, 0 },
    { 1, 0, 0 },
    { 0.5, 0.9, 0 },
    { -0.5, 0.9, 0 },
    { -1, 0, 0 },
    { -0.5, -0.9, 0 },
    { 0.5, -0.9, 0 } });
  a.locked.assign(a.points.size(), 0);
  a.locked[0] = a.locked[1] = a.locked[4] = Assembly::kOnLine;
  a.line_edges = { detail::edge_key(0, 1), detail::edge_key(0, 4) };
  const auto worst_q = [](const Assembly& m) { return worst(m, triangle_quality); };
  ASSERT_NEAR(worst_q(a), 0.41, 0.01);
  const SurfaceNormals normals(s);
  Assembly without = a; // without the lines it is a locked vertex: it stays
  EXPECT_EQ(optimize_poor_fans(without, normals), 0u);
  EXPECT_EQ(without.points, a.points);
  EXPECT_GE(optimize_poor_fans(a, normals, &lines), 1u);
  EXPECT_NEAR(a.points[0].x, 0.0, 0.02);
  EXPECT_EQ(a.points[0].y, 0.0); // exactly on the line
  EXPECT_EQ(a.points[0].z, 0.0);
  EXPECT_GT(worst_q(a), 0.97);
}

TEST(DualCleanUp, SplitsReachTheCountAndKeepTheTopology)
{
  // A coarse torus as the dual, a fine one as S: 25 splits give 25 vertices more, on S,
  // with the same components, loops and Euler characteristic.
  const TriangleMesh s = make_torus(1.0, 0.4, 96, 48);
  const TriangleMesh coarse = make_torus(1.0, 0.4, 12, 6);
  Assembly a = as_assembly(coarse);
  const std::size_t v0 = a.points.size(), f0 = a.triangles.size();
  EXPECT_EQ(split_long_edges(a, SurfaceNormals(s), 25), 25u);
  EXPECT_EQ(a.points.size(), v0 + 25);
  EXPECT_EQ(a.triangles.size(), f0 + 50);
  const TopologyReport before = analyse_topology(coarse);
  const TopologyReport after = analyse_topology(TriangleMesh{ a.points, a.triangles });
  EXPECT_TRUE(homeomorphic(after, before));
  EXPECT_TRUE(after.is_manifold());
  for (std::size_t v = v0; v < a.points.size(); ++v)
  {
    // On the torus of S (up to its own chordal error), not on the coarse chord.
    const Vec3& p = a.points[v];
    const double rho = std::hypot(p.x, p.y) - 1.0;
    EXPECT_NEAR(std::hypot(rho, p.z), 0.4, 2e-3);
  }

  const TriangleMesh grid = make_grid(2, 1.0);
  Assembly g = as_assembly(grid);
  // On a 2 x 2 grid every vertex but the centre is on the border: no edge qualifies.
  EXPECT_EQ(split_long_edges(g, SurfaceNormals(grid), 5), 0u);
}

TEST(DualCleanUp, BorderNeedlesCollapseOntoTheBorder)
{
  // A 4 x 4 grid whose border vertex (0.25, 0) is dragged to 0.002 from the corner: its
  // triangles are needles with a border edge. Only the dual's clean-up (at_border) collapses
  // them, and the border vertices stay where they were, on the square's border.
  const TriangleMesh grid = make_grid(4, 1.0);
  Assembly a = as_assembly(grid);
  std::uint32_t moved = kNone;
  for (std::uint32_t v = 0; v < a.points.size(); ++v)
  {
    if (std::abs(a.points[v].x - 0.25) < 1e-12 && std::abs(a.points[v].y) < 1e-12)
    {
      moved = v;
    }
  }
  ASSERT_NE(moved, kNone);
  a.points[moved].x = 0.002;
  const StitchParams params;
  Assembly stitcher = a;
  EXPECT_EQ(collapse_needles(stitcher, params), 0u);

  const TopologyReport before = analyse_topology(TriangleMesh{ a.points, a.triangles });
  EXPECT_GT(collapse_needles(a, params, true), 0u);
  EXPECT_LT(a.points.size(), grid.points.size());
  const TopologyReport after = analyse_topology(TriangleMesh{ a.points, a.triangles });
  EXPECT_TRUE(homeomorphic(after, before));
  for (const Vec3& p : a.points)
  {
    const bool on_border = std::abs(p.x) < 1e-12 || std::abs(p.y) < 1e-12 ||
      std::abs(p.x - 1.0) < 1e-12 || std::abs(p.y - 1.0) < 1e-12;
    const bool inner_grid_point = std::abs(p.x * 4 - std::round(p.x * 4)) < 1e-12 &&
      std::abs(p.y * 4 - std::round(p.y * 4)) < 1e-12;
    EXPECT_TRUE(on_border || inner_grid_point) << p.x << " " << p.y;
  }
}

namespace
{

// A straight line A B C D E (y = 0, A and E corners, B and D on the line, C of kind
// \p middle), real triangles above it to T, one below the chord A E to U, and between the
// chord and the line three triangles with their corners in a row (Q 0, no normal), as a
// thin edge thinned to one line leaves them: (A, C, B), (A, D, C), (A, E, D).
Assembly line_under_caps(std::uint8_t middle)
{
  Assembly a = assembly_of({ { -1, 0, 0 },
                             { -0.5, 0, 0 },
                             { 0, 0, 0 },
                             { 0.5, 0, 0 },
                             { 1, 0, 0 },
                             { 0, 1, 0 },
                             { 0, -1, 0 } },
    { { 0, 1, 5 },
      { 1, 2, 5 },
      { 2, 3, 5 },
      { 3, 4, 5 },
      { 0, 2, 1 },
      { 0, 3, 2 },
      { 0, 4, 3 },
      { 4, 0, 6 } },
    StitchFaceKind::Strip);
  a.locked = {
    Assembly::kCorner, Assembly::kOnLine, middle, Assembly::kOnLine, Assembly::kCorner, 0, 0
  };
  a.line_edges = {
    detail::edge_key(0, 1), detail::edge_key(1, 2), detail::edge_key(2, 3), detail::edge_key(3, 4)
  };
  return a;
}

} // namespace

TEST(DualCleanUp, FlatTrianglesAlongALineCollapse)
{
  // line_under_caps(): each flat triangle has its obtuse corner on the line, a cap to
  // collapse, which a worst-Q rule never takes while another flat triangle stays around.
  Assembly a = line_under_caps(Assembly::kOnLine);
  ASSERT_EQ(worst(a, triangle_quality), 0.0);
  const TopologyReport before = analyse_topology(TriangleMesh{ a.points, a.triangles });
  std::size_t collapses = 0;
  for (std::size_t n = 1; n > 0;)
  {
    n = collapse_needles(a, StitchParams{}, true, true);
    collapses += n;
  }
  EXPECT_EQ(collapses, 3u); // B, C and D, each into a neighbour on the line
  EXPECT_EQ(a.triangles.size(), 2u);
  EXPECT_GT(worst(a, triangle_quality), 0.5);
  EXPECT_TRUE(homeomorphic(analyse_topology(TriangleMesh{ a.points, a.triangles }), before));
  for (const Vec3& p : a.points)
  {
    EXPECT_TRUE(p.y != 0 || std::abs(p.x) == 1.0); // only the corners are left on the line
  }
}

TEST(DualCleanUp, KnotsMergeAsLineVerticesDoAndCornersStay)
{
  // line_under_caps() with its middle vertex C a knot (a bend of S's line, DESIGN §23.10) or
  // a corner. A knot goes as a vertex on the line does (the caps collapse, only the corners A
  // and E are left on the line); a corner stays.
  for (const std::uint8_t middle : { Assembly::kKnot, Assembly::kCorner })
  {
    Assembly a = line_under_caps(middle);
    EXPECT_TRUE(a.is_fixed(2));
    EXPECT_EQ(a.is_corner(2), middle == Assembly::kCorner);
    for (std::size_t n = 1; n > 0;)
    {
      n = collapse_needles(a, StitchParams{}, true, true);
    }
    const bool c_left = std::any_of(a.points.begin(),
      a.points.end(),
      [](const Vec3& p) {
        return p == Vec3{ 0, 0, 0 };
      });
    EXPECT_EQ(c_left, middle == Assembly::kCorner);
    if (middle == Assembly::kKnot)
    {
      EXPECT_EQ(a.triangles.size(), 2u);
    }
  }
}

TEST(DualCleanUp, VertexOnANeighbourIsRelaxedApart)
{
  // A regular hexagon fan whose vertex sits exactly on its first neighbour (two seeds
  // projected onto one vertex of S do that): two faces of zero area, with no orientation
  // to keep. The relaxation moves the vertex to the centre; before, the "turn" of a zero
  // normal refused every move.
  const TriangleMesh s = flat_surface();
  std::vector<Vec3> p{ { 1, 0, 0 } };
  for (int k = 0; k < 6; ++k)
  {
    const double a = M_PI / 3 * k;
    p.push_back({ std::cos(a), std::sin(a), 0 });
  }
  Assembly a = hexagon_fan(p);
  ASSERT_EQ(worst(a, triangle_quality), 0.0);
  const SurfaceNormals normals(s);
  relax_stitch_vertices(a, s, 1, nullptr, &normals);
  EXPECT_NEAR(a.points[0].x, 0.0, 1e-12);
  EXPECT_NEAR(a.points[0].y, 0.0, 1e-12);
  EXPECT_GT(worst(a, triangle_quality), 0.99);
  EXPECT_EQ(inverted_faces(a), 0);
}

TEST(DualCleanUp, TwoCornersAtOnePointMerge)
{
  // A disk around two corners (locked as corners of the lines): vertices 0 and 1, whose fans
  // are 2 3 4 and 4 5 2, and the two faces on edge (0, 1). At one point they are one corner
  // of S twice (seeds of two pieces inserted onto it): the edge has length 0, its faces no
  // area. Apart, they are two corners, which a collapse never merges.
  for (const double gap : { 0.0, 0.01 })
  {
    Assembly a;
    a.points = {
      { 0, 0, 0 }, { gap, -gap, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { -1, 0, 0 }, { 0, -1, 0 }
    };
    for (const Triangle& t : std::vector<Triangle>{
           { 0, 2, 3 }, { 0, 3, 4 }, { 0, 4, 1 }, { 1, 4, 5 }, { 1, 5, 2 }, { 1, 2, 0 } })
    {
      a.add_face(t, 0, StitchFaceKind::Strip);
    }
    a.vertex_piece.assign(a.points.size(), 0);
    a.locked = { Assembly::kCorner, Assembly::kCorner, 0, 0, 0, 0 };
    const TopologyReport before = analyse_topology(TriangleMesh{ a.points, a.triangles });
    const std::size_t collapses = collapse_needles(a, StitchParams{}, true, true);
    if (gap == 0.0)
    {
      EXPECT_EQ(collapses, 1u);
      EXPECT_EQ(a.points.size(), 5u);
      EXPECT_EQ(a.triangles.size(), 4u);
      EXPECT_GT(worst(a, triangle_quality), 0.5); // no face of zero area is left
      EXPECT_TRUE(homeomorphic(analyse_topology(TriangleMesh{ a.points, a.triangles }), before));
    }
    else
    {
      EXPECT_EQ(collapses, 0u);
      EXPECT_EQ(a.points.size(), 6u);
    }
  }
}

namespace
{

// A cap (a, b, x) = (0, 1, 2) on edge (-1, 0)-(1, 0), x 0.25 above its midpoint (Q 0.21),
// across from a good triangle (1, 0, 3), inside a ring of 7 border vertices: a, b, x and y
// are interior.
Assembly cap_in_a_ring()
{
  return assembly_of({ { -1, 0, 0 },
                       { 1, 0, 0 },
                       { 0, 0.25, 0 },
                       { 0, -1.2, 0 },
                       { -1.9, 0, 0 },
                       { 1.9, 0, 0 },
                       { 0, 1.9, 0 },
                       { -1.8, 1.5, 0 },
                       { 1.8, 1.5, 0 },
                       { -1.8, -1.8, 0 },
                       { 1.8, -1.8, 0 } },
    { { 0, 1, 2 },
      { 1, 0, 3 },
      { 2, 1, 8 },
      { 2, 8, 6 },
      { 2, 6, 7 },
      { 2, 7, 0 },
      { 0, 7, 4 },
      { 0, 4, 9 },
      { 0, 9, 3 },
      { 3, 9, 10 },
      { 1, 3, 10 },
      { 1, 10, 5 },
      { 1, 5, 8 } },
    StitchFaceKind::Piece);
}

} // namespace

TEST(DualCleanUp, PoorTrianglesSplitWhereTheHalvesAreBetter)
{
  // The cap's long edge, split at its midpoint (0, 0), leaves right triangles (Q 0.37) and
  // the same smallest angle; with the edge on S's line y = 0 the new vertex is a line vertex
  // and the line's edge is two. Without the lines a line edge stays whole (it cannot be
  // split off its line).
  const TriangleMesh s = flat_surface();
  const detail::BorderChains lines = line_y0(s);
  const SurfaceNormals normals(s);
  const auto worst_q = [](const Assembly& m) { return worst(m, triangle_quality); };
  for (const bool on_line : { false, true })
  {
    Assembly a = cap_in_a_ring();
    if (on_line)
    {
      a.locked.assign(a.points.size(), 0);
      a.locked[0] = a.locked[1] = Assembly::kOnLine;
      a.line_edges = { detail::edge_key(0, 1) };
      Assembly without = a;
      EXPECT_EQ(split_poor_triangles(without, normals, detail::BorderChains(), 1), 0u);
    }
    const TopologyReport before = analyse_topology(TriangleMesh{ a.points, a.triangles });
    const double q0 = worst_q(a);
    const double angle0 = worst(a, triangle_min_angle_deg);
    ASSERT_NEAR(q0, 0.213, 0.001);
    EXPECT_EQ(split_poor_triangles(a, normals, lines, 1), 1u);
    ASSERT_EQ(a.points.size(), 12u);
    EXPECT_EQ(a.triangles.size(), 15u);
    EXPECT_EQ(a.points[11], (Vec3{ 0, 0, 0 }));
    EXPECT_GT(worst_q(a), q0);
    EXPECT_GE(worst(a, triangle_min_angle_deg), angle0 - 1e-9);
    int halves = 0;
    for (const Triangle& t : a.triangles)
    {
      if (std::find(t.begin(), t.end(), 11u) != t.end())
      {
        ++halves;
        EXPECT_GT(triangle_quality(a.points[t[0]], a.points[t[1]], a.points[t[2]]), 0.36);
      }
    }
    EXPECT_EQ(halves, 4);
    EXPECT_TRUE(homeomorphic(analyse_topology(TriangleMesh{ a.points, a.triangles }), before));
    if (on_line)
    {
      EXPECT_EQ(a.locked[11], Assembly::kOnLine);
      EXPECT_FALSE(a.is_line_edge(0, 1));
      EXPECT_TRUE(a.is_line_edge(0, 11));
      EXPECT_TRUE(a.is_line_edge(11, 1));
    }
  }
}

TEST(DualCleanUp, NotchOfTheBorderIsFilled)
{
  // S: the 4 x 4 square. W: a 4 x 4 grid of it whose bottom middle vertex (0, -2) is pulled
  // 0.6 inland: W's border runs from (-1, -2) in to it and back out to (1, -2). The face
  // of the three makes it an inner vertex, and W's border is S's again; the topology is
  // the same. With (-1, -2) pulled inland too there is no notch (its border neighbours are
  // not both on S's border).
  const TriangleMesh s = flat_surface();
  const detail::BorderChains border(s, std::vector<std::array<std::uint32_t, 2>>{});
  const SurfaceNormals normals(s);
  TriangleMesh grid = make_grid(4, 4.0);
  for (Vec3& p : grid.points)
  {
    p = p - Vec3{ 2.0, 2.0, 0.0 };
  }
  const auto vertex_at = [&](double x, double y)
  {
    const auto it = std::find(grid.points.begin(), grid.points.end(), Vec3{ x, y, 0 });
    return static_cast<std::uint32_t>(it - grid.points.begin());
  };
  const std::uint32_t m = vertex_at(0, -2), left = vertex_at(-1, -2);
  ASSERT_LT(m, grid.points.size());
  ASSERT_LT(left, grid.points.size());
  grid.points[m].y = -1.4;
  Assembly a = as_assembly(grid);
  const TopologyReport before = analyse_topology(grid);
  EXPECT_EQ(fill_border_notches(border, normals, a), 1u);
  ASSERT_EQ(a.triangles.size(), grid.triangles.size() + 1);
  const TriangleMesh after{ a.points, a.triangles };
  EXPECT_TRUE(homeomorphic(analyse_topology(after), before));
  EXPECT_TRUE(analyse_topology(after).is_manifold());
  const MeshBorder mb = mesh_border(a.triangles, a.points.size());
  EXPECT_FALSE(mb.on(m));
  for (std::uint32_t v = 0; v < a.points.size(); ++v)
  {
    if (mb.on(v))
    {
      const Vec3& p = a.points[v];
      EXPECT_EQ(std::max(std::fabs(p.x), std::fabs(p.y)), 2.0) << v;
    }
  }
  EXPECT_EQ(fill_border_notches(border, normals, a), 0u); // filled once

  Assembly two = as_assembly(grid);
  two.points[left].y = -1.5;
  EXPECT_EQ(fill_border_notches(border, normals, two), 0u);
}

// SurfaceNormals skips the projections that cannot win and computes the node test's radius
// once (DESIGN §20.9): it must give CGAL's own answers bit for bit, ties included. A box
// (axis-aligned faces: closest points on shared edges and corners, exact ties between the
// triangles around them) and a torus, queried on a lattice that passes through S's
// vertices, edges and faces and off it on both sides.
TEST(DualCleanUp, SurfaceQueriesAreCgalsOwn)
{
  for (const TriangleMesh& s : { make_box(2.0, 1.0, 0.5, 0.25), make_torus(1.0, 0.3, 24, 12) })
  {
    const SurfaceNormals normals(s);
    const SurfaceNormals::Tree& tree = normals.tree();
    int n = 0;
    // Twice: the second pass gets the answers SurfaceNormals keeps (its cache), closest
    // points first, after normals asked first.
    for (int pass = 0; pass < 2; ++pass)
    {
      for (int i = -12; i <= 12; ++i)
      {
        for (int j = -12; j <= 12; ++j)
        {
          for (int k = -6; k <= 6; ++k)
          {
            const Vec3 q{ 0.125 * i, 0.0625 * j, 0.0625 * k };
            const auto hit = tree.closest_point_and_primitive(detail::to_cgal(q));
            const detail::CgalTriangle& t = *hit.second;
            const auto c = CGAL::cross_product(t[1] - t[0], t[2] - t[0]);
            const Vec3 expected = normalized(Vec3{ c.x(), c.y(), c.z() });
            const auto p = tree.closest_point(detail::to_cgal(q));
            const Vec3 closest = pass == 0 ? Vec3{} : normals.closest_point(q);
            const Vec3 got = normals.at(q);
            const Vec3 closest_after = normals.closest_point(q);
            ASSERT_TRUE(pass == 0 ||
              (closest.x == closest_after.x && closest.y == closest_after.y &&
                closest.z == closest_after.z));
            ASSERT_TRUE(got.x == expected.x && got.y == expected.y && got.z == expected.z)
              << "at " << q.x << " " << q.y << " " << q.z;
            ASSERT_TRUE(
              closest_after.x == p.x() && closest_after.y == p.y() && closest_after.z == p.z())
              << "closest to " << q.x << " " << q.y << " " << q.z;
            ++n;
          }
        }
      }
    }
    EXPECT_EQ(n, 2 * 25 * 25 * 13);
  }
}
