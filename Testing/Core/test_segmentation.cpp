// Curvature-dominant segmentation (DESIGN §4) on generated shapes with analytic lfs, checked
// against an independent brute-force test of the paper's condition: for points p of a
// segment M_i, B(p, r_A) ∩ M_i is one connected component.
#include "kcvt/errors.h"
#include "kcvt/lfs.h"
#include "kcvt/primitives.h"
#include "kcvt/segmentation.h"
#include "kcvt/topology.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <numeric>
#include <set>
#include <tuple>
#include <unordered_map>

using namespace kcvt;

namespace
{

const double kPi = 3.14159265358979323846;

// Two parallel plates of thickness t joined by a U bend, as one closed surface: the
// cross-section is a hairpin-shaped band (centreline: lower plate z=-d, half circle of
// radius d around the y axis, upper plate z=+d, d = (gap+t)/2), extruded over y in [0,W]
// and capped. The gap between the plates' inner faces is \p gap.
TriangleMesh make_folded_slab(double t, double gap, double L, double W, double h)
{
  const double d = 0.5 * (gap + t);
  std::vector<std::pair<Vec3, Vec3>> cl; // centreline point, outward normal (xz plane)
  const int nl = std::max(2, int(std::lround(L / h)));
  const int nb = std::max(4, int(std::lround(kPi * (d + 0.5 * t) / h)));
  for (int i = 0; i < nl; ++i)
  {
    cl.push_back({ { L - i * L / nl, 0, -d }, { 0, 0, -1 } });
  }
  for (int j = 0; j < nb; ++j)
  {
    const double th = 1.5 * kPi - j * kPi / nb;
    const Vec3 n{ std::cos(th), 0, std::sin(th) };
    cl.push_back({ n * d, n });
  }
  for (int i = 0; i <= nl; ++i)
  {
    cl.push_back({ { i * L / nl, 0, d }, { 0, 0, 1 } });
  }
  const int m = int(cl.size());
  std::vector<Vec3> poly; // outer 0..m-1, then inner m-1..0
  for (int i = 0; i < m; ++i)
  {
    poly.push_back(cl[i].first + cl[i].second * (0.5 * t));
  }
  for (int i = m - 1; i >= 0; --i)
  {
    poly.push_back(cl[i].first - cl[i].second * (0.5 * t));
  }
  const int P = int(poly.size());
  const int ny = std::max(2, int(std::lround(W / h)));
  TriangleMesh mesh;
  for (int k = 0; k <= ny; ++k)
  {
    for (const Vec3& p : poly)
    {
      mesh.points.push_back({ p.x, k * W / ny, p.z });
    }
  }
  auto id = [&](int pv, int k) { return std::uint32_t(k * P + ((pv % P) + P) % P); };
  for (int k = 0; k < ny; ++k)
  {
    for (int pv = 0; pv < P; ++pv)
    {
      mesh.triangles.push_back({ id(pv, k), id(pv + 1, k), id(pv + 1, k + 1) });
      mesh.triangles.push_back({ id(pv, k), id(pv + 1, k + 1), id(pv, k + 1) });
    }
  }
  const std::size_t n_side = mesh.triangles.size();
  for (int cap = 0; cap < 2; ++cap)
  {
    const int k = cap == 0 ? 0 : ny;
    for (int i = 0; i + 1 < m; ++i)
    {
      // outer i = pv i, inner i = pv P-1-i
      const std::uint32_t o0 = id(i, k), o1 = id(i + 1, k), i0 = id(P - 1 - i, k),
                          i1 = id(P - 2 - i, k);
      if (cap == 0)
      {
        mesh.triangles.push_back({ o0, i1, o1 });
        mesh.triangles.push_back({ o0, i0, i1 });
      }
      else
      {
        mesh.triangles.push_back({ o0, o1, i1 });
        mesh.triangles.push_back({ o0, i1, i0 });
      }
    }
  }
  if (!analyse_topology(mesh).consistently_oriented)
  {
    for (std::size_t f = n_side; f < mesh.triangles.size(); ++f)
    {
      std::swap(mesh.triangles[f][1], mesh.triangles[f][2]);
    }
  }
  return mesh;
}

// A cup: the profile (rho, z) from the outer bottom centre to the inner bottom centre,
// revolved around z (outer wall radius Ro, wall and bottom thickness t, height H). Closed,
// genus 0, poles at both bottom centres.
TriangleMesh make_cup(double Ro, double t, double H, double h)
{
  const double Ri = Ro - t;
  const std::vector<std::pair<double, double>> corners = {
    { 0, 0 }, { Ro, 0 }, { Ro, H }, { Ri, H }, { Ri, t }, { 0, t }
  };
  std::vector<std::pair<double, double>> prof;
  for (std::size_t s = 0; s + 1 < corners.size(); ++s)
  {
    const auto a = corners[s], b = corners[s + 1];
    const double len = std::hypot(b.first - a.first, b.second - a.second);
    const int n = std::max(1, int(std::lround(len / h)));
    for (int i = 0; i < n; ++i)
    {
      const double u = double(i) / n;
      prof.push_back({ a.first + u * (b.first - a.first), a.second + u * (b.second - a.second) });
    }
  }
  prof.push_back(corners.back());
  const int m = int(prof.size()); // 0 and m-1 are poles
  const int nu = std::max(8, int(std::lround(2 * kPi * Ro / h)));
  TriangleMesh mesh;
  mesh.points.push_back({ 0, 0, prof[0].second });
  for (int i = 1; i + 1 < m; ++i)
  {
    for (int j = 0; j < nu; ++j)
    {
      const double a = 2 * kPi * j / nu;
      mesh.points.push_back(
        { prof[i].first * std::cos(a), prof[i].first * std::sin(a), prof[i].second });
    }
  }
  mesh.points.push_back({ 0, 0, prof[m - 1].second });
  const std::uint32_t top = std::uint32_t(mesh.points.size() - 1);
  auto ring = [&](int i, int j) { return std::uint32_t(1 + (i - 1) * nu + ((j % nu) + nu) % nu); };
  for (int j = 0; j < nu; ++j)
  {
    mesh.triangles.push_back({ 0, ring(1, j + 1), ring(1, j) });
    for (int i = 1; i + 2 < m; ++i)
    {
      mesh.triangles.push_back({ ring(i, j), ring(i, j + 1), ring(i + 1, j + 1) });
      mesh.triangles.push_back({ ring(i, j), ring(i + 1, j + 1), ring(i + 1, j) });
    }
    mesh.triangles.push_back({ top, ring(m - 2, j), ring(m - 2, j + 1) });
  }
  return mesh;
}

std::vector<double> constant(const TriangleMesh& m, double v)
{
  return std::vector<double>(m.n_vertices(), v);
}

Vec3 centroid(const TriangleMesh& m, std::size_t f)
{
  return (m.corner(f, 0) + m.corner(f, 1) + m.corner(f, 2)) / 3.0;
}

SegmentationParams paper_params(int threads = 0)
{
  SegmentationParams p;
  p.threads = threads;
  p.keep_incompatibility = true;
  return p;
}

// Invariants every segmentation must satisfy: ids 0..n-1 numbered by smallest face,
// regions edge-connected, no incompatible pair inside a region.
void expect_valid_segmentation(const TriangleMesh& mesh, const SegmentationResult& r)
{
  ASSERT_EQ(r.segment.size(), mesh.n_faces());
  std::uint32_t next = 0;
  for (std::uint32_t s : r.segment)
  {
    ASSERT_LT(s, r.n_segments);
    if (s == next)
    {
      ++next;
    }
    ASSERT_LT(s, next) << "ids are not numbered by increasing smallest face";
  }
  EXPECT_EQ(next, r.n_segments);
  // Edge-connected: flood fill within each segment.
  const FaceAdjacency adj = compute_face_adjacency(mesh);
  std::vector<std::uint8_t> seen(mesh.n_faces(), 0);
  std::vector<int> comps(r.n_segments, 0);
  for (std::uint32_t f = 0; f < mesh.n_faces(); ++f)
  {
    if (seen[f])
    {
      continue;
    }
    ++comps[r.segment[f]];
    std::vector<std::uint32_t> stack{ f };
    seen[f] = 1;
    while (!stack.empty())
    {
      const std::uint32_t c = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k)
      {
        const std::uint32_t g = adj.across(c, k);
        if (g != kNone && !seen[g] && r.segment[g] == r.segment[c])
        {
          seen[g] = 1;
          stack.push_back(g);
        }
      }
    }
  }
  for (std::size_t s = 0; s < r.n_segments; ++s)
  {
    EXPECT_EQ(comps[s], 1) << "segment " << s << " is not edge-connected";
  }
  const IncompatibilityTable& t = r.incompatibility;
  ASSERT_EQ(t.offsets.size(), mesh.n_faces() + 1);
  EXPECT_EQ(t.neighbors.size(), 2 * t.n_pairs);
  std::size_t inside = 0;
  for (std::uint32_t a = 0; a < mesh.n_faces(); ++a)
  {
    for (std::uint32_t i = t.offsets[a]; i < t.offsets[a + 1]; ++i)
    {
      const std::uint32_t b = t.neighbors[i];
      EXPECT_NE(a, b);
      EXPECT_TRUE(t.incompatible(b, a)); // symmetric
      inside += r.segment[a] == r.segment[b];
    }
  }
  EXPECT_EQ(inside, 0u) << "incompatible faces in the same segment";
}

