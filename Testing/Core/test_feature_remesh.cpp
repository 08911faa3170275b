// Issue 12, item 2 (DESIGN §23): kappa-CVT keeps the input's sharp creases. Every corner of
// a cube is an output vertex and its edges are output edges (the distance from the input's
// creases to the result is rounding); a capped cylinder keeps its two rims as closed lines of
// vertices; a chamfer 0.4 spacings wide keeps both its creases; a sphere has no crease and gives
// the same mesh as with the creases off; and with FeatureAngle 0 (the paper's behaviour) the
// creases are rounded off again.
#include "kcvt/density.h"
#include "kcvt/errors.h"
#include "kcvt/metrics.h"
#include "kcvt/names.h"
#include "kcvt/primitives.h"
#include "kcvt/remesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

using namespace kcvt;

namespace
{

RemeshResult remesh_at(const TriangleMesh& s, std::size_t n, double feature_angle)
{
  RemeshParams p;
  p.n_samples = n;
  p.threads = 2;
  p.feature_angle_deg = feature_angle;
  return remesh(s, p);
}

RemeshMetrics measure(const TriangleMesh& w, const TriangleMesh& s)
{
  MetricsParams mp;
  mp.threads = 2;
  return evaluate_remesh(w, s, mp);
}

double nearest_vertex(const TriangleMesh& w, const Vec3& p)
{
  double best = std::numeric_limits<double>::max();
  for (const Vec3& q : w.points)
  {
    best = std::min(best, distance(p, q));
  }
  return best;
}

// A closed prism of height 1 around z over a polygon around the origin (\p profile, counter-
// clockwise): rings of the profile's points at the given heights, and caps made of concentric
// rings, the profile scaled down (so that no cap is a fan of slivers).
TriangleMesh capped_prism(const std::vector<std::array<double, 2>>& profile, int n_side, int n_cap)
{
  TriangleMesh m;
  const int nu = static_cast<int>(profile.size());
  std::vector<std::vector<std::uint32_t>> rings; // bottom centre .. side .. top centre
  const auto ring = [&](double r, double z)
  {
    std::vector<std::uint32_t> ids;
    for (const std::array<double, 2>& q : profile)
    {
      ids.push_back(static_cast<std::uint32_t>(m.points.size()));
      m.points.push_back({ r * q[0], r * q[1], z });
    }
    rings.push_back(ids);
  };
  for (int k = 1; k <= n_cap; ++k)
  {
    ring(double(k) / n_cap, 0.0);
  }
  for (int k = 1; k < n_side; ++k)
  {
    ring(1.0, double(k) / n_side);
  }
  for (int k = n_cap; k >= 1; --k)
  {
    ring(double(k) / n_cap, 1.0);
  }
  const auto quads = [&](const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b)
  {
    for (int i = 0; i < nu; ++i)
    {
      const int j = (i + 1) % nu;
      m.triangles.push_back({ a[i], a[j], b[j] });
      m.triangles.push_back({ a[i], b[j], b[i] });
    }
  };
  for (std::size_t r = 0; r + 1 < rings.size(); ++r)
  {
    quads(rings[r], rings[r + 1]);
  }
  // The centres: fans of the innermost rings (bottom facing -z, top facing +z).
  for (double z : { 0.0, 1.0 })
  {
    const auto c = static_cast<std::uint32_t>(m.points.size());
    m.points.push_back({ 0, 0, z });
    const std::vector<std::uint32_t>& inner = z == 0 ? rings.front() : rings.back();
    for (int i = 0; i < nu; ++i)
    {
      const int j = (i + 1) % nu;
      if (z == 0)
      {
        m.triangles.push_back({ c, inner[j], inner[i] });
      }
      else
      {
        m.triangles.push_back({ c, inner[i], inner[j] });
      }
    }
  }
  return m;
}

// A closed cylinder of radius 1 and height 1 around z, nu points per ring.
TriangleMesh capped_cylinder(int nu, int n_side, int n_cap)
{
  std::vector<std::array<double, 2>> circle;
  for (int i = 0; i < nu; ++i)
  {
    const double t = 2 * M_PI * i / nu;
    circle.push_back({ std::cos(t), std::sin(t) });
  }
  return capped_prism(circle, n_side, n_cap);
}

// The square [-1, 1]^2 with its corner (1, 1) cut at 45 degrees, the cut \p width wide (the
// distance between the two creases it makes), its sides in pieces of about \p step.
std::vector<std::array<double, 2>> chamfered_square(double width, double step)
{
  const double c = width / std::sqrt(2.0);
  const std::vector<std::array<double, 2>> corners = {
    { -1, -1 }, { 1, -1 }, { 1, 1 - c }, { 1 - c, 1 }, { -1, 1 }
  };
  std::vector<std::array<double, 2>> out;
  for (std::size_t i = 0; i < corners.size(); ++i)
  {
    const std::array<double, 2>&a = corners[i], &b = corners[(i + 1) % corners.size()];
    const int n =
      std::max(1, static_cast<int>(std::ceil(std::hypot(b[0] - a[0], b[1] - a[1]) / step)));
    for (int k = 0; k < n; ++k)
    {
      const double t = double(k) / n;
      out.push_back({ a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]) });
    }
  }
  return out;
}

} // namespace

