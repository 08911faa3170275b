#include "kcvt/lfs.h"

#include "kcvt/errors.h"
#include "kcvt/parallel.h"
#include "kcvt/topology.h"
#include "util/constants.h"
#include "util/edge_key.h"
#include "util/timing.h"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>
#include <nanoflann.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <tuple>
#include <unordered_map>

namespace kcvt
{

namespace
{

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_3<std::uint32_t, K>;
using Tds = CGAL::Triangulation_data_structure_3<Vb>;
using Delaunay = CGAL::Delaunay_triangulation_3<K, Tds>;

using detail::Clock;
using detail::seconds_since;

// Items per task of the parallel loops over cells, samples and queries.
constexpr std::size_t kItemsPerTask = 1024;
// Leaf size of the nanoflann k-d trees (over vertices and over poles).
constexpr std::size_t kKdTreeLeafSize = 10;

// nanoflann dataset adaptor over a vector of Vec3 (Vec3 is layout-compatible with double[3]).
struct PointCloud
{
  const std::vector<Vec3>& pts;
  std::size_t kdtree_get_point_count() const { return pts.size(); }
  double kdtree_get_pt(std::size_t i, std::size_t d) const { return pts[i][static_cast<int>(d)]; }
  template <class B>
  bool kdtree_get_bbox(B&) const
  {
    return false;
  }
};
using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointCloud>,
  PointCloud,
  3,
  std::uint32_t>;

// The surface samples put in the triangulation, each with the length scale its noise
// filter uses (mean incident edge length, or the spacing of an extra sample).
struct Samples
{
  std::vector<Vec3> points;
  std::vector<double> scale;
};

// Statistics of one pole computation.
struct PoleStats
{
  std::size_t n_cells = 0, n_slivers = 0, n_narrow = 0, n_filtered = 0, n_narrow_poles = 0;
  double seconds_delaunay = 0;
};

void check_params(const LFSParams& p)
{
  if (!(p.min_pole_angle_deg >= 0 && p.min_pole_angle_deg < 180))
  {
    throw InvalidInput("estimate_lfs: min_pole_angle_deg must be in [0, 180)");
  }
  if (!(p.sliver_angle_deg >= 0 && p.sliver_angle_deg < 45))
  {
    throw InvalidInput("estimate_lfs: sliver_angle_deg must be in [0, 45)");
  }
  if (!(p.noise_filter_factor >= 0) || !(p.min_lfs_factor >= 0) || !(p.merge_tolerance >= 0))
  {
    throw InvalidInput(
      "estimate_lfs: noise_filter_factor, min_lfs_factor and merge_tolerance must be >= 0");
  }
  if (!(p.surface_sample_spacing > 0) || p.surface_sample_passes < 1)
  {
    throw InvalidInput(
      "estimate_lfs: need surface_sample_spacing > 0 and surface_sample_passes >= 1");
  }
}

// Merges referenced vertices closer than tol (greedy in index order, so deterministic):
// vertex_sample[v] = sample of v (kNone when unreferenced).
Samples merge_vertices(const TriangleMesh& mesh,
  const std::vector<std::uint8_t>& referenced,
  double tol,
  std::vector<std::uint32_t>& vertex_sample,
  std::size_t& n_merged)
{
  const std::size_t nv = mesh.n_vertices();
  std::vector<Vec3> ref_points;
  std::vector<std::uint32_t> ref_ids;
  for (std::size_t v = 0; v < nv; ++v)
  {
    if (referenced[v])
    {
      ref_points.push_back(mesh.points[v]);
      ref_ids.push_back(static_cast<std::uint32_t>(v));
    }
  }
  PointCloud cloud{ ref_points };
  KdTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(kKdTreeLeafSize));
  vertex_sample.assign(nv, kNone);
  Samples s;
  std::vector<std::pair<std::uint32_t, double>> hits;
  // Radius search is on squared distances; tol 0 still finds exact duplicates (d2 = 0
  // is reported because nanoflann tests d2 < r2 with r2 bumped to the smallest positive).
  const double r2 = std::max(tol * tol, std::numeric_limits<double>::min());
  n_merged = 0;
  for (std::size_t i = 0; i < ref_points.size(); ++i)
  {
    const std::uint32_t v = ref_ids[i];
    if (vertex_sample[v] != kNone)
    {
      continue;
    }
    const auto id = static_cast<std::uint32_t>(s.points.size());
    s.points.push_back(ref_points[i]);
    hits.clear();
    tree.radiusSearch(&ref_points[i].x, r2, hits, nanoflann::SearchParams(32, 0, false));
    for (const auto& h : hits)
    {
      const std::uint32_t w = ref_ids[h.first];
      if (vertex_sample[w] == kNone)
      {
        vertex_sample[w] = id;
        n_merged += w != v ? 1 : 0;
      }
    }
    vertex_sample[v] = id;
  }
  // Noise-filter scale: mean length of the edges at the sample.
  std::vector<double> sum(s.points.size(), 0.0);
  std::vector<std::uint32_t> count(s.points.size(), 0);
  for (const Triangle& t : mesh.triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      const double l = distance(mesh.points[t[k]], mesh.points[t[(k + 1) % 3]]);
      for (std::uint32_t e : { t[k], t[(k + 1) % 3] })
      {
        sum[vertex_sample[e]] += l;
        ++count[vertex_sample[e]];
      }
    }
  }
  s.scale.resize(s.points.size());
  for (std::size_t i = 0; i < s.points.size(); ++i)
  {
    s.scale[i] = count[i] > 0 ? sum[i] / count[i] : 0.0;
  }
  return s;
}