// Independent brute-force check of the segmentation condition. Every face is refined into
// k^2 sub-triangles (vertices welded along shared edges). For a test point p of a face A
// of segment M_i (centroid and corners), the refined vertices inside B(p, r_A) are linked
// by the refined edges inside the ball. Components that come closer than (1 - margin) r_A
// to p are counted (tangential grazes of the sphere are ignored):
//  - through_surface: distinct components of B ∩ S that contain points of M_i. This is what
//    the incompatibility test decides (paths may leave M_i), so it must be 1;
//  - within_segment: components of B ∩ M_i using only M_i's own sub-triangles (the paper's
//    wording). It can exceed 1 next to a jagged region boundary even when through_surface
//    is 1, because pairwise compatibility does not see paths that leave M_i.
struct BallCounts
{
  int through_surface = 0;
  int within_segment = 0;
};

class BallChecker
{
public:
  BallChecker(const TriangleMesh& mesh, const std::vector<std::uint32_t>& seg, int k)
    : mesh_(mesh)
    , seg_(seg)
  {
    std::map<std::tuple<std::uint64_t, std::uint64_t, std::uint64_t>, std::uint32_t> key;
    const std::uint64_t K = std::uint64_t(k);
    for (std::uint32_t f = 0; f < mesh.n_faces(); ++f)
    {
      const Triangle& t = mesh.triangles[f];
      std::vector<std::uint32_t> lid((k + 1) * (k + 1), 0);
      for (int a = 0; a <= k; ++a)
      {
        for (int b = 0; a + b <= k; ++b)
        {
          // Barycentric (k-a-b, a, b) on corners (0,1,2); weld by the carrier simplex.
          const int w[3] = { k - a - b, a, b };
          std::vector<std::pair<std::uint32_t, int>> nz;
          for (int c = 0; c < 3; ++c)
          {
            if (w[c] > 0)
            {
              nz.push_back({ t[c], w[c] });
            }
          }
          std::sort(nz.begin(), nz.end());
          std::tuple<std::uint64_t, std::uint64_t, std::uint64_t> kk;
          if (nz.size() == 1)
          {
            kk = { nz[0].first, kNone, 0 };
          }
          else if (nz.size() == 2)
          {
            kk = { nz[0].first, nz[1].first, std::uint64_t(nz[0].second) };
          }
          else
          {
            kk = { (std::uint64_t(1) << 40) + f, std::uint64_t(a), std::uint64_t(b) };
          }
          auto it = key.find(kk);
          std::uint32_t id;
          if (it == key.end())
          {
            id = std::uint32_t(pts_.size());
            pts_.push_back(mesh.corner(f, 0) * (double(w[0]) / K) +
              mesh.corner(f, 1) * (double(w[1]) / K) + mesh.corner(f, 2) * (double(w[2]) / K));
            key.emplace(kk, id);
          }
          else
          {
            id = it->second;
          }
          lid[a * (k + 1) + b] = id;
        }
      }
      nbr_.resize(pts_.size());
      auto edge = [&](std::uint32_t u, std::uint32_t v)
      {
        nbr_[u].push_back({ v, f });
        nbr_[v].push_back({ u, f });
      };
      for (int a = 0; a < k; ++a)
      {
        for (int b = 0; a + b < k; ++b)
        {
          const std::uint32_t p = lid[a * (k + 1) + b], q = lid[(a + 1) * (k + 1) + b],
                              r = lid[a * (k + 1) + b + 1];
          edge(p, q);
          edge(p, r);
          edge(q, r);
        }
      }
    }
  }

