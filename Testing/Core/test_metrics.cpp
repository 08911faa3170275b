// Remesh metrics (DESIGN §9.1): triangle quality against closed forms, sampled distances
// against analytic values and an independent brute-force reference, determinism, topology.
#include "kcvt/errors.h"
#include "kcvt/metrics.h"
#include "kcvt/primitives.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

using namespace kcvt;

namespace
{

constexpr double kPi = 3.14159265358979323846;

TriangleMesh translated(TriangleMesh m, const Vec3& t)
{
  for (Vec3& p : m.points)
  {
    p += t;
  }
  return m;
}

Vec3 closest_point_on_segment(const Vec3& p, const Vec3& a, const Vec3& b)
{
  const Vec3 ab = b - a;
  const double l2 = squared_norm(ab);
  return l2 > 0 ? a + ab * std::clamp(dot(p - a, ab) / l2, 0.0, 1.0) : a;
}

// Closest point on triangle abc to p: the projection on the plane if it falls inside,
// else the closest of the three edges (a different method from the library's).
Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
  const Vec3 n = cross(b - a, c - a);
  const double nn = squared_norm(n);
  if (nn > 0)
  {
    const Vec3 q = p - n * (dot(p - a, n) / nn);
    if (dot(cross(b - a, q - a), n) >= 0 && dot(cross(c - b, q - b), n) >= 0 &&
      dot(cross(a - c, q - c), n) >= 0)
    {
      return q;
    }
  }
  Vec3 best = closest_point_on_segment(p, a, b);
  for (const Vec3& q : { closest_point_on_segment(p, b, c), closest_point_on_segment(p, c, a) })
  {
    if (squared_distance(p, q) < squared_distance(p, best))
    {
      best = q;
    }
  }
  return best;
}

// Exact distance from p to the surface `coarse`, brute force over its faces. Only faces whose
// centroid lies within `prune` of p are tried; prune >= d(p) + (largest corner-to-centroid
// distance) keeps every face that can hold the closest point.
double brute_force_distance(const Vec3& p,
  const TriangleMesh& coarse,
  const std::vector<Vec3>& centroids,
  double prune)
{
  double best = std::numeric_limits<double>::max();
  for (std::size_t f = 0; f < coarse.n_faces(); ++f)
  {
    if (squared_distance(p, centroids[f]) > prune * prune)
      continue;
    const Vec3 q =
      closest_point_on_triangle(p, coarse.corner(f, 0), coarse.corner(f, 1), coarse.corner(f, 2));
    best = std::min(best, distance(p, q));
  }
  return best;
}

// Largest distance from the origin to the plane of a face: 1 - min_f h_f bounds the distance
// of any point of the unit ball's shell to the inscribed polyhedron (support-function bound)
// and is reached on the unit sphere at the normal of the face with the smallest h_f (its
// circumcentre lies inside the face for the near-equilateral icosphere faces).
double min_face_plane_height(const TriangleMesh& m)
{
  double h = std::numeric_limits<double>::max();
  for (std::size_t f = 0; f < m.n_faces(); ++f)
  {
    h = std::min(h, std::abs(dot(face_normal(m, f), m.corner(f, 0))));
  }
  return h;
}

} // namespace