// True when some dihedral angle of the tetrahedron is below the threshold or above 180
// minus it. For the edge e with opposite corners u, w (all from one corner):
// sin(dihedral_e) = |det(e,u,w)| |e| / (|e x u| |e x w|), and dihedral in [0, pi], so
// "dihedral < a or > pi - a" is "sin(dihedral) < sin(a)".
bool is_sliver(const Vec3 p[4], double sin_threshold)
{
  const double det6 = std::fabs(dot(p[1] - p[0], cross(p[2] - p[0], p[3] - p[0])));
  if (!(det6 > 0))
  {
    return true;
  }
  static const int edges[6][4] = {
    { 0, 1, 2, 3 }, { 0, 2, 1, 3 }, { 0, 3, 1, 2 }, { 1, 2, 0, 3 }, { 1, 3, 0, 2 }, { 2, 3, 0, 1 }
  };
  for (const auto& e : edges)
  {
    const Vec3 ev = p[e[1]] - p[e[0]];
    const double n1 = norm(cross(ev, p[e[2]] - p[e[0]]));
    const double n2 = norm(cross(ev, p[e[3]] - p[e[0]]));
    if (det6 * norm(ev) < sin_threshold * n1 * n2)
    {
      return true;
    }
  }
  return false;
}

// Step 1: the dummy corners are those of the bounding box scaled kDummyBoxScale times about
// its centre, every half extent first raised to kMinDummyHalfExtent times the diagonal, so
// that the triangulation is 3D even for a planar mesh.
constexpr double kDummyBoxScale = 3.0;
constexpr double kMinDummyHalfExtent = 0.25;

using DelaunayInput = std::vector<std::pair<K::Point_3, std::uint32_t>>;

// The triangulation's input: the samples (info = sample index) then the 8 dummy corners
// (info ns..ns+7).
DelaunayInput delaunay_input(const Samples& s, const BoundingBox& box)
{
  const std::size_t ns = s.points.size();
  const Vec3 c = box.center();
  const double diag = box.diagonal();
  DelaunayInput input;
  input.reserve(ns + 8);
  for (std::size_t i = 0; i < ns; ++i)
  {
    const Vec3& p = s.points[i];
    input.emplace_back(K::Point_3(p.x, p.y, p.z), static_cast<std::uint32_t>(i));
  }
  double half[3];
  for (int a = 0; a < 3; ++a)
  {
    half[a] =
      kDummyBoxScale * std::max(0.5 * (box.max[a] - box.min[a]), kMinDummyHalfExtent * diag);
  }
  for (std::uint32_t k = 0; k < 8; ++k)
  {
    input.emplace_back(K::Point_3(c.x + ((k & 1) ? half[0] : -half[0]),
                         c.y + ((k & 2) ? half[1] : -half[1]),
                         c.z + ((k & 4) ? half[2] : -half[2])),
      static_cast<std::uint32_t>(ns + k));
  }
  return input;
}