TEST(FeatureRemesh, EveryCubeCornerAndEdgeIsOnTheOutput)
{
  const TriangleMesh cube = make_box(1, 1, 1, 0.05);
  const RemeshResult r = remesh_at(cube, 400, 40);
  ASSERT_TRUE(r.homeomorphic);
  EXPECT_GT(r.report.value(names::DualFeatureVertices, 0.0), 8);
  for (double x : { 0.0, 1.0 })
  {
    for (double y : { 0.0, 1.0 })
    {
      for (double z : { 0.0, 1.0 })
      {
        EXPECT_LT(nearest_vertex(r.mesh, { x, y, z }), 1e-12) << x << " " << y << " " << z;
      }
    }
  }
  const RemeshMetrics m = measure(r.mesh, cube);
  EXPECT_EQ(m.n_feature_edges, 12u * 20u); // 20 edges of length 0.05 per cube edge
  // The output's edges run along the 12 lines: the creases are on it, up to rounding.
  EXPECT_LT(m.feature_distance.max, 1e-9);
  EXPECT_GE(r.mesh.n_vertices(), 392u);
  EXPECT_LE(r.mesh.n_vertices(), 408u);
  EXPECT_GE(m.q_min, 0.30);

  // The paper's behaviour: no crease kept, the corners cut off.
  const RemeshResult paper = remesh_at(cube, 400, 0);
  ASSERT_TRUE(paper.homeomorphic);
  EXPECT_EQ(paper.report.value(names::DualFeatureVertices, 0.0), 0.0);
  EXPECT_GT(measure(paper.mesh, cube).feature_distance.max, 100 * m.feature_distance.max + 1e-3);
}

TEST(FeatureRemesh, ACappedCylinderKeepsItsRims)
{
  const TriangleMesh cyl = capped_cylinder(96, 12, 8);
  const RemeshResult r = remesh_at(cyl, 500, 40);
  ASSERT_TRUE(r.homeomorphic);
  // Vertices on each rim (radius 1 at z = 0 and z = 1, to rounding).
  std::size_t on_rim[2] = { 0, 0 };
  for (const Vec3& p : r.mesh.points)
  {
    const double rho = std::hypot(p.x, p.y);
    for (int k = 0; k < 2; ++k)
    {
      if (std::abs(p.z - k) < 1e-9 && std::abs(rho - 1) < 1e-3)
      {
        ++on_rim[k];
      }
    }
  }
  // The spacing is about sqrt(area / N) = 0.16: 2 pi / 0.16 = 40 per rim.
  EXPECT_GE(on_rim[0], 20u);
  EXPECT_GE(on_rim[1], 20u);
  const RemeshMetrics m = measure(r.mesh, cyl);
  const RemeshMetrics off = measure(remesh_at(cyl, 500, 0).mesh, cyl);
  // Chords of the rims (sagitta c^2 / 8 for chords c < 0.4), against rounded-off rims.
  EXPECT_LT(m.feature_distance.max, 0.02 / m.reference_diagonal + 1e-12);
  EXPECT_LT(m.feature_distance.mean, 0.25 * off.feature_distance.mean);
  EXPECT_GE(m.q_min, 0.30);
}