TEST(TriangleQuality, EquilateralRightIsoscelesDegenerate)
{
  const Vec3 o{ 0, 0, 0 }, x{ 1, 0, 0 }, y{ 0, 1, 0 };
  EXPECT_NEAR(triangle_quality(o, x, { 0.5, std::sqrt(3.0) / 2, 0 }), 1.0, 1e-14);
  // Right isosceles, legs 1: Q = 6/sqrt(3) * r / h, r = area / s.
  const double area = 0.5, s = (2 + std::sqrt(2.0)) / 2, h = std::sqrt(2.0);
  const double q_right = 6 / std::sqrt(3.0) * (area / s) / h;
  EXPECT_NEAR(triangle_quality(o, x, y), q_right, 1e-14);
  // Invariant under scaling, rotation, translation and corner order.
  EXPECT_NEAR(triangle_quality({ 5, 5, 5 }, { 5, 5, 8 }, { 5, 8, 5 }), q_right, 1e-14);
  EXPECT_NEAR(triangle_quality(y, o, x), q_right, 1e-14);
  EXPECT_EQ(triangle_quality(o, x, { 2, 0, 0 }), 0.0); // collinear
  EXPECT_EQ(triangle_quality(o, x, x), 0.0);           // repeated corner
  EXPECT_EQ(triangle_quality(o, o, o), 0.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(triangle_quality(o, x, { nan, 0, 0 }), 0.0);
}

TEST(TriangleQuality, MinAngle)
{
  const Vec3 o{ 0, 0, 0 }, x{ 1, 0, 0 }, y{ 0, 1, 0 };
  EXPECT_NEAR(triangle_min_angle_deg(o, x, { 0.5, std::sqrt(3.0) / 2, 0 }), 60.0, 1e-12);
  EXPECT_NEAR(triangle_min_angle_deg(o, x, y), 45.0, 1e-12);
  EXPECT_NEAR(triangle_min_angle_deg(o, { std::sqrt(3.0), 0, 0 }, y), 30.0, 1e-12);
  EXPECT_NEAR(
    triangle_min_angle_deg(o, { 1e3, 0, 0 }, { 0, 1, 0 }), std::atan(1e-3) * 180 / kPi, 1e-9);
  EXPECT_EQ(triangle_min_angle_deg(o, x, { 2, 0, 0 }), 0.0);
  EXPECT_EQ(triangle_min_angle_deg(o, x, x), 0.0);
}

// triangle_min_angle_deg() takes one atan2 where the smallest angle is certain: the same
// bits as the smallest of the three atan2, on random, near-isosceles, near-equilateral,
// needle, cap and collinear triangles.
TEST(TriangleQuality, MinAngleIsTheSmallestOfTheThreeAtan2)
{
  const auto three = [](const Vec3& a, const Vec3& b, const Vec3& c)
  {
    const Vec3 ab = b - a, bc = c - b, ca = a - c;
    const auto angle = [](const Vec3& u, const Vec3& v)
    { return std::atan2(norm(cross(u, v)), dot(u, v)); };
    const double m = std::min({ angle(ab, -ca), angle(bc, -ab), angle(ca, -bc) });
    return std::isfinite(m) ? m * (180.0 / kPi) : 0.0; // as util/constants.h
  };
  std::uint64_t state = 12345;
  const auto next = [&state]
  {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) / 9007199254740992.0 - 0.5;
  };
  int n = 0;
  for (int i = 0; i < 20000; ++i)
  {
    const Vec3 a{ next(), next(), next() }, b{ next(), next(), next() };
    const double t = next(), e = std::pow(10.0, -15.0 * (next() + 0.5));
    const Vec3 mid = 0.5 * (a + b), along = b - a, off{ next(), next(), next() };
    const Vec3 cs[] = { Vec3{ next(), next(), next() },
      mid + e * off,           // cap
      a + t * along + e * off, // needle / cap
      mid + 0.8660254037844386 * norm(along) * normalized(cross(along, off)) + e * off,
      a + (0.5 + e) * along + 0.5 * norm(along) * normalized(cross(along, off)),
      a + e * along,
      a + t * along }; // collinear
    for (const Vec3& c : cs)
    {
      const double got = triangle_min_angle_deg(a, b, c), expected = three(a, b, c);
      ASSERT_TRUE(std::memcmp(&got, &expected, sizeof got) == 0)
        << got << " " << expected << " at " << i;
      ++n;
    }
  }
  EXPECT_EQ(n, 7 * 20000);
}

TEST(RemeshMetrics, GridQualityAndDegenerateFacesCount)
{
  // make_grid splits squares into two right isosceles triangles.
  TriangleMesh grid = make_grid(6);
  const double q_right = triangle_quality({ 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 });
  RemeshMetrics m = evaluate_remesh(grid, grid, {});
  EXPECT_NEAR(m.q_min, q_right, 1e-12);
  EXPECT_NEAR(m.q_ave, q_right, 1e-12);
  EXPECT_NEAR(m.theta_min_deg, 45.0, 1e-9);
  EXPECT_NEAR(m.theta_min_ave_deg, 45.0, 1e-9);
  ASSERT_EQ(m.face_quality.size(), grid.n_faces());
  ASSERT_EQ(m.face_min_angle_deg.size(), grid.n_faces());

  const std::size_t n = grid.n_faces();
  grid.triangles.push_back({ 0, 1, 1 }); // degenerate: gives 0 and counts in the averages
  m = evaluate_remesh(grid, make_grid(6), {});
  EXPECT_EQ(m.q_min, 0.0);
  EXPECT_EQ(m.theta_min_deg, 0.0);
  EXPECT_NEAR(m.q_ave, q_right * n / (n + 1.0), 1e-12);
  EXPECT_NEAR(m.theta_min_ave_deg, 45.0 * n / (n + 1.0), 1e-9);
  EXPECT_EQ(m.face_quality.back(), 0.0);
}