  //! Largest counts over test points of the faces of \p segment (every stride-th face).
  BallCounts check(std::uint32_t segment,
    const std::vector<double>& face_radius,
    int stride,
    double margin = 0.05)
  {
    double rmax = 0;
    for (double r : face_radius)
    {
      rmax = std::max(rmax, r);
    }
    if (rmax != cell_)
    {
      cell_ = rmax;
      grid_.clear();
      for (std::uint32_t i = 0; i < pts_.size(); ++i)
      {
        grid_[cell_of(pts_[i])].push_back(i);
      }
      in_ball_.assign(pts_.size(), 0);
      ps_.assign(pts_.size(), 0);
      pm_.assign(pts_.size(), 0);
    }
    BallCounts worst;
    std::size_t count = 0;
    for (std::uint32_t f = 0; f < mesh_.n_faces(); ++f)
    {
      if (seg_[f] != segment || (count++ % std::size_t(stride)) != 0)
      {
        continue;
      }
      const double r = face_radius[f];
      const Vec3 test_points[4] = {
        centroid(mesh_, f), mesh_.corner(f, 0), mesh_.corner(f, 1), mesh_.corner(f, 2)
      };
      for (const Vec3& p : test_points)
      {
        const BallCounts c = count_at(p, r, segment, margin);
        worst.through_surface = std::max(worst.through_surface, c.through_surface);
        worst.within_segment = std::max(worst.within_segment, c.within_segment);
      }
    }
    return worst;
  }

private:
  std::tuple<long, long, long> cell_of(const Vec3& p) const
  {
    return std::make_tuple(
      long(std::floor(p.x / cell_)), long(std::floor(p.y / cell_)), long(std::floor(p.z / cell_)));
  }
  static std::uint32_t find(std::vector<std::uint32_t>& parent, std::uint32_t x)
  {
    while (parent[x] != x)
    {
      parent[x] = parent[parent[x]];
      x = parent[x];
    }
    return x;
  }

  BallCounts count_at(const Vec3& p, double r, std::uint32_t segment, double margin)
  {
    ++stamp_;
    inside_.clear();
    const auto c = cell_of(p);
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dz = -1; dz <= 1; ++dz)
        {
          auto it = grid_.find(
            std::make_tuple(std::get<0>(c) + dx, std::get<1>(c) + dy, std::get<2>(c) + dz));
          if (it == grid_.end())
            continue;
          for (std::uint32_t i : it->second)
          {
            if (squared_distance(pts_[i], p) < r * r)
            {
              in_ball_[i] = stamp_;
              ps_[i] = pm_[i] = i;
              inside_.push_back(i);
            }
          }
        }
    for (std::uint32_t i : inside_)
    {
      for (const auto& [j, f] : nbr_[i])
      {
        if (in_ball_[j] == stamp_)
        {
          ps_[find(ps_, i)] = find(ps_, j);
          if (seg_[f] == segment)
          {
            pm_[find(pm_, i)] = find(pm_, j);
          }
        }
      }
    }
    std::set<std::uint32_t> s_roots, m_roots;
    for (std::uint32_t i : inside_)
    {
      if (distance(pts_[i], p) >= (1.0 - margin) * r)
      {
        continue;
      }
      bool in_segment = false;
      for (const auto& nf : nbr_[i])
      {
        in_segment = in_segment || seg_[nf.second] == segment;
      }
      if (in_segment)
      {
        s_roots.insert(find(ps_, i));
        m_roots.insert(find(pm_, i));
      }
    }
    return { int(s_roots.size()), int(m_roots.size()) };
  }

  const TriangleMesh& mesh_;
  const std::vector<std::uint32_t>& seg_;
  std::vector<Vec3> pts_;
  std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> nbr_; // (vertex, face)
  double cell_ = -1;
  std::map<std::tuple<long, long, long>, std::vector<std::uint32_t>> grid_;
  std::vector<std::uint32_t> in_ball_, ps_, pm_, inside_;
  std::uint32_t stamp_ = 0;
};

BallCounts worst_over_segments(const TriangleMesh& mesh,
  const SegmentationResult& r,
  int k,
  int stride)
{
  BallChecker checker(mesh, r.segment, k);
  BallCounts worst;
  for (std::uint32_t s = 0; s < r.n_segments; ++s)
  {
    const BallCounts c = checker.check(s, r.face_radius, stride);
    worst.through_surface = std::max(worst.through_surface, c.through_surface);
    worst.within_segment = std::max(worst.within_segment, c.within_segment);
  }
  return worst;
}

// Slab faces by position: 0 bottom (z = 0), 1 top (z = t), 2 rim.
int slab_part(const TriangleMesh& m, std::size_t f, double t)
{
  double zmin = 1e9, zmax = -1e9;
  for (int k = 0; k < 3; ++k)
  {
    zmin = std::min(zmin, m.corner(f, k).z);
    zmax = std::max(zmax, m.corner(f, k).z);
  }
  if (zmax < 1e-12)
    return 0;
  if (zmin > t - 1e-12)
    return 1;
  return 2;
}

bool away_from_rim(const Vec3& c, double margin)
{
  return c.x > margin && c.x < 1 - margin && c.y > margin && c.y < 1 - margin;
}

constexpr double kSlabT = 0.05;
constexpr double kSlabH = 0.04;

} // namespace