TEST(FeatureRemesh, EveryBendOfACoarseCreaseIsAnOutputVertex)
{
  // A prism over a regular 12-gon: its rims turn by 30 degrees at each vertex (no corner at
  // 40), with edges of 0.518, about 2.5 spacings at N = 300. Each bend is a knot (DESIGN
  // §23.10), so an output vertex, and the output's edges run along the straight edges between:
  // the creases are on the result up to rounding. (A 1D CVT of the rims alone put vertices
  // between the bends, and the chords cut them off by up to 0.02.)
  std::vector<std::array<double, 2>> polygon;
  for (int i = 0; i < 12; ++i)
  {
    const double t = 2 * M_PI * i / 12;
    polygon.push_back({ std::cos(t), std::sin(t) });
  }
  const TriangleMesh prism = capped_prism(polygon, 16, 12);
  const RemeshResult r = remesh_at(prism, 300, 40);
  ASSERT_TRUE(r.homeomorphic);
  for (const std::array<double, 2>& q : polygon)
  {
    for (double z : { 0.0, 1.0 })
    {
      EXPECT_LT(nearest_vertex(r.mesh, { q[0], q[1], z }), 1e-12)
        << q[0] << " " << q[1] << " " << z;
    }
  }
  const RemeshMetrics m = measure(r.mesh, prism);
  EXPECT_EQ(m.n_feature_edges, 24u);
  EXPECT_LT(m.feature_distance.max, 1e-9);
  EXPECT_GE(m.q_min, 0.30);
  EXPECT_EQ(r.report.value(names::FeatureKnots, 0.0), 24.0);

  // Without the knots the rims' seeds go anywhere along them and the chords cut the bends.
  RemeshParams p;
  p.n_samples = 300;
  p.threads = 2;
  p.feature_knots = false;
  const RemeshResult plain = remesh(prism, p);
  ASSERT_TRUE(plain.homeomorphic);
  EXPECT_FALSE(plain.report.has(names::FeatureKnots));
  EXPECT_GT(measure(plain.mesh, prism).feature_distance.max, 1e-3);
}

TEST(FeatureRemesh, ASphereHasNoCreaseAndGivesTheSameMesh)
{
  const TriangleMesh sphere = make_icosphere(4);
  const RemeshResult on = remesh_at(sphere, 300, 40), off = remesh_at(sphere, 300, 0);
  ASSERT_TRUE(on.homeomorphic);
  EXPECT_EQ(on.report.value(names::DualFeatureVertices, -1.0), 0.0);
  ASSERT_EQ(on.mesh.n_vertices(), off.mesh.n_vertices());
  for (std::size_t v = 0; v < on.mesh.n_vertices(); ++v)
  {
    EXPECT_EQ(on.mesh.points[v], off.mesh.points[v]);
  }
  EXPECT_EQ(on.mesh.triangles, off.mesh.triangles);
}

TEST(FeatureRemesh, PaperModeTurnsTheCreasesOff)
{
  RemeshParams p;
  set_paper_mode(p);
  EXPECT_EQ(p.feature_angle_deg, 0.0);
  p.feature_angle_deg = 200;
  p.n_samples = 100;
  EXPECT_THROW(remesh(make_box(1, 1, 1, 0.25), p), InvalidInput);
}