// What the pole selection knows of the finite cells of the triangulation.
struct PoleCells
{
  std::vector<Delaunay::Cell_handle> cells;
  std::vector<Vec3> cc; // circumcentres
  // 0: sliver or non-finite centre (no candidate), 1: usable, 2: not a sliver but too
  // narrow a ball (a candidate, but dropped when selected).
  std::vector<std::uint8_t> usable;
  // Sample -> incident finite cells, compressed rows in cell order.
  std::vector<std::uint32_t> offsets, incident;
};

// Usability of one cell (PoleCells::usable), computing its circumcentre \p cc.
std::uint8_t classify_cell(const Delaunay::Cell_handle& ch,
  double sin_thr,
  double cos_angle,
  Vec3& cc)
{
  Vec3 p[4];
  for (int k = 0; k < 4; ++k)
  {
    const K::Point_3& q = ch->vertex(k)->point();
    p[k] = { q.x(), q.y(), q.z() };
  }
  if (is_sliver(p, sin_thr))
  {
    return 0;
  }
  const K::Point_3 o = CGAL::circumcenter(
    ch->vertex(0)->point(), ch->vertex(1)->point(), ch->vertex(2)->point(), ch->vertex(3)->point());
  cc = { o.x(), o.y(), o.z() };
  if (!is_finite(cc))
  {
    return 0;
  }
  // Angle filter: the widest angle at the centre between two corners of the cell.
  double min_cos = 1;
  for (int a = 0; a < 4; ++a)
  {
    for (int b = a + 1; b < 4; ++b)
    {
      const Vec3 u = p[a] - cc, w = p[b] - cc;
      const double den = norm(u) * norm(w);
      min_cos = std::min(min_cos, den > 0 ? dot(u, w) / den : 1.0);
    }
  }
  return min_cos <= cos_angle ? 1 : 2;
}

// Step 3: circumcentres and sliver / angle flags of the finite cells.
void classify_cells(const Delaunay& dt, const LFSParams& params, PoleCells& pc, PoleStats& stats)
{
  pc.cells.reserve(dt.number_of_finite_cells());
  for (auto ch : dt.finite_cell_handles())
  {
    pc.cells.push_back(ch);
  }
  const std::size_t nc = pc.cells.size();
  pc.cc.resize(nc);
  pc.usable.assign(nc, 0);
  const double sin_thr = std::sin(params.sliver_angle_deg * detail::kPi / 180.0);
  const double cos_angle = std::cos(params.min_pole_angle_deg * detail::kPi / 180.0);
  parallel_for(
    nc,
    params.threads,
    [&](std::size_t i) { pc.usable[i] = classify_cell(pc.cells[i], sin_thr, cos_angle, pc.cc[i]); },
    kItemsPerTask);
  stats.n_cells += nc;
  for (std::size_t i = 0; i < nc; ++i)
  {
    stats.n_slivers += pc.usable[i] == 0 ? 1 : 0;
    stats.n_narrow += pc.usable[i] == 2 ? 1 : 0;
  }
}

// Sample -> incident finite cells, compressed rows in cell order. Built by us rather than
// with dt.incident_cells(), which marks cells and so cannot run on several threads.
void link_samples_to_cells(std::size_t ns, PoleCells& pc)
{
  const std::size_t nc = pc.cells.size();
  pc.offsets.assign(ns + 1, 0);
  for (std::size_t i = 0; i < nc; ++i)
  {
    for (int k = 0; k < 4; ++k)
    {
      const std::uint32_t id = pc.cells[i]->vertex(k)->info();
      if (id < ns) // dummy corners (ns..ns+7) get no poles
      {
        ++pc.offsets[id + 1];
      }
    }
  }
  for (std::size_t i = 0; i < ns; ++i)
  {
    pc.offsets[i + 1] += pc.offsets[i];
  }
  pc.incident.resize(pc.offsets[ns]);
  std::vector<std::uint32_t> fill(pc.offsets.begin(), pc.offsets.end() - 1);
  for (std::size_t i = 0; i < nc; ++i)
  {
    for (int k = 0; k < 4; ++k)
    {
      const std::uint32_t id = pc.cells[i]->vertex(k)->info();
      if (id < ns)
      {
        pc.incident[fill[id]++] = static_cast<std::uint32_t>(i);
      }
    }
  }
}

// The poles chosen for each sample (cell indices, kNone when none or dropped) and, per
// sample, which filters dropped one: bit 0/1 small +/-, bit 2/3 narrow +/-.
struct SamplePoles
{
  std::vector<std::uint32_t> plus, minus;
  std::vector<std::uint8_t> filtered;
};