TEST(Segmentation, ThinSlabSeparatesTopAndBottomSheets)
{
  const double t = kSlabT;
  const TriangleMesh slab = make_box(1, 1, t, kSlabH);
  ASSERT_LT(slab.n_faces(), 5000u);
  const SegmentationResult r =
    segment_curvature_dominant(slab, constant(slab, t / 2), paper_params());
  expect_valid_segmentation(slab, r);
  EXPECT_EQ(r.n_segments, 2u);
  EXPECT_GT(r.n_incompatible_pairs, 0u);
  // Two discs: they share one loop with no junction (DESIGN §4.6).
  EXPECT_TRUE(r.boundaries.junctions.empty());
  ASSERT_EQ(r.boundaries.arcs.size(), 1u);
  EXPECT_TRUE(r.boundaries.arcs[0].closed);
  EXPECT_EQ(r.boundaries.arcs[0].region_a, 0);
  EXPECT_EQ(r.boundaries.arcs[0].region_b, 1);
  // r_A = 2 * 1.1 * t/2.
  for (double x : r.face_radius)
  {
    EXPECT_DOUBLE_EQ(x, 1.1 * t);
  }
  const FaceAdjacency adj = compute_face_adjacency(slab);
  std::map<std::uint32_t, int> top_votes, bottom_votes;
  std::size_t top_rim_pairs = 0, checked_pairs = 0;
  for (std::uint32_t f = 0; f < slab.n_faces(); ++f)
  {
    const int part = slab_part(slab, f, t);
    const Vec3 c = centroid(slab, f);
    if (part < 2 && away_from_rim(c, 0.1))
    {
      (part == 1 ? top_votes : bottom_votes)[r.segment[f]]++;
    }
    // Each sheet is compatible with its rim: no incompatible pair between a sheet face and
    // an adjacent rim face.
    if (part < 2)
    {
      for (int k = 0; k < 3; ++k)
      {
        const std::uint32_t g = adj.across(f, k);
        if (g != kNone && slab_part(slab, g, t) == 2)
        {
          ++checked_pairs;
          top_rim_pairs += r.incompatibility.incompatible(f, g);
        }
      }
    }
  }
  EXPECT_GT(checked_pairs, 100u);
  EXPECT_EQ(top_rim_pairs, 0u);
  // Interior faces of each sheet all end in one segment, different for top and bottom.
  ASSERT_EQ(top_votes.size(), 1u);
  ASSERT_EQ(bottom_votes.size(), 1u);
  EXPECT_NE(top_votes.begin()->first, bottom_votes.begin()->first);
  // A top face above a bottom face (vertical distance t < r) is incompatible with it.
  std::uint32_t top_mid = kNone, bottom_mid = kNone;
  double best_t = 1e9, best_b = 1e9;
  for (std::uint32_t f = 0; f < slab.n_faces(); ++f)
  {
    const Vec3 c = centroid(slab, f);
    const double d = std::hypot(c.x - 0.5, c.y - 0.5);
    const int part = slab_part(slab, f, t);
    if (part == 1 && d < best_t)
    {
      best_t = d;
      top_mid = f;
    }
    if (part == 0 && d < best_b)
    {
      best_b = d;
      bottom_mid = f;
    }
  }
  EXPECT_TRUE(r.incompatibility.incompatible(top_mid, bottom_mid));
  // The brute-force condition holds in every segment...
  const BallCounts counts = worst_over_segments(slab, r, 4, 3);
  EXPECT_EQ(counts.through_surface, 1);
  // The property kappa-CVT rests on: a ball meets its own segment in one piece.
  EXPECT_EQ(counts.within_segment, 1);
  std::printf("slab: %zu segments, ball components within a segment: up to %d\n",
    r.n_segments,
    counts.within_segment);
  // ...and fails for the unsegmented slab, so the checker can detect a violation.
  std::vector<std::uint32_t> one(slab.n_faces(), 0);
  BallChecker whole(slab, one, 4);
  const BallCounts bad = whole.check(0, r.face_radius, 7);
  EXPECT_GE(bad.through_surface, 2);
  EXPECT_GE(bad.within_segment, 2);
}

TEST(Segmentation, DeterministicAcrossThreadCounts)
{
  const TriangleMesh slab = make_box(1, 1, kSlabT, kSlabH);
  const std::vector<double> lfs = constant(slab, kSlabT / 2);
  const SegmentationResult r1 = segment_curvature_dominant(slab, lfs, paper_params(1));
  const SegmentationResult r2 = segment_curvature_dominant(slab, lfs, paper_params(2));
  EXPECT_EQ(r1.segment, r2.segment);
  EXPECT_EQ(r1.incompatibility.neighbors, r2.incompatibility.neighbors);
  EXPECT_EQ(r1.incompatibility.offsets, r2.incompatibility.offsets);
  EXPECT_EQ(r1.boundaries.arcs.size(), r2.boundaries.arcs.size());
}

// Sources at a fraction of r_A (DESIGN §4.2.1), on a slab fine enough for clusters of
// several faces: every pair found is one the per-face table has (a source runs the same
// test), the clusters are within source_spacing * r_A of their sources, and the sheets
// still come out as two segments, with the same properties as in the per-face run, for
// one and two threads.
TEST(Segmentation, SourcesKeepTheSheetsApartAndFindExactPairs)
{
  const double t = kSlabT;
  const TriangleMesh slab = make_box(0.5, 0.5, t, 0.0125);
  const std::vector<double> lfs = constant(slab, t / 2);
  SegmentationParams p = paper_params(2);
  const SegmentationResult exact = segment_curvature_dominant(slab, lfs, p);
  p.compatibility.source_spacing = 0.25;
  const SegmentationResult r = segment_curvature_dominant(slab, lfs, p);
  p.threads = 1;
  const SegmentationResult r1 = segment_curvature_dominant(slab, lfs, p);
  EXPECT_EQ(r1.segment, r.segment);
  EXPECT_EQ(r1.incompatibility.neighbors, r.incompatibility.neighbors);
  EXPECT_EQ(r1.incompatibility.source, r.incompatibility.source);

  const IncompatibilityTable& t_src = r.incompatibility;
  const std::size_t nf = slab.n_faces();
  ASSERT_EQ(t_src.source.size(), nf);
  EXPECT_EQ(exact.n_sources, nf);
  EXPECT_LT(3 * r.n_sources, nf) << "clusters of about 5 faces expected";
  std::size_t n_roots = 0;
  for (std::uint32_t f = 0; f < nf; ++f)
  {
    const std::uint32_t s = t_src.source[f];
    ASSERT_EQ(t_src.source[s], s);
    n_roots += s == f;
    EXPECT_LE(distance(centroid(slab, f), centroid(slab, s)), 0.25 * r.face_radius[s] + 1e-12);
  }
  EXPECT_GE(n_roots, r.n_sources);
  EXPECT_LT(t_src.n_pairs, exact.incompatibility.n_pairs);
  EXPECT_GT(t_src.n_pairs, 0u);
  for (std::uint32_t a = 0; a < nf; ++a)
  {
    for (std::uint32_t i = t_src.offsets[a]; i < t_src.offsets[a + 1]; ++i)
    {
      ASSERT_TRUE(exact.incompatibility.incompatible(a, t_src.neighbors[i]));
    }
  }
  // The middle of each sheet in one segment, different for top and bottom.
  auto sheets_apart = [&](const SegmentationResult& x)
  {
    std::map<std::uint32_t, int> top_votes, bottom_votes;
    for (std::uint32_t f = 0; f < nf; ++f)
    {
      const int part = slab_part(slab, f, t);
      if (part < 2 && std::abs(centroid(slab, f).x - 0.25) < 0.15 &&
        std::abs(centroid(slab, f).y - 0.25) < 0.15)
      {
        (part == 1 ? top_votes : bottom_votes)[x.segment[f]]++;
      }
    }
    return top_votes.size() == 1 && bottom_votes.size() == 1 &&
      top_votes.begin()->first != bottom_votes.begin()->first;
  };
  expect_valid_segmentation(slab, r);
  EXPECT_EQ(r.n_segments, 2u);
  EXPECT_EQ(exact.n_segments, 2u);
  EXPECT_TRUE(sheets_apart(r));
  EXPECT_EQ(worst_over_segments(slab, r, 4, 7).within_segment, 1);
  // The other merge orders start from the clusters too.
  for (MergeOrder order : { MergeOrder::Sweep, MergeOrder::SeededGrowth })
  {
    p.merging.order = order;
    const SegmentationResult o = segment_curvature_dominant(slab, lfs, p);
    expect_valid_segmentation(slab, o);
    EXPECT_TRUE(sheets_apart(o)) << "order " << int(order);
  }
}