TEST(FeatureRemesh, GivenPolylinesAreKeptWithoutDetection)
{
  // FeatureAngle 0 (nothing detected) and one cube edge given as a polyline of its two ends:
  // the edge is followed along the input's edges, its ends are corners of the output, and
  // the corners not given are cut off as without creases.
  const TriangleMesh cube = make_box(1, 1, 1, 0.05);
  RemeshParams p;
  p.n_samples = 400;
  p.threads = 2;
  p.feature_angle_deg = 0;
  p.feature_polylines = { { { 0, 0, 0 }, { 1, 0, 0 } } };
  const RemeshResult r = remesh(cube, p);
  ASSERT_TRUE(r.homeomorphic);
  EXPECT_LT(nearest_vertex(r.mesh, { 0, 0, 0 }), 1e-12);
  EXPECT_LT(nearest_vertex(r.mesh, { 1, 0, 0 }), 1e-12);
  EXPECT_GT(nearest_vertex(r.mesh, { 1, 1, 1 }), 1e-3);
  std::size_t on_edge = 0;
  for (const Vec3& q : r.mesh.points)
  {
    on_edge += std::abs(q.y) < 1e-12 && std::abs(q.z) < 1e-12 ? 1 : 0;
  }
  EXPECT_GE(on_edge, 6u); // spacing about 0.12 along a unit edge
  EXPECT_EQ(r.report.value(names::DualFeatureVertices, 0.0), static_cast<double>(on_edge));
}

TEST(FeatureRemesh, AGivenPointOffTheSurfaceIsRefused)
{
  RemeshParams p;
  p.n_samples = 100;
  p.feature_polylines = { { { 0, 0, 0 }, { 0.5, 0.5, 2.0 } } };
  try
  {
    remesh(make_box(1, 1, 1, 0.25), p);
    FAIL() << "no error";
  }
  catch (const InvalidInput& e)
  {
    EXPECT_NE(std::string(e.what()).find("feature line 0, point 1"), std::string::npos) << e.what();
  }
}

TEST(FeatureRemesh, BothCreasesOfAChamferNarrowerThanHalfASpacingAreKept)
{
  // A prism over a square with one vertical edge chamfered: the chamfer's two creases (45
  // degrees each) are 0.05 apart, 0.41 of the local spacing at N = 700 (0.12). Thinned at half
  // a spacing (before), one of them went and the remesh cut across the chamfer (0.02 from its
  // middle); at 0.3 of a spacing (the strip between them has Q about 0.6 at 0.4 spacings,
  // DESIGN §23.1) both stay lines of output vertices, and the chamfer's middle is covered by
  // triangles in its plane.
  const double width = 0.05;
  const TriangleMesh prism = capped_prism(chamfered_square(width, 0.05), 20, 10);
  const std::size_t n = 700;
  RemeshParams p;
  p.n_samples = n;
  p.threads = 2;
  const PreparedSurface prepared = prepare_remesh(prism, p);
  ASSERT_TRUE(prepared.surface.points.empty()); // the spacing below is that of the input
  const double h0 = cvt_unit_spacing(prism, prepared.density, n);
  const double c = width / std::sqrt(2.0);
  double h = 0;
  int on_crease = 0;
  for (std::size_t v = 0; v < prism.n_vertices(); ++v)
  {
    const Vec3& q = prism.points[v];
    if (std::abs(q.x - 1) + std::abs(q.y - (1 - c)) < 1e-12 ||
      std::abs(q.x - (1 - c)) + std::abs(q.y - 1) < 1e-12)
    {
      h += h0 * std::pow(prepared.density[v], -0.25);
      ++on_crease;
    }
  }
  ASSERT_GT(on_crease, 0);
  h /= on_crease;
  EXPECT_GT(width, 0.3 * h) << h;
  EXPECT_LT(width, 0.5 * h) << h;

  const RemeshResult r = remesh(prism, p);
  ASSERT_TRUE(r.homeomorphic);
  std::size_t on[2] = { 0, 0 };
  for (const Vec3& q : r.mesh.points)
  {
    on[0] += std::abs(q.x - 1) < 1e-9 && std::abs(q.y - (1 - c)) < 1e-9 ? 1 : 0;
    on[1] += std::abs(q.x - (1 - c)) < 1e-9 && std::abs(q.y - 1) < 1e-9 ? 1 : 0;
  }
  EXPECT_GE(on[0], static_cast<std::size_t>(0.7 / h));
  EXPECT_GE(on[1], static_cast<std::size_t>(0.7 / h));
  // The chamfer's face away from the caps (z in [0.2, 0.8]) is on the result.
  TriangleMesh strip;
  strip.points = { { 1, 1 - c, 0.2 }, { 1 - c, 1, 0.2 }, { 1 - c, 1, 0.8 }, { 1, 1 - c, 0.8 } };
  strip.triangles = { { 0, 1, 2 }, { 0, 2, 3 } };
  EXPECT_LT(one_way_distance(strip, r.mesh, 2000, 2).max, 1e-9);
  EXPECT_GE(measure(r.mesh, prism).q_min, 0.30);
}