TEST(RemeshMetrics, IdenticalMeshesHaveZeroDistance)
{
  const TriangleMesh t = make_torus(1, 0.3, 24, 12);
  const RemeshMetrics m = evaluate_remesh(t, t, {});
  EXPECT_TRUE(m.homeomorphic);
  EXPECT_LT(m.reference_to_result.max, 1e-12);
  EXPECT_LT(m.result_to_reference.max, 1e-12);
  EXPECT_LE(m.reference_to_result.mean, m.reference_to_result.max);
  EXPECT_GT(m.reference_to_result.n_samples, 10 * t.n_faces());

  // Unreferenced points are not sampled, get NaN, and do not enter diag(bbox(S)).
  TriangleMesh w = t, s = t;
  w.points.push_back({ 100, 0, 0 });
  s.points.push_back({ -100, 0, 0 });
  const RemeshMetrics u = evaluate_remesh(w, s, {});
  EXPECT_EQ(u.reference_diagonal, m.reference_diagonal);
  EXPECT_LT(u.reference_to_result.max, 1e-12);
  EXPECT_LT(u.result_to_reference.max, 1e-12);
  EXPECT_TRUE(std::isnan(u.result_vertex_distance.back()));
  EXPECT_TRUE(std::isnan(u.reference_vertex_distance.back()));
  EXPECT_EQ(u.reference_to_result.n_samples, m.reference_to_result.n_samples);
}

TEST(RemeshMetrics, TranslatedGridGivesOffsetOverDiagonal)
{
  const TriangleMesh s = make_grid(8);
  const double d = 0.05;
  const RemeshMetrics m = evaluate_remesh(translated(s, { 0, 0, d }), s, {});
  const double expected = d / std::sqrt(2.0); // diag(bbox(S)) of the unit square
  EXPECT_NEAR(m.reference_diagonal, std::sqrt(2.0), 1e-14);
  for (const DistanceStats& st : { m.reference_to_result, m.result_to_reference })
  {
    EXPECT_NEAR(st.mean, expected, 1e-12);
    EXPECT_NEAR(st.rms, expected, 1e-12);
    EXPECT_NEAR(st.max, expected, 1e-12);
    EXPECT_NEAR(st.sampled_area, 1.0, 1e-12); // absolute, the square's area
  }
  ASSERT_EQ(m.reference_vertex_distance.size(), s.n_vertices());
  ASSERT_EQ(m.result_vertex_distance.size(), s.n_vertices());
  for (std::size_t v = 0; v < s.n_vertices(); ++v)
  {
    EXPECT_NEAR(m.reference_vertex_distance[v], expected, 1e-12);
    EXPECT_NEAR(m.result_vertex_distance[v], expected, 1e-12);
  }
  EXPECT_TRUE(m.homeomorphic);
}

TEST(RemeshMetrics, BorderVerticesOffTheReferenceBorder)
{
  const TriangleMesh s = make_grid(8); // the unit square, (i / 8, j / 8, 0)
  const double diagonal = std::sqrt(2.0);
  const RemeshMetrics same = evaluate_remesh(s, s, {});
  EXPECT_EQ(same.n_border_vertices_off, 0u);
  EXPECT_EQ(same.border_distance_max, 0.0);

  // The middle vertex of the bottom row moved inland by 0.03: one vertex off, by 0.03.
  TriangleMesh w = s;
  const std::size_t v = 4;
  ASSERT_EQ(w.points[v][1], 0.0);
  ASSERT_EQ(w.points[v][0], 0.5);
  w.points[v][1] = 0.03;
  const RemeshMetrics inland = evaluate_remesh(w, s, {});
  EXPECT_EQ(inland.n_border_vertices_off, 1u);
  EXPECT_NEAR(inland.border_distance_max, 0.03 / diagonal, 1e-14);

  // Lifted by d: all 32 border vertices are d away.
  const RemeshMetrics lifted = evaluate_remesh(translated(s, { 0, 0, 0.05 }), s, {});
  EXPECT_EQ(lifted.n_border_vertices_off, 32u);
  EXPECT_NEAR(lifted.border_distance_max, 0.05 / diagonal, 1e-14);

  // A closed result has no border vertex; an open result of a closed reference has all of
  // its border vertices off.
  const TriangleMesh torus = make_torus(1, 0.3, 24, 12);
  const RemeshMetrics closed = evaluate_remesh(torus, s, {});
  EXPECT_EQ(closed.n_border_vertices_off, 0u);
  EXPECT_EQ(closed.border_distance_max, 0.0);
  const RemeshMetrics open = evaluate_remesh(s, torus, {});
  EXPECT_EQ(open.n_border_vertices_off, 32u);
}