TEST(Segmentation, SphereAndThickTorusAreOneSegment)
{
  const TriangleMesh sphere = make_icosphere(3, 1.0);
  const SegmentationResult s =
    segment_curvature_dominant(sphere, constant(sphere, 1.0), paper_params());
  EXPECT_EQ(s.n_segments, 1u);
  EXPECT_EQ(s.n_incompatible_pairs, 0u);
  EXPECT_TRUE(s.boundaries.arcs.empty());
  EXPECT_TRUE(s.boundaries.junctions.empty());

  // Tube radius 0.4, hole radius R - r = 0.6: lfs = 0.4 everywhere.
  const TriangleMesh torus = make_torus(1.0, 0.4, 48, 20);
  const SegmentationResult t =
    segment_curvature_dominant(torus, constant(torus, 0.4), paper_params());
  EXPECT_EQ(t.n_segments, 1u);
  EXPECT_EQ(t.n_incompatible_pairs, 0u);
  EXPECT_EQ(worst_over_segments(torus, t, 3, 11).within_segment, 1);
}

// Without incompatible pairs the regions are the edge-connected components (the merging then
// skips Algorithm 1's sets): the same segments, merges and flags as a table whose only pair
// joins two faces of different components (which Algorithm 1 never has to separate), for
// every merge order.
TEST(Segmentation, UnconstrainedMergingGivesTheComponents)
{
  TriangleMesh two = make_icosphere(2, 1.0);
  const TriangleMesh torus = make_torus(3.0, 0.4, 24, 10);
  const auto offset = static_cast<std::uint32_t>(two.n_vertices());
  const std::size_t sphere_faces = two.n_faces();
  two.points.insert(two.points.end(), torus.points.begin(), torus.points.end());
  for (Triangle t : torus.triangles)
  {
    two.triangles.push_back({ t[0] + offset, t[1] + offset, t[2] + offset });
  }
  const FaceAdjacency adj = compute_face_adjacency(two);
  const std::size_t nf = two.n_faces();
  IncompatibilityTable far; // faces 0 (sphere) and nf - 1 (torus)
  far.offsets.assign(nf + 1, 0);
  for (std::size_t f = 1; f <= nf; ++f)
  {
    far.offsets[f] = 1u + (f == nf ? 1u : 0u);
  }
  far.neighbors = { static_cast<std::uint32_t>(nf - 1), 0u };
  far.n_pairs = 1;
  for (MergeOrder order :
    { MergeOrder::BoundaryLength, MergeOrder::Sweep, MergeOrder::SeededGrowth })
  {
    MergeParams p;
    p.order = order;
    p.n_samples = 40; // the sphere's share is small enough to be flagged
    p.min_region_seeds = 30.0;
    const RegionMerging none = merge_compatible_regions(two, adj, IncompatibilityTable{}, p);
    const RegionMerging one = merge_compatible_regions(two, adj, far, p);
    ASSERT_EQ(none.n_segments, 2u);
    EXPECT_EQ(none.segment, one.segment);
    EXPECT_EQ(none.n_merges, nf - 2);
    EXPECT_EQ(none.n_merges, one.n_merges);
    EXPECT_EQ(none.n_moved_faces, 0u);
    EXPECT_EQ(none.flagged, one.flagged);
    EXPECT_EQ(none.flagged, std::vector<std::uint32_t>{ 0u }); // the sphere
    for (std::size_t f = 0; f < nf; ++f)
    {
      EXPECT_EQ(none.segment[f], f < sphere_faces ? 0u : 1u);
    }
  }
}

TEST(Segmentation, RadiusCapShrinksRadiiAndKeepsSphereWhole)
{
  const TriangleMesh sphere = make_icosphere(3, 1.0);
  SegmentationParams p = paper_params();
  p.compatibility.cap_radius = true;
  p.compatibility.n_samples = 2000;
  const SegmentationResult s = segment_curvature_dominant(sphere, constant(sphere, 1.0), p);
  const double h_avg = std::sqrt(2 * surface_area(sphere) / (std::sqrt(3.0) * 2000));
  for (double x : s.face_radius)
  {
    EXPECT_NEAR(x, 2 * h_avg, 1e-12);
  }
  EXPECT_EQ(s.n_segments, 1u);
  EXPECT_EQ(s.n_incompatible_pairs, 0u);
  // Per-face predicted spacing overrides n_samples.
  p.compatibility.predicted_spacing.assign(sphere.n_faces(), 0.05);
  const SegmentationResult q = segment_curvature_dominant(sphere, constant(sphere, 1.0), p);
  EXPECT_DOUBLE_EQ(q.face_radius[0], 0.1);
  EXPECT_EQ(q.n_segments, 1u);
}

TEST(Segmentation, FoldedSlabSeparatesTheCloseSheets)
{
  const double t = 0.05, gap = 0.05;
  const TriangleMesh fold = make_folded_slab(t, gap, 0.5, 0.5, 0.03);
  const TopologyReport topo = analyse_topology(fold);
  ASSERT_TRUE(topo.is_closed_manifold());
  ASSERT_TRUE(topo.consistently_oriented);
  ASSERT_EQ(topo.euler_characteristic, 2);
  const std::vector<double> lfs = constant(fold, t / 2);
  // The four plate surfaces z = ±(d ± t/2), away from the bend and the caps.
  const double d = 0.5 * (gap + t);
  const double levels[4] = { -d - t / 2, -d + t / 2, d - t / 2, d + t / 2 };
  std::vector<std::vector<std::uint32_t>> level_faces(4);
  for (std::uint32_t f = 0; f < fold.n_faces(); ++f)
  {
    const Vec3 c = centroid(fold, f);
    if (c.x < 0.15 || c.x > 0.4 || c.y < 0.1 || c.y > 0.4)
    {
      continue;
    }
    for (int l = 0; l < 4; ++l)
    {
      if (std::fabs(c.z - levels[l]) < 1e-9)
      {
        level_faces[l].push_back(f);
      }
    }
  }
  for (int l = 0; l < 4; ++l)
  {
    ASSERT_GT(level_faces[l].size(), 50u);
  }
  // Faces facing each other across the gap (1-2) or across a plate (0-1, 2-3) are at
  // distance t < r_A = 1.1 t: incompatible, hence in different segments.
  auto facing_pairs_separated = [&](const SegmentationResult& r, int la, int lb)
  {
    std::size_t bad = 0, n = 0;
    for (std::uint32_t fa : level_faces[la])
    {
      const Vec3 ca = centroid(fold, fa);
      std::uint32_t best = kNone;
      double bd = 1e9;
      for (std::uint32_t fb : level_faces[lb])
      {
        const Vec3 cb = centroid(fold, fb);
        const double dd = std::hypot(ca.x - cb.x, ca.y - cb.y);
        if (dd < bd)
        {
          bd = dd;
          best = fb;
        }
      }
      ++n;
      bad += r.segment[fa] == r.segment[best];
      EXPECT_TRUE(r.incompatibility.incompatible(fa, best));
    }
    return n > 0 && bad == 0;
  };
  for (MergeOrder order :
    { MergeOrder::BoundaryLength, MergeOrder::Sweep, MergeOrder::SeededGrowth })
  {
    SegmentationParams p = paper_params();
    p.merging.order = order;
    const SegmentationResult r = segment_curvature_dominant(fold, lfs, p);
    expect_valid_segmentation(fold, r);
    EXPECT_TRUE(facing_pairs_separated(r, 1, 2));
    EXPECT_TRUE(facing_pairs_separated(r, 0, 1));
    EXPECT_TRUE(facing_pairs_separated(r, 2, 3));
    const BallCounts counts = worst_over_segments(fold, r, 4, 3);
    EXPECT_EQ(counts.through_surface, 1);
    if (order != MergeOrder::SeededGrowth)
    {
      // Our addition, seeded growth, leaves 2 here (see its documentation).
      EXPECT_EQ(counts.within_segment, 1) << "order " << int(order);
    }
    std::printf("fold, order %d: %zu segments, ball components within a segment: up to %d\n",
      int(order),
      r.n_segments,
      counts.within_segment);
    if (order == MergeOrder::Sweep)
    {
      // The paper's sweep finds the natural split: the outer skin (both outer plate faces
      // are 2d + t = 3t apart, compatible) and the two inner faces.
      EXPECT_EQ(r.n_segments, 3u);
      std::set<std::uint32_t> s[4];
      for (int l = 0; l < 4; ++l)
      {
        for (std::uint32_t f : level_faces[l])
        {
          s[l].insert(r.segment[f]);
        }
        EXPECT_EQ(s[l].size(), 1u);
      }
      EXPECT_EQ(*s[0].begin(), *s[3].begin());
    }
  }
}