// Steps 4-5 and the filters for sample i: the farthest candidate circumcentre is the
// positive pole, the farthest on the other side the negative one.
void select_sample_poles(const Samples& s,
  const PoleCells& pc,
  const LFSParams& params,
  std::size_t i,
  SamplePoles& out)
{
  const Vec3& v = s.points[i];
  std::uint32_t best = kNone;
  double best_d2 = -1;
  for (std::uint32_t k = pc.offsets[i]; k < pc.offsets[i + 1]; ++k)
  {
    const std::uint32_t ci = pc.incident[k];
    if (pc.usable[ci] != 0 && squared_distance(pc.cc[ci], v) > best_d2) // 2 (narrow) included
    {
      best_d2 = squared_distance(pc.cc[ci], v);
      best = ci;
    }
  }
  if (best == kNone)
  {
    return;
  }
  const Vec3 dir = pc.cc[best] - v;
  std::uint32_t neg = kNone;
  double neg_d2 = -1;
  for (std::uint32_t k = pc.offsets[i]; k < pc.offsets[i + 1]; ++k)
  {
    const std::uint32_t ci = pc.incident[k];
    if (pc.usable[ci] != 0 && dot(pc.cc[ci] - v, dir) < 0 &&
      squared_distance(pc.cc[ci], v) > neg_d2)
    {
      neg_d2 = squared_distance(pc.cc[ci], v);
      neg = ci;
    }
  }
  // Filters (DESIGN §3.7 small balls, and the angle filter of LFSParams): a dropped pole
  // is not replaced by a nearer candidate.
  const double min_r = params.noise_filter_factor * s.scale[i];
  std::uint8_t flags = 0;
  auto accept = [&](std::uint32_t ci, double d2, int sign_bit)
  {
    if (std::sqrt(d2) < min_r)
    {
      flags |= static_cast<std::uint8_t>(1u << sign_bit);
      return false;
    }
    if (pc.usable[ci] != 1)
    {
      flags |= static_cast<std::uint8_t>(4u << sign_bit);
      return false;
    }
    return true;
  };
  if (accept(best, best_d2, 0))
  {
    out.plus[i] = best;
  }
  if (neg != kNone && accept(neg, neg_d2, 1))
  {
    out.minus[i] = neg;
  }
  out.filtered[i] = flags;
}

SamplePoles select_poles(const Samples& s,
  const PoleCells& pc,
  const LFSParams& params,
  PoleStats& stats)
{
  const std::size_t ns = s.points.size();
  SamplePoles sp;
  sp.plus.assign(ns, kNone);
  sp.minus.assign(ns, kNone);
  sp.filtered.assign(ns, 0);
  parallel_for(
    ns,
    params.threads,
    [&](std::size_t i) { select_sample_poles(s, pc, params, i, sp); },
    kItemsPerTask);
  for (std::size_t i = 0; i < ns; ++i)
  {
    stats.n_filtered += ((sp.filtered[i] & 1) ? 1 : 0) + ((sp.filtered[i] & 2) ? 1 : 0);
    stats.n_narrow_poles += ((sp.filtered[i] & 4) ? 1 : 0) + ((sp.filtered[i] & 8) ? 1 : 0);
  }
  return sp;
}

// Step 6: the distinct poles, in cell order.
std::vector<Vec3> distinct_poles(const PoleCells& pc, const SamplePoles& sp)
{
  std::vector<std::uint8_t> is_pole(pc.cells.size(), 0);
  for (std::size_t i = 0; i < sp.plus.size(); ++i)
  {
    for (std::uint32_t ci : { sp.plus[i], sp.minus[i] })
    {
      if (ci != kNone)
      {
        is_pole[ci] = 1;
      }
    }
  }
  std::vector<Vec3> poles;
  for (std::size_t i = 0; i < pc.cells.size(); ++i)
  {
    if (is_pole[i])
    {
      poles.push_back(pc.cc[i]);
    }
  }
  return poles;
}