namespace
{

// Along the straight crease from a to b: the output vertices on it (within 1e-9) in order,
// and how many consecutive pairs of them no edge of \p w joins.
std::size_t unjoined_pairs(const TriangleMesh& w, const Vec3& a, const Vec3& b, std::size_t& on)
{
  std::vector<std::pair<double, std::uint32_t>> along;
  const Vec3 d = b - a;
  for (std::uint32_t v = 0; v < w.n_vertices(); ++v)
  {
    const double t = dot(w.points[v] - a, d) / dot(d, d);
    if (t >= -1e-12 && t <= 1 + 1e-12 && distance(w.points[v], a + t * d) < 1e-9)
    {
      along.push_back({ t, v });
    }
  }
  std::sort(along.begin(), along.end());
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (const Triangle& t : w.triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      edges.push_back({ std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3]) });
    }
  }
  std::sort(edges.begin(), edges.end());
  std::size_t unjoined = 0;
  for (std::size_t i = 0; i + 1 < along.size(); ++i)
  {
    const std::pair<std::uint32_t, std::uint32_t> e = {
      std::min(along[i].second, along[i + 1].second), std::max(along[i].second, along[i + 1].second)
    };
    unjoined += std::binary_search(edges.begin(), edges.end(), e) ? 0 : 1;
  }
  on = along.size();
  return unjoined;
}

} // namespace

TEST(FeatureRemesh, ConsecutiveVerticesOfACreaseAreJoinedAlongIt)
{
  // The chamfered prism of the test above at N = 700 and 1000: along each of its creases (five
  // vertical ones, three square edges and the chamfer's two 0.41 spacings apart at 700, and
  // the ten rims of the caps) the output vertices on it, in order, must be joined by output
  // edges (DESIGN §23.9). Before the flips after the clean-up, at N = 700 one pair of
  // consecutive vertices of a crease had no edge: the edge between the two vertices beside the
  // crease crossed it, and the remesh cut the crease off there (the clean-up flips only poor
  // pairs, and that pair was not). (At 600 and 900 some pairs stay unjoined: their edge would
  // make a triangle worse than the mesh's worst, which the flips never do; at 500 the
  // chamfer's second crease is partly thinned away.)
  const double width = 0.05;
  const double c = width / std::sqrt(2.0);
  const TriangleMesh prism = capped_prism(chamfered_square(width, 0.05), 20, 10);
  const std::vector<std::array<double, 2>> creases = {
    { -1, -1 }, { 1, -1 }, { 1, 1 - c }, { 1 - c, 1 }, { -1, 1 }
  };
  std::size_t unjoined = 0, on_creases = 0;
  for (std::size_t n : { 700, 1000 })
  {
    const RemeshResult r = remesh_at(prism, n, 40);
    ASSERT_TRUE(r.homeomorphic) << n;
    for (std::size_t i = 0; i < creases.size(); ++i)
    {
      const std::array<double, 2>&q = creases[i], &o = creases[(i + 1) % creases.size()];
      std::size_t on = 0;
      // The vertical crease at the corner, and the rims along the side at both caps.
      unjoined += unjoined_pairs(r.mesh, { q[0], q[1], 0 }, { q[0], q[1], 1 }, on);
      on_creases += on;
      for (double z : { 0.0, 1.0 })
      {
        unjoined += unjoined_pairs(r.mesh, { q[0], q[1], z }, { o[0], o[1], z }, on);
        on_creases += on;
      }
    }
    EXPECT_GE(measure(r.mesh, prism).q_min, 0.30) << n;
  }
  EXPECT_GT(on_creases, 60u);
  EXPECT_EQ(unjoined, 0u) << on_creases;
}