TEST(Segmentation, CupSeparatesInnerAndOuterWalls)
{
  const double t = 0.06;
  const TriangleMesh cup = make_cup(0.35, t, 0.35, 0.045);
  const TopologyReport topo = analyse_topology(cup);
  ASSERT_TRUE(topo.is_closed_manifold());
  ASSERT_EQ(topo.euler_characteristic, 2);
  ASSERT_LT(cup.n_faces(), 6000u);
  const SegmentationResult r =
    segment_curvature_dominant(cup, constant(cup, t / 2), paper_params());
  expect_valid_segmentation(cup, r);
  std::map<std::uint32_t, int> outer, inner;
  for (std::uint32_t f = 0; f < cup.n_faces(); ++f)
  {
    const Vec3 c = centroid(cup, f);
    if (c.z < 0.12 || c.z > 0.25)
    {
      continue;
    }
    const double rho = std::hypot(c.x, c.y);
    (rho > 0.35 - t / 2 ? outer : inner)[r.segment[f]]++;
  }
  ASSERT_EQ(outer.size(), 1u);
  ASSERT_EQ(inner.size(), 1u);
  EXPECT_NE(outer.begin()->first, inner.begin()->first);
  const BallCounts counts = worst_over_segments(cup, r, 4, 3);
  EXPECT_EQ(counts.through_surface, 1);
  EXPECT_EQ(counts.within_segment, 1);
  std::printf("cup: %zu segments, ball components within a segment: up to %d\n",
    r.n_segments,
    counts.within_segment);
}

TEST(Segmentation, FlagModeIsConservativeAndSweepOrderIsValid)
{
  const double t = 0.05;
  const TriangleMesh fold = make_folded_slab(t, t, 0.4, 0.3, 0.03);
  const std::vector<double> lfs = constant(fold, t / 2);
  const SegmentationResult exact = segment_curvature_dominant(fold, lfs, paper_params());
  SegmentationParams pf = paper_params();
  pf.compatibility.compat_mode = CompatibilityMode::Flags;
  const SegmentationResult flags = segment_curvature_dominant(fold, lfs, pf);
  EXPECT_GE(flags.n_incompatible_pairs, exact.n_incompatible_pairs);
  for (std::uint32_t a = 0; a < fold.n_faces(); ++a)
  {
    for (std::uint32_t i = exact.incompatibility.offsets[a];
         i < exact.incompatibility.offsets[a + 1];
         ++i)
    {
      ASSERT_TRUE(flags.incompatibility.incompatible(a, exact.incompatibility.neighbors[i]));
    }
  }
  expect_valid_segmentation(fold, flags);

  SegmentationParams ps = paper_params();
  ps.merging.order = MergeOrder::Sweep;
  const SegmentationResult sweep = segment_curvature_dominant(fold, lfs, ps);
  expect_valid_segmentation(fold, sweep);
  EXPECT_EQ(sweep.n_incompatible_pairs, exact.n_incompatible_pairs);
  EXPECT_GE(sweep.n_segments, 3u);
  ps.merging.order = MergeOrder::SeededGrowth;
  const SegmentationResult grown = segment_curvature_dominant(fold, lfs, ps);
  expect_valid_segmentation(fold, grown);
  EXPECT_GE(grown.n_segments, 3u);
}

namespace
{

// A flat strip of nx by ny unit squares, each split along its diagonal into two triangles;
// faces are numbered column by column: square (i, j) holds faces 2 (i ny + j) and
// 2 (i ny + j) + 1.
TriangleMesh make_strip(int nx, int ny)
{
  TriangleMesh mesh;
  const auto v = [ny](int i, int j) { return static_cast<std::uint32_t>(i * (ny + 1) + j); };
  for (int i = 0; i <= nx; ++i)
  {
    for (int j = 0; j <= ny; ++j)
    {
      mesh.points.push_back({ double(i), double(j), 0.0 });
    }
  }
  for (int i = 0; i < nx; ++i)
  {
    for (int j = 0; j < ny; ++j)
    {
      mesh.triangles.push_back({ v(i, j), v(i + 1, j), v(i + 1, j + 1) });
      mesh.triangles.push_back({ v(i, j), v(i + 1, j + 1), v(i, j + 1) });
    }
  }
  return mesh;
}

// The incompatibility table of the pairs a != b for which incompatible(a, b) holds (the
// predicate must be symmetric).
template <class Predicate>
IncompatibilityTable table_of(std::size_t nf, const Predicate& incompatible)
{
  IncompatibilityTable t;
  t.offsets.push_back(0);
  for (std::uint32_t a = 0; a < nf; ++a)
  {
    for (std::uint32_t b = 0; b < nf; ++b)
    {
      if (a != b && incompatible(a, b))
      {
        t.neighbors.push_back(b);
      }
    }
    t.offsets.push_back(static_cast<std::uint32_t>(t.neighbors.size()));
  }
  t.n_pairs = t.neighbors.size() / 2;
  return t;
}

} // namespace