// Builds the Delaunay triangulation of the samples plus the 8 dummy corners and returns
// the distinct poles of the samples (DESIGN §3 steps 1-6).
std::vector<Vec3> compute_poles(const Samples& s,
  const BoundingBox& box,
  const LFSParams& params,
  PoleStats& stats)
{
  const std::size_t ns = s.points.size();
  const DelaunayInput input = delaunay_input(s, box);

  // Step 2: the triangulation (spatially sorted insertion inside CGAL).
  const auto t0 = Clock::now();
  Delaunay dt(input.begin(), input.end());
  stats.seconds_delaunay += seconds_since(t0);
  if (dt.dimension() != 3 || dt.number_of_vertices() != ns + 8)
  {
    throw InvalidInput("estimate_lfs: the Delaunay triangulation of the samples is degenerate");
  }
  report_progress(params.progress, 0.4, "lfs");

  PoleCells pc;
  classify_cells(dt, params, pc, stats);
  link_samples_to_cells(ns, pc);
  const SamplePoles sp = select_poles(s, pc, params, stats);
  return distinct_poles(pc, sp);
}

// Distance from each query point to the nearest pole (+inf when there is none).
std::vector<double> nearest_pole_distance(const std::vector<Vec3>& poles,
  const std::vector<Vec3>& queries,
  int threads)
{
  std::vector<double> d(queries.size(), std::numeric_limits<double>::infinity());
  if (poles.empty())
  {
    return d;
  }
  PointCloud cloud{ poles };
  KdTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(kKdTreeLeafSize));
  parallel_for(
    queries.size(),
    threads,
    [&](std::size_t i)
    {
      std::uint32_t idx = 0;
      double d2 = 0;
      if (tree.knnSearch(&queries[i].x, 1, &idx, &d2) == 1)
      {
        d[i] = std::sqrt(d2);
      }
    },
    kItemsPerTask);
  return d;
}

//! Subdivisions per edge of the lattice of each face for the next densification pass
//! (DESIGN §3.8): a face whose longest edge is longer than the lfs estimate at each of its
//! corners is sampled coarser than its feature size, so that estimate may be too large; it
//! needs spacing surface_sample_spacing * (smallest corner estimate), at most four times as
//! fine per edge as in the previous pass. Returns false when no face needs more than it has.
bool next_subdivisions(const TriangleMesh& mesh,
  const std::vector<double>& lfs_est,
  const LFSParams& params,
  std::vector<int>& subdivisions)
{
  bool finer = false;
  for (std::size_t f = 0; f < mesh.n_faces(); ++f)
  {
    const Triangle& t = mesh.triangles[f];
    const double l_min = std::min({ lfs_est[t[0]], lfs_est[t[1]], lfs_est[t[2]] });
    const double l_max = std::max({ lfs_est[t[0]], lfs_est[t[1]], lfs_est[t[2]] });
    const double max_edge = std::max({ distance(mesh.corner(f, 0), mesh.corner(f, 1)),
      distance(mesh.corner(f, 1), mesh.corner(f, 2)),
      distance(mesh.corner(f, 2), mesh.corner(f, 0)) });
    if (!(l_min > 0) || !(max_edge > l_max))
    {
      continue;
    }
    const double needed = std::ceil(max_edge / (params.surface_sample_spacing * l_min));
    const int n = static_cast<int>(std::min<double>(needed, 4.0 * subdivisions[f]));
    if (n > subdivisions[f])
    {
      subdivisions[f] = n;
      finer = true;
    }
  }
  return finer;
}

//! The extra samples of the given lattices: n - 1 even splits on each edge (the finer of
//! its faces' lattices) and the barycentric lattice inside each face. Deterministic (face
//! order); the noise-filter scale of a sample is its lattice spacing.
Samples surface_samples(const TriangleMesh& mesh, const std::vector<int>& subdivisions)
{
  Samples out;
  std::unordered_map<std::uint64_t, int> edge_n;
  std::vector<std::uint64_t> edge_order;
  for (std::size_t f = 0; f < mesh.n_faces(); ++f)
  {
    const int n = subdivisions[f];
    if (n < 2)
    {
      continue;
    }
    const Triangle& t = mesh.triangles[f];
    for (int k = 0; k < 3; ++k)
    {
      const std::uint32_t u = std::min(t[k], t[(k + 1) % 3]), w = std::max(t[k], t[(k + 1) % 3]);
      const std::uint64_t key = (static_cast<std::uint64_t>(u) << 32) | w;
      auto [it, fresh] = edge_n.emplace(key, n);
      if (fresh)
      {
        edge_order.push_back(key);
      }
      it->second = std::max(it->second, n);
    }
    const Vec3 &a = mesh.points[t[0]], &b = mesh.points[t[1]], &c = mesh.points[t[2]];
    const double max_edge = std::max({ distance(a, b), distance(b, c), distance(c, a) });
    for (int i = 1; i < n; ++i)
    {
      for (int j = 1; i + j < n; ++j)
      {
        out.points.push_back(a + (b - a) * (double(i) / n) + (c - a) * (double(j) / n));
        out.scale.push_back(max_edge / n);
      }
    }
  }
  for (std::uint64_t key : edge_order)
  {
    const Vec3& p = mesh.points[key >> 32];
    const Vec3& q = mesh.points[key & 0xffffffffu];
    const int n = edge_n[key];
    for (int i = 1; i < n; ++i)
    {
      out.points.push_back(p + (q - p) * (double(i) / n));
      out.scale.push_back(distance(p, q) / n);
    }
  }
  return out;
}

