// Face radii, candidates (R-tree), sampled sets P_{A,Δ} and the per-sample BFS
// (DESIGN §4.1-§4.3).
#include "kcvt/segmentation.h"

#include "kcvt/errors.h"
#include "kcvt/parallel.h"
#include "segmentation/segmentation_detail.h"

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>
#include <tbb/enumerable_thread_specific.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <iterator>
#include <mutex>
#include <string>

namespace kcvt
{

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;

namespace
{

using BPoint = bg::model::point<double, 3, bg::cs::cartesian>;
using BBox = bg::model::box<BPoint>;
using RValue = std::pair<BBox, std::uint32_t>;
using RTree = bgi::rtree<RValue, bgi::rstar<16>>;

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0)
{
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

constexpr int kMaxLattice = 9; // (9+1)(9+2)/2 = 55 samples: one uint64_t per mask

// One source of samples: A itself or a sub-triangle of A after 1->4 splits.
struct Source
{
  Vec3 v[3];
};

// The sample lattice of one source, with its bounding sphere for the fast paths.
struct Samples
{
  Vec3 p[64];
  int k = 0;
  std::uint64_t full = 0;
  Vec3 center;
  double radius = 0; // max distance from center to a corner (bounds every sample)
};

void make_samples(const Source& s, int n, Samples& out)
{
  out.k = 0;
  const Vec3 e1 = s.v[1] - s.v[0], e2 = s.v[2] - s.v[0];
  for (int a = 0; a <= n; ++a)
  {
    for (int b = 0; a + b <= n; ++b)
    {
      out.p[out.k++] = s.v[0] + e1 * (double(a) / n) + e2 * (double(b) / n);
    }
  }
  out.full = out.k == 64 ? ~std::uint64_t(0) : ((std::uint64_t(1) << out.k) - 1);
  out.center = (s.v[0] + s.v[1] + s.v[2]) / 3.0;
  out.radius = std::sqrt(std::max({ squared_distance(out.center, s.v[0]),
    squared_distance(out.center, s.v[1]),
    squared_distance(out.center, s.v[2]) }));
}

double max_edge(const Vec3& a, const Vec3& b, const Vec3& c)
{
  return std::sqrt(
    std::max({ squared_distance(a, b), squared_distance(b, c), squared_distance(c, a) }));
}

void split_sources(const Source& s, int level, std::vector<Source>& out)
{
  if (level == 0)
  {
    out.push_back(s);
    return;
  }
  const Vec3 m01 = (s.v[0] + s.v[1]) * 0.5, m12 = (s.v[1] + s.v[2]) * 0.5,
             m20 = (s.v[2] + s.v[0]) * 0.5;
  split_sources(Source{ { s.v[0], m01, m20 } }, level - 1, out);
  split_sources(Source{ { m01, s.v[1], m12 } }, level - 1, out);
  split_sources(Source{ { m20, m12, s.v[2] } }, level - 1, out);
  split_sources(Source{ { m01, m12, m20 } }, level - 1, out);
}

// Mask of the samples within r of a simplex, given its squared-distance function. Fast paths
// (DESIGN §4.2): distance is 1-Lipschitz, so the bounding sphere decides EMPTY or FULL; it is
// convex, so three corners within r give FULL.
template <class SqDist>
std::uint64_t sample_mask(const Samples& smp, const Source& src, double r, const SqDist& sqd)
{
  const double r2 = r * r;
  const double dc = std::sqrt(sqd(smp.center));
  if (dc - smp.radius >= r)
  {
    return 0;
  }
  if (dc + smp.radius < r)
  {
    return smp.full;
  }
  if (sqd(src.v[0]) < r2 && sqd(src.v[1]) < r2 && sqd(src.v[2]) < r2)
  {
    return smp.full;
  }
  std::uint64_t m = 0;
  for (int i = 0; i < smp.k; ++i)
  {
    if (sqd(smp.p[i]) < r2)
    {
      m |= std::uint64_t(1) << i;
    }
  }
  return m;
}

// Per-thread scratch arrays, indexed by face or edge and validated by a stamp, so nothing is
// cleared between sources (DESIGN §4.2: "timestamped dense array").
struct Workspace
{
  std::vector<std::uint32_t> face_stamp, queued, edge_stamp, inc_stamp;
  std::vector<std::uint64_t> face_mask, reach, edge_mask;
  std::uint32_t stamp = 0;
  std::vector<RValue> hits;
  std::vector<std::uint32_t> active, queue;
  std::vector<Source> sources;
  double t_candidates = 0, t_raster = 0;

  void init(std::size_t nf, std::size_t ne)
  {
    if (face_stamp.size() == nf && edge_stamp.size() == ne)
    {
      return;
    }
    face_stamp.assign(nf, 0);
    queued.assign(nf, 0);
    inc_stamp.assign(nf, 0);
    face_mask.assign(nf, 0);
    reach.assign(nf, 0);
    edge_stamp.assign(ne, 0);
    edge_mask.assign(ne, 0);
  }
};

} // namespace

bool IncompatibilityTable::incompatible(std::uint32_t a, std::uint32_t b) const
{
  if (a + 1 >= offsets.size())
  {
    return false;
  }
  const auto first = neighbors.begin() + offsets[a], last = neighbors.begin() + offsets[a + 1];
  return std::binary_search(first, last, b);
}

std::vector<double> compute_face_radii(const TriangleMesh& mesh,
  const std::vector<double>& lfs,
  const CompatibilityParams& params)
{
  if (lfs.size() != mesh.n_vertices())
  {
    throw InvalidInput("segmentation: lfs has " + std::to_string(lfs.size()) +
      " values, the mesh has " + std::to_string(mesh.n_vertices()) + " vertices");
  }
  for (std::size_t v = 0; v < lfs.size(); ++v)
  {
    if (!std::isfinite(lfs[v]) || !(lfs[v] > 0))
    {
      throw InvalidInput("segmentation: lfs of vertex " + std::to_string(v) +
        " is not finite and > 0 (" + std::to_string(lfs[v]) + ")");
    }
  }
  if (!(params.radius_factor > 0) || !std::isfinite(params.radius_factor))
  {
    throw InvalidInput("segmentation: radius_factor must be finite and > 0");
  }
  const std::size_t nf = mesh.n_faces();
  std::vector<double> r(nf);
  for (std::size_t f = 0; f < nf; ++f)
  {
    const Triangle& t = mesh.triangles[f];
    r[f] = 2.0 * params.radius_factor * std::min({ lfs[t[0]], lfs[t[1]], lfs[t[2]] });
  }
  if (!params.cap_radius)
  {
    return r;
  }
  if (!(params.cap_factor > 0) || !std::isfinite(params.cap_factor))
  {
    throw InvalidInput("segmentation: cap_factor must be finite and > 0");
  }
  if (!params.predicted_spacing.empty())
  {
    if (params.predicted_spacing.size() != nf)
    {
      throw InvalidInput("segmentation: predicted_spacing must have one value per face");
    }
    for (std::size_t f = 0; f < nf; ++f)
    {
      const double h = params.predicted_spacing[f];
      if (!std::isfinite(h) || !(h > 0))
      {
        throw InvalidInput("segmentation: predicted_spacing of face " + std::to_string(f) +
          " is not finite and > 0");
      }
      r[f] = std::min(r[f], params.cap_factor * h);
    }
    return r;
  }
  if (params.n_samples == 0)
  {
    throw InvalidInput("segmentation: cap_radius needs n_samples > 0 or predicted_spacing");
  }
  if (!(params.spacing_contrast >= 1.0) || !std::isfinite(params.spacing_contrast))
  {
    throw InvalidInput("segmentation: spacing_contrast must be finite and >= 1");
  }
  // DESIGN §4.1: h_avg of a hexagonal packing of N seeds, h_max = h_avg * contrast.
  const double h_avg =
    std::sqrt(2.0 * surface_area(mesh) / (std::sqrt(3.0) * double(params.n_samples)));
  const double cap = params.cap_factor * h_avg * params.spacing_contrast;
  for (double& x : r)
  {
    x = std::min(x, cap);
  }
  return r;
}

IncompatibilityTable compute_incompatibility(const TriangleMesh& mesh,
  const FaceAdjacency& adjacency,
  const std::vector<double>& face_radius,
  const CompatibilityParams& params)
{
  const std::size_t nf = mesh.n_faces();
  if (face_radius.size() != nf || adjacency.adjacent.size() != 3 * nf)
  {
    throw InvalidInput("compute_incompatibility: face_radius/adjacency do not match the mesh");
  }
  for (double r : face_radius)
  {
    if (!std::isfinite(r) || !(r > 0))
    {
      throw InvalidInput("compute_incompatibility: face radii must be finite and > 0");
    }
  }
  if (nf > std::size_t(kNone) / 4)
  {
    throw InvalidInput("compute_incompatibility: too many faces");
  }
  IncompatibilityTable table;
  const auto t_start = Clock::now();
  const detail::EdgeIds edges = detail::compute_edge_ids(mesh, adjacency);

  // R-tree over triangle boxes, bulk loaded (packing constructor).
  std::vector<RValue> boxes(nf);
  for (std::size_t f = 0; f < nf; ++f)
  {
    const Vec3 &a = mesh.corner(f, 0), &b = mesh.corner(f, 1), &c = mesh.corner(f, 2);
    boxes[f] = RValue(
      BBox(BPoint(
             std::min({ a.x, b.x, c.x }), std::min({ a.y, b.y, c.y }), std::min({ a.z, b.z, c.z })),
        BPoint(
          std::max({ a.x, b.x, c.x }), std::max({ a.y, b.y, c.y }), std::max({ a.z, b.z, c.z }))),
      static_cast<std::uint32_t>(f));
  }
  const RTree tree(boxes.begin(), boxes.end());
  const double t_build = seconds_since(t_start);

  const bool flags = params.compat_mode == CompatibilityMode::Flags;
  const std::size_t grain = 128;
  const std::size_t nchunks = chunk_count(nf, grain);
  std::vector<std::vector<std::uint64_t>> found(nchunks); // (A << 32 | B), per chunk
  std::vector<std::size_t> chunk_candidates(nchunks, 0), chunk_coarse(nchunks, 0);
  tbb::enumerable_thread_specific<Workspace> workspaces;
  std::atomic<std::size_t> done{ 0 };
  std::atomic<bool> abort{ false };
  std::mutex progress_mutex;
  const auto t_loop = Clock::now();

  parallel_chunks(nf,
    grain,
    params.threads,
    [&](std::size_t chunk, std::size_t b, std::size_t e)
    {
      if (abort.load())
      {
        return;
      }
      Workspace& ws = workspaces.local();
      ws.init(nf, edges.n_edges);
      Samples smp;
      std::vector<std::uint64_t>& out = found[chunk];
      std::size_t n_hits = 0, n_coarse = 0; // chunk-local, stored once (no false sharing)
      for (std::size_t fa = b; fa < e; ++fa)
      {
        const auto A = static_cast<std::uint32_t>(fa);
        const double r = face_radius[A];
        const Vec3 &a0 = mesh.corner(A, 0), &a1 = mesh.corner(A, 1), &a2 = mesh.corner(A, 2);

        // Candidates: boxes meeting A's box inflated by r_A.
        const auto tc = Clock::now();
        const BBox& ab = boxes[A].first;
        const BBox q(BPoint(ab.min_corner().get<0>() - r,
                       ab.min_corner().get<1>() - r,
                       ab.min_corner().get<2>() - r),
          BPoint(ab.max_corner().get<0>() + r,
            ab.max_corner().get<1>() + r,
            ab.max_corner().get<2>() + r));
        ws.hits.clear();
        tree.query(bgi::intersects(q), std::back_inserter(ws.hits));
        n_hits += ws.hits.size();
        const auto tr = Clock::now();
        ws.t_candidates += std::chrono::duration<double>(tr - tc).count();

        // Sources: A, or A split 1->4 until the lattice needs at most 9 subdivisions.
        double me = max_edge(a0, a1, a2);
        int level = 0;
        while (std::ceil(4.0 * me / r) > kMaxLattice && level < params.max_subdivision_level)
        {
          me *= 0.5;
          ++level;
        }
        const double nreq = std::ceil(4.0 * me / r);
        if (nreq > kMaxLattice)
        {
          ++n_coarse;
        }
        const int n = static_cast<int>(std::min<double>(kMaxLattice, std::max(2.0, nreq)));
        ws.sources.clear();
        split_sources(Source{ { a0, a1, a2 } }, level, ws.sources);

        for (const Source& src : ws.sources)
        {
          make_samples(src, n, smp);
          const std::uint32_t st = ++ws.stamp;
          ws.active.clear();
          // P_{A,B} for every candidate B.
          for (const RValue& h : ws.hits)
          {
            const std::uint32_t B = h.second;
            const Vec3 &b0 = mesh.corner(B, 0), &b1 = mesh.corner(B, 1), &b2 = mesh.corner(B, 2);
            const std::uint64_t m = sample_mask(smp,
              src,
              r,
              [&](const Vec3& p) { return detail::sq_dist_point_triangle(p, b0, b1, b2); });
            if (m != 0)
            {
              ws.face_stamp[B] = st;
              ws.face_mask[B] = m;
              ws.reach[B] = 0;
              ws.active.push_back(B);
            }
          }
          // BFS from A over candidates through shared edges (DESIGN §4.3). reach[] holds, per
          // face, the samples whose ball component contains part of that face (PerSample),
          // or the union of compatible neighbours' edge masks (Flags: "cover").
          auto edge_mask = [&](std::uint32_t C, int k)
          {
            const std::uint32_t eid = edges.edge_of[3 * C + k];
            if (ws.edge_stamp[eid] != st)
            {
              const Vec3& u = mesh.corner(C, k);
              const Vec3& v = mesh.corner(C, (k + 1) % 3);
              ws.edge_stamp[eid] = st;
              ws.edge_mask[eid] = sample_mask(
                smp, src, r, [&](const Vec3& p) { return detail::sq_dist_point_segment(p, u, v); });
            }
            return ws.edge_mask[eid];
          };
          ws.queue.clear();
          ws.queue.push_back(A);
          ws.queued[A] = st;
          ws.reach[A] = smp.full; // A's own face: p lies in it, its piece is convex
          for (std::size_t qi = 0; qi < ws.queue.size(); ++qi)
          {
            const std::uint32_t C = ws.queue[qi];
            if (!flags)
            {
              ws.queued[C] = 0; // may be re-queued when its mask grows
            }
            for (int k = 0; k < 3; ++k)
            {
              const std::uint32_t B = adjacency.adjacent[3 * C + k];
              if (B == kNone || ws.face_stamp[B] != st)
              {
                continue;
              }
              if (flags)
              {
                if (ws.queued[B] == st)
                {
                  continue; // already compatible
                }
                ws.reach[B] |= edge_mask(C, k);
                if ((ws.face_mask[B] & ~ws.reach[B]) == 0)
                {
                  ws.queued[B] = st;
                  ws.queue.push_back(B);
                }
              }
              else
              {
                const std::uint64_t m = ws.reach[C] & edge_mask(C, k);
                if ((m & ~ws.reach[B]) != 0)
                {
                  ws.reach[B] |= m;
                  if (ws.queued[B] != st)
                  {
                    ws.queued[B] = st;
                    ws.queue.push_back(B);
                  }
                }
              }
            }
          }
          // Incompatible: some sample's ball meets B outside its own component.
          for (std::uint32_t B : ws.active)
          {
            const bool bad =
              flags ? (ws.queued[B] != st && B != A) : (ws.face_mask[B] & ~ws.reach[B]) != 0;
            if (bad && ws.inc_stamp[B] != A + 1)
            {
              ws.inc_stamp[B] = A + 1;
              out.push_back((std::uint64_t(A) << 32) | B);
            }
          }
        }
        ws.t_raster += seconds_since(tr);
      }
      chunk_candidates[chunk] = n_hits;
      chunk_coarse[chunk] = n_coarse;
      const std::size_t d = done.fetch_add(e - b) + (e - b);
      if (params.progress)
      {
        std::lock_guard<std::mutex> lock(progress_mutex);
        if (!abort.load() && !params.progress(double(d) / double(nf), "incompatibility"))
        {
          abort.store(true);
        }
      }
    });
  if (abort.load())
  {
    throw Aborted();
  }
  const double t_parallel = seconds_since(t_loop);

  // Symmetrise: inc(A,B) = inc_A(B) or inc_B(A); sorted unique unordered pairs, then CSR.
  std::vector<std::uint64_t> pairs;
  std::size_t total = 0;
  for (const auto& v : found)
  {
    total += v.size();
  }
  pairs.reserve(total);
  for (auto& v : found)
  {
    for (std::uint64_t key : v)
    {
      const auto A = static_cast<std::uint32_t>(key >> 32), B = static_cast<std::uint32_t>(key);
      pairs.push_back(A < B ? key : ((std::uint64_t(B) << 32) | A));
    }
    std::vector<std::uint64_t>().swap(v);
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  table.n_pairs = pairs.size();
  table.offsets.assign(nf + 1, 0);
  for (std::uint64_t key : pairs)
  {
    ++table.offsets[(key >> 32) + 1];
    ++table.offsets[(key & 0xffffffffu) + 1];
  }
  for (std::size_t f = 0; f < nf; ++f)
  {
    table.offsets[f + 1] += table.offsets[f];
  }
  table.neighbors.resize(table.offsets[nf]);
  std::vector<std::uint32_t> fill(table.offsets.begin(), table.offsets.end() - 1);
  // Pairs are sorted by (lo, hi): row x receives its lo < x entries before its hi > x
  // entries, each in increasing order, so every row comes out sorted.
  for (std::uint64_t key : pairs)
  {
    const auto lo = static_cast<std::uint32_t>(key >> 32);
    const auto hi = static_cast<std::uint32_t>(key);
    table.neighbors[fill[lo]++] = hi;
    table.neighbors[fill[hi]++] = lo;
  }
  for (std::size_t c = 0; c < nchunks; ++c)
  {
    table.n_candidates += chunk_candidates[c];
    table.n_coarse_faces += chunk_coarse[c];
  }
  double tc = 0, trb = 0;
  for (const Workspace& ws : workspaces)
  {
    tc += ws.t_candidates;
    trb += ws.t_raster;
  }
  const double share = (tc + trb) > 0 ? tc / (tc + trb) : 0.0;
  table.seconds_candidates = t_build + share * t_parallel;
  table.seconds_raster_bfs =
    (1.0 - share) * t_parallel + seconds_since(t_start) - t_build - t_parallel;
  return table;
}

} // namespace kcvt