// Small regions, on a strip of three zones by column: A (columns 0-7, area 32), B (columns
// 8-9, area 8), C (columns 10-17, area 32); every face of C is incompatible with every face
// of A and B, so merging cannot cross the B|C line. With min_region_area = 10, B is small.
//  1. B is also incompatible with all of A: B has no compatible neighbour. It stays whole
//     and is the one flagged segment.
//  2. Only one face b* of B is incompatible with A: Algorithm 1 leaves b* in a small region
//     of B faces (all of B with SeededGrowth) that cannot join A as a whole; its other faces
//     are dissolved into A's segment face by face, and b* alone is left, flagged.
//  3. As 2, with n_samples = 72 and min_segment_seeds = 1 (a cell is 1, b* is 0.5): b* is
//     absorbed into the segment it shares the longest border with (A's, 1 + sqrt(2) against
//     1 for C) although it is incompatible with it.
// The outcome is the same for every merge order.
TEST(Segmentation, SmallRegionsAreAbsorbedOrFlagged)
{
  const int nx = 18, ny = 4;
  const TriangleMesh strip = make_strip(nx, ny);
  const FaceAdjacency adj = compute_face_adjacency(strip);
  const std::size_t nf = strip.n_faces();
  const auto zone = [&](std::uint32_t f)
  {
    const int column = static_cast<int>(f) / (2 * ny);
    return column < 8 ? 'A' : (column < 10 ? 'B' : 'C');
  };
  // b*: the lower triangle of square (9, 1); its edges border the upper triangle of the
  // same square and that of square (9, 0) (both B) and square (10, 1) (C).
  const std::uint32_t b_star = 2 * (9 * ny + 1);
  ASSERT_EQ(zone(b_star), 'B');
  const std::uint32_t first_b = 2 * 8 * ny, first_c = 2 * 10 * ny;

  const IncompatibilityTable zones_apart =
    table_of(nf, [&](std::uint32_t a, std::uint32_t b) { return zone(a) != zone(b); });
  const IncompatibilityTable one_face_apart = table_of(nf,
    [&](std::uint32_t a, std::uint32_t b)
    {
      const char za = zone(a), zb = zone(b);
      return (za == 'C') != (zb == 'C') || (a == b_star && zb == 'A') || (b == b_star && za == 'A');
    });

  for (MergeOrder order :
    { MergeOrder::BoundaryLength, MergeOrder::Sweep, MergeOrder::SeededGrowth })
  {
    SCOPED_TRACE(static_cast<int>(order));
    MergeParams p;
    p.order = order;
    p.min_region_area = 10.0;

    // 1. No compatible neighbour: kept whole and flagged.
    const RegionMerging apart = merge_compatible_regions(strip, adj, zones_apart, p);
    ASSERT_EQ(apart.n_segments, 3u);
    for (std::uint32_t f = 0; f < nf; ++f)
    {
      EXPECT_EQ(apart.segment[f], zone(f) == 'A' ? 0u : (zone(f) == 'B' ? 1u : 2u)) << f;
    }
    EXPECT_EQ(apart.flagged, std::vector<std::uint32_t>{ 1u });

    // 2. Dissolved into the compatible neighbour, face by face, except b*.
    const RegionMerging one = merge_compatible_regions(strip, adj, one_face_apart, p);
    ASSERT_EQ(one.n_segments, 3u);
    for (std::uint32_t f = 0; f < nf; ++f)
    {
      const std::uint32_t expected = f == b_star ? 1u : (zone(f) == 'C' ? 2u : 0u);
      EXPECT_EQ(one.segment[f], expected) << "face " << f << " of zone " << zone(f);
    }
    EXPECT_EQ(one.flagged, std::vector<std::uint32_t>{ 1u });
    // Without the dissolution, b* keeps the B faces Algorithm 1 gave it: with SeededGrowth
    // b* seeds first (it has the most incompatible partners) and grows over all of B; with
    // BoundaryLength it first takes its square's other triangle (the diagonal is the
    // longest edge); Sweep happens to leave it alone.
    MergeParams kept = p;
    kept.smooth_passes = 0;
    kept.dissolve_passes = 0;
    const RegionMerging before = merge_compatible_regions(strip, adj, one_face_apart, kept);
    ASSERT_EQ(before.n_segments, 3u);
    std::size_t with_b_star = 0;
    for (std::uint32_t f = 0; f < nf; ++f)
    {
      with_b_star += before.segment[f] == before.segment[b_star];
    }
    if (order == MergeOrder::SeededGrowth)
    {
      EXPECT_EQ(with_b_star, 4u * ny);
      EXPECT_EQ(one.n_moved_faces, 4u * ny - 1);
    }
    else if (order == MergeOrder::BoundaryLength)
    {
      EXPECT_GE(with_b_star, 2u);
    }

    // 3. The sub-cell b* is absorbed into A's segment regardless of compatibility.
    p.n_samples = 72;
    p.min_segment_seeds = 1.0;
    const RegionMerging absorbed = merge_compatible_regions(strip, adj, one_face_apart, p);
    ASSERT_EQ(absorbed.n_segments, 2u);
    for (std::uint32_t f = 0; f < nf; ++f)
    {
      EXPECT_EQ(absorbed.segment[f], zone(f) == 'C' ? 1u : 0u) << f;
    }
    EXPECT_TRUE(absorbed.flagged.empty());
    EXPECT_TRUE(one_face_apart.incompatible(b_star, 0)); // now inside one segment
    EXPECT_EQ(absorbed.segment[b_star], absorbed.segment[0]);
    EXPECT_NE(absorbed.segment[first_b], absorbed.segment[first_c]);
  }
}

TEST(Segmentation, TimingsAndProgress)
{
  const TriangleMesh slab = make_box(1, 1, kSlabT, 0.05);
  SegmentationParams p;
  double last = -1;
  bool monotone = true;
  p.progress = [&](double f, const std::string&)
  {
    monotone = monotone && f >= last - 1e-12;
    last = f;
    return true;
  };
  const SegmentationResult r = segment_curvature_dominant(slab, constant(slab, kSlabT / 2), p);
  EXPECT_TRUE(monotone);
  EXPECT_DOUBLE_EQ(last, 1.0);
  EXPECT_GT(r.timings.total, 0.0);
  EXPECT_GE(r.timings.total + 1e-9,
    r.timings.candidates + r.timings.raster_bfs + r.timings.merging + r.timings.junctions);
  EXPECT_TRUE(r.incompatibility.offsets.empty()); // not kept by default
  p.progress = [](double f, const std::string&) { return f < 0.5; };
  EXPECT_THROW(segment_curvature_dominant(slab, constant(slab, kSlabT / 2), p), Aborted);
}