//! The vertex samples with the noise-filter scale of the densest lattice at them: a vertex
//! of a densified face is sampled at the lattice spacing, and with the mean input edge as
//! its scale the filter would drop its own polar balls (radius t/2 on a slab sampled
//! coarser than t), leaving its lfs to farther samples' poles.
Samples with_lattice_scale(const TriangleMesh& mesh,
  const Samples& vertex_samples,
  const std::vector<std::uint32_t>& vertex_sample,
  const std::vector<int>& subdivisions)
{
  Samples s = vertex_samples;
  for (std::size_t f = 0; f < mesh.n_faces(); ++f)
  {
    if (subdivisions[f] < 2)
    {
      continue;
    }
    const double max_edge = std::max({ distance(mesh.corner(f, 0), mesh.corner(f, 1)),
      distance(mesh.corner(f, 1), mesh.corner(f, 2)),
      distance(mesh.corner(f, 2), mesh.corner(f, 0)) });
    for (std::uint32_t v : mesh.triangles[f])
    {
      double& scale = s.scale[vertex_sample[v]];
      scale = std::min(scale, max_edge / subdivisions[f]);
    }
  }
  return s;
}

//! The vertex samples followed by the extra ones, without exact duplicates (an extra point
//! could coincide with a vertex or another extra point on coincident triangles, and the
//! triangulation would drop it). Vertex samples are all kept, in front.
Samples with_unique_extra(const Samples& base, const Samples& extra)
{
  Samples all = base;
  all.points.insert(all.points.end(), extra.points.begin(), extra.points.end());
  all.scale.insert(all.scale.end(), extra.scale.begin(), extra.scale.end());
  std::vector<std::size_t> order(all.points.size());
  for (std::size_t i = 0; i < order.size(); ++i)
  {
    order[i] = i;
  }
  std::sort(order.begin(),
    order.end(),
    [&](std::size_t a, std::size_t b)
    {
      const Vec3 &p = all.points[a], &q = all.points[b];
      return std::tie(p.x, p.y, p.z, a) < std::tie(q.x, q.y, q.z, b);
    });
  std::vector<std::uint8_t> keep(order.size(), 1);
  for (std::size_t i = 1; i < order.size(); ++i)
  {
    if (all.points[order[i]] == all.points[order[i - 1]])
    {
      keep[order[i]] = 0; // order[i] > order[i-1] among equal points
    }
  }
  Samples unique;
  for (std::size_t i = 0; i < keep.size(); ++i)
  {
    if (keep[i])
    {
      unique.points.push_back(all.points[i]);
      unique.scale.push_back(all.scale[i]);
    }
  }
  return unique;
}

// l clamped to [res.lower_clamp, res.upper_clamp].
double clamped(double l, const LFSResult& res)
{
  return std::min(std::max(l, res.lower_clamp), res.upper_clamp);
}

void store_pole_stats(const PoleStats& stats, LFSResult& res)
{
  res.n_cells = stats.n_cells;
  res.n_slivers = stats.n_slivers;
  res.n_narrow_cells = stats.n_narrow;
  res.n_filtered_poles = stats.n_filtered;
  res.n_narrow_poles = stats.n_narrow_poles;
  res.seconds_delaunay = stats.seconds_delaunay;
}