TEST(RemeshMetrics, SampleCountsFollowTheMetroScheme)
{
  const TriangleMesh g = make_grid(5); // 50 equal faces, 36 vertices, 85 edges
  // 9 samples per face requested: k = 3 exactly, so 9 per face (no rounding up to 16).
  const DistanceStats st = one_way_distance(g, g, 9 * g.n_faces(), 1);
  EXPECT_EQ(st.n_face_samples, 9 * g.n_faces());
  // Edge samples: floor(L * sqrt(T/A)), L*sqrt(T/A) = 3*sqrt(2) on the 60 axis edges.
  EXPECT_GE(st.n_samples, 36 + 9 * g.n_faces() + 60 * 4);
  // A single sample per face at least, whatever the target.
  EXPECT_EQ(one_way_distance(g, g, 1, 1).n_face_samples, g.n_faces());
}

TEST(RemeshMetrics, MeanIsAreaWeighted)
{
  // `from`: the unit square, with very unequal faces (x -> x^2 warp). `to`: the plane z = x.
  // Distance from (x, y, 0) is x / sqrt(2): a linear function, integrated exactly by the
  // sub-triangle centroid rule, so mean = 1 / (2 sqrt 2) whatever the faces; a plain
  // average over samples would lean to x = 0 where the faces are small.
  TriangleMesh from = make_grid(10);
  for (Vec3& p : from.points)
  {
    p.x = p.x * p.x;
  }
  TriangleMesh to;
  to.points = { { -1, -1, -1 }, { 2, -1, 2 }, { 2, 2, 2 }, { -1, 2, -1 } };
  to.triangles = { { 0, 1, 2 }, { 0, 2, 3 } };
  const DistanceStats st = one_way_distance(from, to, 2000, 0);
  EXPECT_NEAR(st.mean, 0.5 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(st.rms, std::sqrt(1.0 / 3.0) / std::sqrt(2.0), 1e-3);
  EXPECT_NEAR(st.max, 1 / std::sqrt(2.0), 1e-12); // at the x = 1 vertices
  EXPECT_NEAR(st.sampled_area, 1.0, 1e-12);
}

// Fine sphere S (icosphere level 6, vertices on the unit sphere) against coarse inscribed
// icospheres W (levels 2 and 3).
// S -> W: reference = exact distances by brute force from an independent 3-point (edge
//   midpoints) quadrature of every fine face, plus the fine vertices for the max; the max is
//   also bounded by the analytic 1 - min_f h_f.
// W -> S: the fine mesh lies in the shell h_fine <= |x| <= 1 and encloses the origin, so for
//   x on W: 1 - |x| - eps <= d(x, S) <= 1 - |x|, eps = 1 - h_fine. The reference integrates
//   1 - |x| over W with a fine 3-point rule; the max of 1 - |x| is 1 - min_f h_f of W.
TEST(RemeshMetrics, InscribedIcosphereMatchesReference)
{
  const TriangleMesh fine = make_icosphere(6);
  const double eps = 1 - min_face_plane_height(fine);
  for (int level : { 2, 3 })
  {
    SCOPED_TRACE(level);
    const TriangleMesh coarse = make_icosphere(level);
    MetricsParams params;
    params.samples_per_face = 2; // plenty for a smooth distance field, and fast
    const RemeshMetrics m = evaluate_remesh(coarse, fine, params);
    const double diag = m.reference_diagonal;
    EXPECT_NEAR(diag, 2 * std::sqrt(3.0), 1e-12); // (+-1, 0, 0) etc. are fine vertices
    const double gap = 1 - min_face_plane_height(coarse);

    // S -> W reference.
    std::vector<Vec3> centroids(coarse.n_faces());
    for (std::size_t f = 0; f < coarse.n_faces(); ++f)
    {
      centroids[f] = (coarse.corner(f, 0) + coarse.corner(f, 1) + coarse.corner(f, 2)) / 3.0;
    }
    double corner_to_centroid = 0;
    for (std::size_t f = 0; f < coarse.n_faces(); ++f)
    {
      for (int k = 0; k < 3; ++k)
      {
        corner_to_centroid =
          std::max(corner_to_centroid, distance(coarse.corner(f, k), centroids[f]));
      }
    }
    // Every point of S is within `gap` of W (the bound above), so this prune is safe.
    const double prune = gap + corner_to_centroid + 1e-9;
    double sum_w = 0, sum_wd = 0, ref_max = 0;
    for (std::size_t f = 0; f < fine.n_faces(); ++f)
    {
      const double w = face_area(fine, f) / 3;
      for (int k = 0; k < 3; ++k)
      {
        const Vec3 mid = (fine.corner(f, k) + fine.corner(f, (k + 1) % 3)) * 0.5;
        const double d = brute_force_distance(mid, coarse, centroids, prune);
        sum_w += w;
        sum_wd += w * d;
        ref_max = std::max(ref_max, d);
      }
    }
    for (const Vec3& p : fine.points)
    {
      ref_max = std::max(ref_max, brute_force_distance(p, coarse, centroids, prune));
    }
    const double ref_mean = sum_wd / sum_w;
    const DistanceStats& sw = m.reference_to_result;
    // Measured: mean within 0.02 %, max equal (both reach it at a fine vertex).
    EXPECT_NEAR(sw.mean * diag, ref_mean, 0.005 * ref_mean);
    EXPECT_NEAR(sw.max * diag, ref_max, 0.005 * ref_max);
    // Analytic bracket: the fine point on the normal of W's flattest face is at radius
    // >= 1 - eps, so gap - eps <= sup d <= gap.
    EXPECT_GE(sw.max * diag, (gap - eps) * 0.98);
    EXPECT_LE(sw.max * diag, gap + 1e-12);
    EXPECT_GE(sw.rms, sw.mean);
    EXPECT_LE(sw.rms, sw.max);

    // W -> S reference: integral of 1 - |x| over W, 3-point rule on 16^2 sub-triangles.
    double a_sum = 0, a_int = 0;
    const int n = 16;
    for (std::size_t f = 0; f < coarse.n_faces(); ++f)
    {
      const Vec3 a = coarse.corner(f, 0), ab = coarse.corner(f, 1) - a,
                 ac = coarse.corner(f, 2) - a;
      const double w = face_area(coarse, f) / (n * n) / 3;
      auto at = [&](double u, double v) { return 1 - norm(a + ab * (u / n) + ac * (v / n)); };
      for (int i = 0; i < n; ++i)
      {
        for (int j = 0; i + j < n; ++j)
        {
          a_sum += 3 * w;
          a_int += w * (at(i + 0.5, j) + at(i, j + 0.5) + at(i + 0.5, j + 0.5));
          if (i + j + 1 < n)
          {
            a_sum += 3 * w;
            a_int += w * (at(i + 1, j + 0.5) + at(i + 0.5, j + 1) + at(i + 0.5, j + 0.5));
          }
        }
      }
    }
    const double ws_ref = a_int / a_sum;
    const DistanceStats& ws = m.result_to_reference;
    EXPECT_GE(ws.mean * diag, (ws_ref - eps) * 0.98);
    EXPECT_LE(ws.mean * diag, ws_ref * 1.02);
    EXPECT_GE(ws.max * diag, (gap - eps) * 0.98);
    EXPECT_LE(ws.max * diag, gap + 1e-12);
    EXPECT_NEAR(ws.sampled_area, surface_area(coarse), 1e-9);
  }
}

TEST(RemeshMetrics, DegenerateTargetTrianglesAreTheirEdges)
{
  // `to`: a collinear triangle covering the x-axis segment [0, 2], and one with a repeated
  // corner. `from`: a triangle in the plane y = 0.3, x in [0.5, 1.5], |z| <= 0.2, so
  // d = sqrt(0.09 + z^2), max at the corners with |z| = 0.2.
  TriangleMesh to;
  to.points = { { 0, 0, 0 }, { 2, 0, 0 }, { 1, 0, 0 } };
  to.triangles = { { 0, 1, 2 }, { 0, 1, 1 } };
  TriangleMesh from;
  from.points = { { 0.5, 0.3, -0.2 }, { 1.5, 0.3, -0.2 }, { 1.0, 0.3, 0.2 } };
  from.triangles = { { 0, 1, 2 } };
  const DistanceStats st = one_way_distance(from, to, 500, 1);
  EXPECT_NEAR(st.max, std::sqrt(0.13), 1e-14);
  EXPECT_GT(st.mean, 0.3);
  EXPECT_LT(st.mean, std::sqrt(0.13));
  EXPECT_GE(st.rms, st.mean);
}

TEST(RemeshMetrics, BitIdenticalAcrossThreadCounts)
{
  const TriangleMesh s = make_torus(1, 0.3, 60, 30);
  const TriangleMesh w = make_torus(1.02, 0.29, 23, 11);
  MetricsParams p;
  p.samples_per_face = 3;
  p.threads = 1;
  const RemeshMetrics m1 = evaluate_remesh(w, s, p);
  for (int threads : { 2 })
  {
    p.threads = threads;
    const RemeshMetrics mt = evaluate_remesh(w, s, p);
    for (int dir = 0; dir < 2; ++dir)
    {
      const DistanceStats& a = dir ? m1.result_to_reference : m1.reference_to_result;
      const DistanceStats& b = dir ? mt.result_to_reference : mt.reference_to_result;
      EXPECT_EQ(a.mean, b.mean);
      EXPECT_EQ(a.rms, b.rms);
      EXPECT_EQ(a.max, b.max);
      EXPECT_EQ(a.n_samples, b.n_samples);
      EXPECT_GT(a.max, 0.0);
    }
    EXPECT_EQ(m1.q_ave, mt.q_ave);
    EXPECT_EQ(m1.theta_min_ave_deg, mt.theta_min_ave_deg);
    EXPECT_EQ(m1.face_quality, mt.face_quality);
  }
  EXPECT_EQ(one_way_distance(s, w, 50000, 1).mean, one_way_distance(s, w, 50000, 2).mean);
}

TEST(RemeshMetrics, HomeomorphicField)
{
  const TriangleMesh torus = make_torus(1, 0.3, 20, 10);
  const TriangleMesh sphere = make_icosphere(2);
  MetricsParams p;
  p.samples_per_face = 1;
  EXPECT_TRUE(evaluate_remesh(torus, torus, p).homeomorphic);
  EXPECT_TRUE(evaluate_remesh(make_torus(1, 0.3, 13, 7), torus, p).homeomorphic);
  const RemeshMetrics m = evaluate_remesh(sphere, torus, p);
  EXPECT_FALSE(m.homeomorphic);
  EXPECT_EQ(m.result_topology.euler_characteristic, 2);
  EXPECT_EQ(m.reference_topology.euler_characteristic, 0);
  EXPECT_FALSE(evaluate_remesh(torus, sphere, p).homeomorphic);
}

TEST(RemeshMetrics, BadInputThrows)
{
  const TriangleMesh good = make_icosphere(1);
  EXPECT_THROW(evaluate_remesh(TriangleMesh{}, good), InvalidInput);
  EXPECT_THROW(evaluate_remesh(good, TriangleMesh{}), InvalidInput);
  TriangleMesh bad_index = good;
  bad_index.triangles[0][1] = static_cast<std::uint32_t>(good.n_vertices());
  EXPECT_THROW(evaluate_remesh(bad_index, good), InvalidInput);
  TriangleMesh nan_point = good;
  nan_point.points[3].y = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(evaluate_remesh(good, nan_point), InvalidInput);
  EXPECT_THROW(one_way_distance(good, TriangleMesh{}, 100), InvalidInput);
  EXPECT_THROW(one_way_distance(nan_point, good, 100), InvalidInput);
  for (double spf : { 0.0,
         -1.0,
         std::numeric_limits<double>::quiet_NaN(),
         std::numeric_limits<double>::infinity() })
  {
    MetricsParams p;
    p.samples_per_face = spf;
    EXPECT_THROW(evaluate_remesh(good, good, p), InvalidInput);
  }
}

TEST(RemeshMetrics, ProgressIsMonotoneAndAborts)
{
  const TriangleMesh s = make_icosphere(3);
  const TriangleMesh w = make_icosphere(2);
  MetricsParams p;
  std::vector<double> fractions;
  p.progress = [&](double f, const std::string&)
  {
    fractions.push_back(f);
    return true;
  };
  evaluate_remesh(w, s, p);
  ASSERT_GT(fractions.size(), 4u);
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
  EXPECT_EQ(fractions.front(), 0.0);
  EXPECT_DOUBLE_EQ(fractions.back(), 1.0);

  int calls = 0;
  p.progress = [&](double, const std::string&) { return ++calls < 5; };
  EXPECT_THROW(evaluate_remesh(w, s, p), Aborted);
  EXPECT_EQ(calls, 5);
}