TEST(Segmentation, RejectsBadInput)
{
  const TriangleMesh sphere = make_icosphere(1);
  const SegmentationParams p;
  std::vector<double> lfs = constant(sphere, 1.0);
  EXPECT_THROW(segment_curvature_dominant(sphere, {}, p), InvalidInput);
  EXPECT_THROW(
    segment_curvature_dominant(sphere, std::vector<double>(sphere.n_vertices() - 1, 1.0), p),
    InvalidInput);
  lfs[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(segment_curvature_dominant(sphere, lfs, p), InvalidInput);
  lfs[3] = 0.0;
  EXPECT_THROW(segment_curvature_dominant(sphere, lfs, p), InvalidInput);
  lfs[3] = -1.0;
  EXPECT_THROW(segment_curvature_dominant(sphere, lfs, p), InvalidInput);
  lfs[3] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(segment_curvature_dominant(sphere, lfs, p), InvalidInput);
  lfs[3] = 1.0;
  EXPECT_NO_THROW(segment_curvature_dominant(sphere, lfs, p));

  // Cap without a spacing source.
  SegmentationParams pc;
  pc.compatibility.cap_radius = true;
  EXPECT_THROW(segment_curvature_dominant(sphere, lfs, pc), InvalidInput);

  // Source spacing out of [0, 1]; a table whose sources are not their own sources.
  SegmentationParams ps;
  ps.compatibility.source_spacing = 1.5;
  EXPECT_THROW(segment_curvature_dominant(sphere, lfs, ps), InvalidInput);
  ps.compatibility.source_spacing = -0.1;
  EXPECT_THROW(segment_curvature_dominant(sphere, lfs, ps), InvalidInput);
  const FaceAdjacency adj = compute_face_adjacency(sphere);
  IncompatibilityTable t;
  t.offsets.assign(sphere.n_faces() + 1, 0);
  t.source.resize(sphere.n_faces());
  std::iota(t.source.begin(), t.source.end(), 0u);
  EXPECT_NO_THROW(merge_compatible_regions(sphere, adj, t, MergeParams{}));
  t.source[1] = 2;
  t.source[2] = 3; // source of 1 is not its own source
  EXPECT_THROW(merge_compatible_regions(sphere, adj, t, MergeParams{}), InvalidInput);
  t.source.pop_back();
  EXPECT_THROW(merge_compatible_regions(sphere, adj, t, MergeParams{}), InvalidInput);

  // Three triangles on one edge.
  TriangleMesh fin;
  fin.points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 } };
  fin.triangles = { { 0, 1, 2 }, { 1, 0, 3 }, { 0, 1, 4 } };
  EXPECT_THROW(segment_curvature_dominant(fin, constant(fin, 1.0), p), InvalidInput);
  // Empty mesh, and a face out of range.
  EXPECT_THROW(segment_curvature_dominant(TriangleMesh{}, {}, p), InvalidInput);
  TriangleMesh bad = sphere;
  bad.triangles[0][0] = 100000;
  EXPECT_THROW(segment_curvature_dominant(bad, lfs, p), InvalidInput);
}

TEST(Segmentation, CoarseFacesAreSubdividedIntoSources)
{
  // Faces of edge ~0.25 against r_A = 0.055: 4*maxedge/r ~ 26 > 9, so each face is split
  // 1->4 three times (64 sub-sources of 55 samples each).
  const double t = 0.05;
  const TriangleMesh slab = make_box(1, 1, t, 0.25);
  const std::vector<double> lfs = constant(slab, t / 2);
  const FaceAdjacency adj = compute_face_adjacency(slab);
  CompatibilityParams cp;
  const std::vector<double> radii = compute_face_radii(slab, lfs, cp);
  const IncompatibilityTable fine = compute_incompatibility(slab, adj, radii, cp);
  EXPECT_EQ(fine.n_coarse_faces, 0u);
  std::size_t top_bottom = 0;
  for (std::uint32_t a = 0; a < slab.n_faces(); ++a)
  {
    for (std::uint32_t i = fine.offsets[a]; i < fine.offsets[a + 1]; ++i)
    {
      const int pa = slab_part(slab, a, t), pb = slab_part(slab, fine.neighbors[i], t);
      top_bottom += (pa == 0 && pb == 1) || (pa == 1 && pb == 0);
    }
  }
  EXPECT_GT(top_bottom, 0u);
  // Without subdivision the lattice is coarser than r_A / 4: counted, still symmetric.
  cp.max_subdivision_level = 0;
  const IncompatibilityTable coarse = compute_incompatibility(slab, adj, radii, cp);
  EXPECT_EQ(coarse.n_coarse_faces, slab.n_faces());
  EXPECT_EQ(coarse.neighbors.size(), 2 * coarse.n_pairs);
  SegmentationParams p = paper_params();
  const SegmentationResult r = segment_curvature_dominant(slab, lfs, p);
  expect_valid_segmentation(slab, r);
  EXPECT_GE(r.n_segments, 2u);
}

// The fish at N = 4000 (capped radii, as the remesher runs it): without the final
// absorption the merging leaves segments of one or two faces, smaller than a seed's cell;
// with min_segment_seeds = 1 (the default is 3) every segment holds at least one cell and
// the segmentation keeps several segments.
TEST(Segmentation, NoSegmentSmallerThanACell)
{
  KCVT_READ_SHARED_MESH_OR_SKIP(fish, "fish_vhacd.off");
  const LFSResult lfs = estimate_lfs(fish);
  const std::size_t n = 4000;
  SegmentationParams p;
  p.compatibility.cap_radius = true;
  p.compatibility.n_samples = n;
  p.merging.n_samples = n;
  p.merging.min_segment_seeds = 0;
  const double cell = surface_area(fish) / static_cast<double>(n);
  const auto smallest = [&](const SegmentationResult& r)
  {
    std::vector<double> area(r.n_segments, 0.0);
    for (std::uint32_t f = 0; f < fish.n_faces(); ++f)
    {
      area[r.segment[f]] += face_area(fish, f);
    }
    return *std::min_element(area.begin(), area.end());
  };
  const SegmentationResult before = segment_curvature_dominant(fish, lfs.lfs, p);
  EXPECT_LT(smallest(before), cell);
  p.merging.min_segment_seeds = 1;
  const SegmentationResult after = segment_curvature_dominant(fish, lfs.lfs, p);
  // (Not expect_valid_segmentation: an absorbed sub-cell segment may hold incompatible
  // pairs, by design; no remesh could separate them anyway.)
  ASSERT_EQ(after.segment.size(), fish.n_faces());
  EXPECT_GE(smallest(after), cell);
  EXPECT_LT(after.n_segments, before.n_segments);
  EXPECT_GE(after.n_segments, 2u);
}