// Step 7: the clamped lfs of every referenced vertex (from its sample), the clamp counts
// and min / median / max.
void clamp_per_vertex(const std::vector<std::uint32_t>& vertex_sample,
  const std::vector<double>& sample_lfs,
  LFSResult& res)
{
  const std::size_t nv = vertex_sample.size();
  res.lfs.assign(nv, 0.0);
  std::vector<double> values;
  values.reserve(nv);
  for (std::size_t v = 0; v < nv; ++v)
  {
    if (vertex_sample[v] == kNone)
    {
      continue;
    }
    const double raw = sample_lfs[vertex_sample[v]];
    res.n_clamped_low += raw < res.lower_clamp ? 1 : 0;
    res.n_clamped_high += raw > res.upper_clamp ? 1 : 0;
    res.lfs[v] = clamped(raw, res);
    values.push_back(res.lfs[v]);
  }
  const auto [mn, mx] = std::minmax_element(values.begin(), values.end());
  res.min = *mn;
  res.max = *mx;
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  res.median = values[values.size() / 2];
}

} // namespace

LFSResult estimate_lfs(const TriangleMesh& mesh, const LFSParams& params)
{
  const auto t0 = Clock::now();
  require_valid_input(mesh, "estimate_lfs");
  check_params(params);
  report_progress(params.progress, 0.0, "lfs");
  const std::size_t nv = mesh.n_vertices();
  std::vector<std::uint8_t> referenced(nv, 0);
  BoundingBox box;
  for (const Triangle& t : mesh.triangles)
  {
    for (std::uint32_t v : t)
    {
      if (!referenced[v])
      {
        referenced[v] = 1;
        box.extend(mesh.points[v]);
      }
    }
  }
  LFSResult res;
  const double diag = box.diagonal();
  std::vector<std::uint32_t> vertex_sample;
  Samples samples = merge_vertices(
    mesh, referenced, params.merge_tolerance * diag, vertex_sample, res.n_merged_vertices);
  if (samples.points.size() < 4)
  {
    throw InvalidInput("estimate_lfs: the mesh has " + std::to_string(samples.points.size()) +
      " distinct referenced points; at least 4 are needed");
  }
  res.lower_clamp = params.min_lfs_factor * mean_edge_length(mesh);
  res.upper_clamp = diag;
  const std::size_t n_vertex_samples = samples.points.size();

  PoleStats stats;
  res.poles = compute_poles(samples, box, params, stats);
  std::vector<double> sample_lfs = nearest_pole_distance(res.poles, samples.points, params.threads);

  // Densification passes (DESIGN §3.8): each one refines the lattices of the faces still
  // coarser than the latest estimate (an undersampled thin plate overestimates lfs, so one
  // pass may not be enough there) and stops when none is.
  const Samples vertex_samples = samples;
  std::vector<int> subdivisions(params.add_surface_samples ? mesh.n_faces() : 0, 1);
  for (int pass = 0; params.add_surface_samples && pass < params.surface_sample_passes; ++pass)
  {
    report_progress(params.progress, 0.5 + 0.4 * pass / params.surface_sample_passes, "lfs");
    std::vector<double> est(nv, 0.0);
    for (std::size_t v = 0; v < nv; ++v)
    {
      est[v] = vertex_sample[v] != kNone ? clamped(sample_lfs[vertex_sample[v]], res) : 0.0;
    }
    std::vector<int> next = subdivisions;
    if (!next_subdivisions(mesh, est, params, next))
    {
      break;
    }
    const Samples extra = surface_samples(mesh, next);
    if (params.max_surface_samples > 0 && extra.points.size() > params.max_surface_samples)
    {
      ++res.n_capped_passes;
      break;
    }
    subdivisions = std::move(next);
    samples = with_unique_extra(
      with_lattice_scale(mesh, vertex_samples, vertex_sample, subdivisions), extra);
    res.n_surface_samples = samples.points.size() - n_vertex_samples;
    ++res.n_surface_passes;
    stats = PoleStats{ 0, 0, 0, 0, 0, stats.seconds_delaunay };
    res.poles = compute_poles(samples, box, params, stats);
    sample_lfs = nearest_pole_distance(res.poles, vertex_samples.points, params.threads);
  }
  report_progress(params.progress, 0.9, "lfs");

  res.n_samples = samples.points.size();
  store_pole_stats(stats, res);
  clamp_per_vertex(vertex_sample, sample_lfs, res);
  res.seconds = seconds_since(t0);
  report_progress(params.progress, 1.0, "lfs");
  return res;
}

} // namespace kcvt
