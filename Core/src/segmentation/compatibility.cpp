// Face radii, candidates (R-tree), sampled sets P_{A,Δ} and the per-sample BFS
// (DESIGN §4.1-§4.3).
#include "kcvt/segmentation.h"

#include "cvt/rvd_morton.h"
#include "kcvt/errors.h"
#include "kcvt/parallel.h"
#include "segmentation/segmentation_detail.h"
#include "util/edge_key.h"
#include "util/timing.h"

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>
#include <tbb/enumerable_thread_specific.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <iterator>
#include <mutex>
#include <numeric>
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

using detail::Clock;
using detail::seconds_since;

// The sample lattice of a source (DESIGN §4.2): n subdivisions per side give
// (n+1)(n+2)/2 samples, one bit each in a 64-bit mask.
// Largest lattice: (9+1)(9+2)/2 = 55 samples, one uint64_t per mask.
constexpr int kMaxLattice = 9;
// Smallest lattice: the corners and the edge midpoints.
constexpr int kMinLattice = 2;
// Lattice resolution: a source of longest edge l gets ceil(kLatticePerRadius * l / r_A)
// subdivisions, i.e. samples at most r_A / 4 apart, unless that exceeds kMaxLattice even
// after max_subdivision_level 1->4 splits.
constexpr double kLatticePerRadius = 4.0;
// Faces per chunk of the parallel loop (one progress call per chunk).
constexpr std::size_t kFacesPerChunk = 128;

// The inner-vertex shortcut (DESIGN §4.2): a vertex v with |v - c| < (r - R)(1 - kInnerSlack)
// (c, R: centre and radius of the source's samples) lies within r of every sample, so a
// face or edge through v gets the full mask without a distance per sample; a face whose box
// is at least (r + R)(1 + kInnerSlack) from c gets the empty mask. The slack keeps
// that true of the rounded distances the per-sample test computes, and the shortcut is
// only taken where their rounding error is far below it: sources with R <= r / 2, faces
// whose smallest angle has a sine of at least kMinShortcutSine and edges between
// kMinShortcutLength and kMaxShortcutLength times r (the masks are the same bits as the
// per-sample test's; elsewhere that test runs).
constexpr double kInnerSlack = 1e-6;
constexpr double kMinShortcutSine = 0.05;
constexpr double kMinShortcutLength = 1e-4, kMaxShortcutLength = 100.0;

// A face joins a cluster only when its normal is within about 26 degrees of its source's
// (DESIGN §4.2.1): clusters do not wrap around creases, such as the rim of a thin part.
constexpr double kClusterMinCosine = 0.9;
// ...and only when its r_A is within this factor of its source's: the source's samples are
// followed with the source's radius, which stands for the members' own.
constexpr double kClusterMaxRadiusRatio = 1.25;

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

// Per-thread scratch arrays, indexed by face, edge or vertex and validated by a stamp, so
// nothing is cleared between sources (DESIGN §4.2: "timestamped dense array"). What one
// face, edge or vertex needs sits in one slot (one cache line).
struct FaceSlot
{
  std::uint32_t stamp = 0;  // active for the source of this stamp
  std::uint32_t queued = 0; // in the BFS queue (PerSample), compatible (Flags)
  std::uint64_t mask = 0;   // P_{A,B}: the samples within r of the face
  std::uint64_t reach = 0;  // see follow_components()
};
struct EdgeSlot
{
  std::uint32_t seen = 0;     // met by the BFS of the source of this stamp
  std::uint32_t computed = 0; // mask computed for the source of this stamp
  std::uint32_t from = 0;     // 3 C + k of the face side that met it first
  std::uint64_t mask = 0;
};
struct VertexSlot
{
  std::uint32_t stamp = 0;
  std::uint32_t inner = 0;
};
struct Workspace
{
  std::vector<FaceSlot> face;
  std::vector<EdgeSlot> edge;
  std::vector<VertexSlot> vertex;
  std::vector<std::uint32_t> inc_stamp;
  std::uint32_t stamp = 0;
  std::vector<RValue> hits;
  std::vector<std::uint32_t> active, queue;
  std::vector<Source> sources;
  Samples smp; // of the current source
  double t_candidates = 0, t_raster = 0;

  void init(std::size_t nv, std::size_t nf, std::size_t ne)
  {
    if (face.size() == nf && edge.size() == ne && vertex.size() == nv)
    {
      return;
    }
    face.assign(nf, FaceSlot{});
    edge.assign(ne, EdgeSlot{});
    vertex.assign(nv, VertexSlot{});
    inc_stamp.assign(nf, 0);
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

namespace
{

// What the per-face tests read, shared by the worker threads (read only).
struct Context
{
  const TriangleMesh& mesh;
  const FaceAdjacency& adjacency;
  const std::vector<double>& face_radius;
  const CompatibilityParams& params;
  const detail::EdgeIds& edges;
  const std::vector<RValue>& boxes;
  const RTree& tree;
  //! Per face: its longest edge when its smallest angle allows the inner-vertex shortcut,
  //! else 0 (never).
  const std::vector<double>& shortcut_edge;
  //! The input's id of each (renumbered) face: the pairs are reported with these.
  const std::vector<std::uint32_t>& original;
  bool flags; // CompatibilityMode::Flags
};

// The test of one source of face A: its radius r_A and the stamp of its scratch entries.
struct SourceTest
{
  const Source& src;
  std::uint32_t A;
  double r;
  std::uint32_t stamp;
  //! Squared inner radius of the shortcut (0: no shortcut for this source).
  double inner2;
  //! Squared outer radius: a face (within the shortcut's conditions) whose box is at least
  //! this far from the samples' centre has the empty mask.
  double outer2;
};

// The inner radius of a source's shortcut (squared; 0 when R > r / 2).
double inner_radius2(const Samples& smp, double r)
{
  if (!(smp.radius <= 0.5 * r))
  {
    return 0.0;
  }
  const double ri = (r - smp.radius) * (1.0 - kInnerSlack);
  return ri * ri;
}

// The outer radius of a source's shortcut (squared): (r + R)(1 + slack).
double outer_radius2(const Samples& smp, double r)
{
  const double ro = (r + smp.radius) * (1.0 + kInnerSlack);
  return ro * ro;
}

// Squared distance from p to a box (0 inside).
double box_squared_distance(const Vec3& p, const BBox& b)
{
  const double lo[3] = {
    b.min_corner().get<0>(), b.min_corner().get<1>(), b.min_corner().get<2>()
  };
  const double hi[3] = {
    b.max_corner().get<0>(), b.max_corner().get<1>(), b.max_corner().get<2>()
  };
  double d2 = 0;
  for (int i = 0; i < 3; ++i)
  {
    const double g = p[i] < lo[i] ? lo[i] - p[i] : p[i] > hi[i] ? p[i] - hi[i] : 0.0;
    d2 += g * g;
  }
  return d2;
}

// Whether vertex v is inner for the current source (computed once per source).
bool is_inner(const Context& c, Workspace& ws, const SourceTest& t, std::uint32_t v)
{
  VertexSlot& slot = ws.vertex[v];
  if (slot.stamp != t.stamp)
  {
    slot.stamp = t.stamp;
    slot.inner = squared_distance(c.mesh.points[v], ws.smp.center) < t.inner2 ? 1 : 0;
  }
  return slot.inner != 0;
}

// Length within the shortcut's range for radius r.
bool shortcut_length(double l, double r)
{
  return l >= kMinShortcutLength * r && l <= kMaxShortcutLength * r;
}

// The same for a squared length.
bool shortcut_length2(double l2, double r)
{
  const double lo = kMinShortcutLength * r, hi = kMaxShortcutLength * r;
  return l2 >= lo * lo && l2 <= hi * hi;
}

// Face B within r of every sample by the inner-vertex shortcut.
bool face_is_full(const Context& c, Workspace& ws, const SourceTest& t, std::uint32_t B)
{
  if (t.inner2 <= 0 || !shortcut_length(c.shortcut_edge[B], t.r))
  {
    return false;
  }
  const Triangle& tri = c.mesh.triangles[B];
  return is_inner(c, ws, t, tri[0]) || is_inner(c, ws, t, tri[1]) || is_inner(c, ws, t, tri[2]);
}

// Counters of one chunk of faces (stored once per chunk: no false sharing).
struct ChunkCounts
{
  std::size_t n_hits = 0, n_coarse = 0;
};

void check_incompatibility_inputs(const TriangleMesh& mesh,
  const FaceAdjacency& adjacency,
  const std::vector<double>& face_radius)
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
}

// The bounding box of every face, for the R-tree (bulk loaded by its packing constructor).
std::vector<RValue> face_boxes(const TriangleMesh& mesh)
{
  const std::size_t nf = mesh.n_faces();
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
  return boxes;
}

// Per face: its longest edge when the sine of its smallest angle is at least
// kMinShortcutSine (2 area >= sine * longest^2 bounds it from below), else 0.
std::vector<double> shortcut_edges(const TriangleMesh& mesh)
{
  std::vector<double> out(mesh.n_faces(), 0.0);
  for (std::size_t f = 0; f < mesh.n_faces(); ++f)
  {
    const Vec3 &a = mesh.corner(f, 0), &b = mesh.corner(f, 1), &c = mesh.corner(f, 2);
    const double l = max_edge(a, b, c);
    if (norm(cross(b - a, c - a)) >= kMinShortcutSine * l * l)
    {
      out[f] = l;
    }
  }
  return out;
}

// Candidates of face A (into ws.hits): the faces whose boxes meet A's box inflated by r.
void query_candidates(const Context& c, std::uint32_t A, double r, Workspace& ws)
{
  const BBox& ab = c.boxes[A].first;
  const BBox q(
    BPoint(
      ab.min_corner().get<0>() - r, ab.min_corner().get<1>() - r, ab.min_corner().get<2>() - r),
    BPoint(
      ab.max_corner().get<0>() + r, ab.max_corner().get<1>() + r, ab.max_corner().get<2>() + r));
  ws.hits.clear();
  c.tree.query(bgi::intersects(q), std::back_inserter(ws.hits));
}

// The lattice of face A: A is split 1->4 \c level times until a source needs at most
// kMaxLattice subdivisions (or max_level is reached), each source then gets n subdivisions.
struct Lattice
{
  int level = 0;
  int n = 0;
  bool coarse = false; // coarser than r_A / kLatticePerRadius (max_level reached)
};

Lattice choose_lattice(const Vec3& a0, const Vec3& a1, const Vec3& a2, double r, int max_level)
{
  Lattice l;
  double me = max_edge(a0, a1, a2);
  while (std::ceil(kLatticePerRadius * me / r) > kMaxLattice && l.level < max_level)
  {
    me *= 0.5;
    ++l.level;
  }
  const double nreq = std::ceil(kLatticePerRadius * me / r);
  l.coarse = nreq > kMaxLattice;
  l.n = static_cast<int>(std::min<double>(kMaxLattice, std::max(double(kMinLattice), nreq)));
  return l;
}

// P_{A,B} for every candidate B: the samples within r of B (ws.face_mask), for the
// candidates that have any (ws.active, stamped).
void sample_candidates(const Context& c, Workspace& ws, const SourceTest& t)
{
  ws.active.clear();
  for (const RValue& h : ws.hits)
  {
    const std::uint32_t B = h.second;
    if (t.inner2 > 0 && box_squared_distance(ws.smp.center, h.first) >= t.outer2 &&
      shortcut_length(c.shortcut_edge[B], t.r))
    {
      continue; // farther than r + R from c: sample_mask() would return 0 at once
    }
    const Vec3 &b0 = c.mesh.corner(B, 0), &b1 = c.mesh.corner(B, 1), &b2 = c.mesh.corner(B, 2);
    const std::uint64_t m = face_is_full(c, ws, t, B)
      ? ws.smp.full
      : sample_mask(ws.smp,
          t.src,
          t.r,
          [&](const Vec3& p) { return detail::sq_dist_point_triangle(p, b0, b1, b2); });
    if (m != 0)
    {
      ws.face[B] = FaceSlot{ t.stamp, 0, m, 0 };
      ws.active.push_back(B);
    }
  }
}

// Edge k of face C met by the BFS: the first face side that meets an edge in a source
// orients it for edge_mask() (as if its mask were computed then: the BFS may skip it).
void meet_edge(const Context& c, Workspace& ws, const SourceTest& t, std::uint32_t C, int k)
{
  EdgeSlot& e = ws.edge[c.edges.edge_of[3 * C + k]];
  if (e.seen != t.stamp)
  {
    e.seen = t.stamp;
    e.from = 3 * C + static_cast<std::uint32_t>(k);
  }
}

// The samples within r of edge k of face C, computed once per source (edges are shared),
// from the side that met it first.
std::uint64_t edge_mask(const Context& c,
  Workspace& ws,
  const SourceTest& t,
  std::uint32_t C,
  int k)
{
  meet_edge(c, ws, t, C, k);
  EdgeSlot& e = ws.edge[c.edges.edge_of[3 * C + k]];
  if (e.computed != t.stamp)
  {
    const std::uint32_t F = e.from / 3;
    const int j = static_cast<int>(e.from % 3);
    const Triangle& tri = c.mesh.triangles[F];
    const Vec3& u = c.mesh.points[tri[j]];
    const Vec3& v = c.mesh.points[tri[(j + 1) % 3]];
    e.computed = t.stamp;
    const bool full = t.inner2 > 0 && shortcut_length2(squared_distance(u, v), t.r) &&
      (is_inner(c, ws, t, tri[j]) || is_inner(c, ws, t, tri[(j + 1) % 3]));
    e.mask = full ? ws.smp.full
                  : sample_mask(ws.smp,
                      t.src,
                      t.r,
                      [&](const Vec3& p) { return detail::sq_dist_point_segment(p, u, v); });
  }
  return e.mask;
}

// BFS from A over the candidates through shared edges (DESIGN §4.3). reach[] holds, per
// face, the samples whose ball component contains part of that face (PerSample), or the
// union of compatible neighbours' edge masks (Flags: "cover").
void follow_components(const Context& c, Workspace& ws, const SourceTest& t)
{
  const std::uint32_t st = t.stamp;
  ws.queue.clear();
  ws.queue.push_back(t.A);
  ws.face[t.A].queued = st;
  ws.face[t.A].reach = ws.smp.full; // A's own face: p lies in it, its piece is convex
  for (std::size_t qi = 0; qi < ws.queue.size(); ++qi)
  {
    const std::uint32_t C = ws.queue[qi];
    FaceSlot& fc = ws.face[C];
    if (!c.flags)
    {
      fc.queued = 0; // may be re-queued when its mask grows
    }
    for (int k = 0; k < 3; ++k)
    {
      const std::uint32_t B = c.adjacency.adjacent[3 * C + k];
      if (B == kNone || ws.face[B].stamp != st)
      {
        continue;
      }
      FaceSlot& fb = ws.face[B];
      if (c.flags)
      {
        if (fb.queued == st)
        {
          continue; // already compatible
        }
        fb.reach |= edge_mask(c, ws, t, C, k);
        if ((fb.mask & ~fb.reach) == 0)
        {
          fb.queued = st;
          ws.queue.push_back(B);
        }
      }
      else
      {
        if ((fc.reach & ~fb.reach) == 0)
        {
          meet_edge(c, ws, t, C, k);
          continue; // nothing C reaches is new to B, whatever the edge's mask
        }
        const std::uint64_t m = fc.reach & edge_mask(c, ws, t, C, k);
        if ((m & ~fb.reach) != 0)
        {
          fb.reach |= m;
          if (fb.queued != st)
          {
            fb.queued = st;
            ws.queue.push_back(B);
          }
        }
      }
    }
  }
}

// Incompatible: some sample's ball meets B outside its own component. Each B is reported
// once per face A (ws.inc_stamp), as the directed key (A, B).
void report_incompatible(const Context& c,
  Workspace& ws,
  const SourceTest& t,
  std::vector<std::uint64_t>& out)
{
  for (std::uint32_t B : ws.active)
  {
    const FaceSlot& fb = ws.face[B];
    const bool bad = c.flags ? (fb.queued != t.stamp && B != t.A) : (fb.mask & ~fb.reach) != 0;
    if (bad && ws.inc_stamp[B] != t.A + 1)
    {
      ws.inc_stamp[B] = t.A + 1;
      out.push_back(detail::directed_edge_key(c.original[t.A], c.original[B]));
    }
  }
}

// All the faces B incompatible with face A (DESIGN §4.1-§4.3), appended to \p out.
void test_face(const Context& c,
  Workspace& ws,
  std::uint32_t A,
  ChunkCounts& counts,
  std::vector<std::uint64_t>& out)
{
  const double r = c.face_radius[A];
  const Vec3 &a0 = c.mesh.corner(A, 0), &a1 = c.mesh.corner(A, 1), &a2 = c.mesh.corner(A, 2);

  const auto tc = Clock::now();
  query_candidates(c, A, r, ws);
  counts.n_hits += ws.hits.size();
  const auto tr = Clock::now();
  ws.t_candidates += std::chrono::duration<double>(tr - tc).count();

  const Lattice lattice = choose_lattice(a0, a1, a2, r, c.params.max_subdivision_level);
  counts.n_coarse += lattice.coarse ? 1 : 0;
  ws.sources.clear();
  split_sources(Source{ { a0, a1, a2 } }, lattice.level, ws.sources);
  for (const Source& src : ws.sources)
  {
    make_samples(src, lattice.n, ws.smp);
    const SourceTest t{ src, A, r, ++ws.stamp, inner_radius2(ws.smp, r), outer_radius2(ws.smp, r) };
    sample_candidates(c, ws, t);
    follow_components(c, ws, t);
    report_incompatible(c, ws, t, out);
  }
  ws.t_raster += seconds_since(tr);
}

// inc(A,B) = inc_A(B) or inc_B(A): the directed pairs found per chunk become sorted unique
// unordered pairs (freeing \p found), then the compressed rows of \p table.
void build_table(std::vector<std::vector<std::uint64_t>>& found,
  std::size_t nf,
  IncompatibilityTable& table)
{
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
      pairs.push_back(detail::edge_key(detail::edge_key_first(key), detail::edge_key_second(key)));
    }
    std::vector<std::uint64_t>().swap(v);
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  table.n_pairs = pairs.size();
  table.offsets.assign(nf + 1, 0);
  for (std::uint64_t key : pairs)
  {
    ++table.offsets[detail::edge_key_first(key) + 1];
    ++table.offsets[detail::edge_key_second(key) + 1];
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
    const std::uint32_t lo = detail::edge_key_first(key);
    const std::uint32_t hi = detail::edge_key_second(key);
    table.neighbors[fill[lo]++] = hi;
    table.neighbors[fill[hi]++] = lo;
  }
}

// The parallel loop over the faces, chunk by chunk: per chunk its directed pairs and
// counters; progress after each chunk (never concurrently), abort on request.
struct FaceLoop
{
  explicit FaceLoop(std::size_t nf)
    : nchunks(chunk_count(nf, kFacesPerChunk))
    , found(nchunks)
    , counts(nchunks)
  {
  }
  std::size_t nchunks;
  std::vector<std::vector<std::uint64_t>> found; // directed (A, B) keys, per chunk
  std::vector<ChunkCounts> counts;
  tbb::enumerable_thread_specific<Workspace> workspaces;
  std::atomic<std::size_t> done{ 0 };
  std::atomic<bool> abort{ false };
  std::mutex progress_mutex;
};

void test_all_faces(const Context& c, const std::vector<std::uint32_t>& sources, FaceLoop& loop)
{
  const std::size_t nf = c.mesh.n_faces(), ns = sources.size();
  parallel_chunks(ns,
    kFacesPerChunk,
    c.params.threads,
    [&](std::size_t chunk, std::size_t b, std::size_t e)
    {
      if (loop.abort.load())
      {
        return;
      }
      Workspace& ws = loop.workspaces.local();
      ws.init(c.mesh.n_vertices(), nf, c.edges.n_edges);
      ChunkCounts counts;
      for (std::size_t i = b; i < e; ++i)
      {
        test_face(c, ws, sources[i], counts, loop.found[chunk]);
      }
      loop.counts[chunk] = counts;
      const std::size_t d = loop.done.fetch_add(e - b) + (e - b);
      if (c.params.progress)
      {
        std::lock_guard<std::mutex> lock(loop.progress_mutex);
        if (!loop.abort.load() && !c.params.progress(double(d) / double(ns), "incompatibility"))
        {
          loop.abort.store(true);
        }
      }
    });
  if (loop.abort.load())
  {
    throw Aborted();
  }
}

// Counters and timings of the table (DESIGN §4.2): the wall time of the parallel loop is
// split between candidates and raster + BFS in proportion to the threads' time in each.
void add_statistics(const FaceLoop& loop,
  double t_build,
  double t_parallel,
  double t_total,
  IncompatibilityTable& table)
{
  for (const ChunkCounts& counts : loop.counts)
  {
    table.n_candidates += counts.n_hits;
    table.n_coarse_faces += counts.n_coarse;
  }
  double tc = 0, trb = 0;
  for (const Workspace& ws : loop.workspaces)
  {
    tc += ws.t_candidates;
    trb += ws.t_raster;
  }
  const double share = (tc + trb) > 0 ? tc / (tc + trb) : 0.0;
  table.seconds_candidates = t_build + share * t_parallel;
  table.seconds_raster_bfs = (1.0 - share) * t_parallel + t_total - t_build - t_parallel;
}

// The mesh, its adjacency and the radii with the faces in Morton order of their centroids
// and the vertices in order of first use, for memory locality: the loop reads the slots of
// a neighbourhood of A, which the input's numbering may scatter. Exact: a face keeps its
// corners in their order, and neither the masks nor the BFS order depend on the ids.
struct Renumbered
{
  TriangleMesh mesh;
  FaceAdjacency adjacency;
  std::vector<double> radius;
  std::vector<std::uint32_t> original; // input id of each face
};

Renumbered renumber_faces(const TriangleMesh& mesh,
  const FaceAdjacency& adjacency,
  const std::vector<double>& face_radius)
{
  const std::size_t nf = mesh.n_faces();
  std::vector<Vec3> centroids(nf);
  for (std::size_t f = 0; f < nf; ++f)
  {
    centroids[f] = (mesh.corner(f, 0) + mesh.corner(f, 1) + mesh.corner(f, 2)) / 3.0;
  }
  Renumbered r;
  r.original = detail::morton_order(centroids);
  std::vector<std::uint32_t> rank(nf), vertex(mesh.n_vertices(), kNone);
  r.mesh.triangles.resize(nf);
  r.adjacency.adjacent.resize(3 * nf);
  r.radius.resize(nf);
  for (std::uint32_t i = 0; i < nf; ++i)
  {
    rank[r.original[i]] = i;
  }
  for (std::uint32_t i = 0; i < nf; ++i)
  {
    const std::uint32_t f = r.original[i];
    r.radius[i] = face_radius[f];
    for (int k = 0; k < 3; ++k)
    {
      const std::uint32_t v = mesh.triangles[f][k];
      if (vertex[v] == kNone)
      {
        vertex[v] = static_cast<std::uint32_t>(r.mesh.points.size());
        r.mesh.points.push_back(mesh.points[v]);
      }
      r.mesh.triangles[i][k] = vertex[v];
      const std::uint32_t g = adjacency.adjacent[3 * f + k];
      r.adjacency.adjacent[3 * i + k] = g == kNone ? kNone : rank[g];
    }
  }
  return r;
}

// The sources (DESIGN §4.2.1), on the renumbered mesh (faces in Morton order): per face the
// source of its cluster. A face not yet in a cluster starts one and takes, breadth-first
// through edges, the faces not yet in a cluster whose centroids lie within
// fraction * r of its own. Sequential, O(F). fraction <= 0: every face is a source.
std::vector<std::uint32_t> cluster_sources(const Renumbered& r, double fraction)
{
  const auto nf = static_cast<std::uint32_t>(r.mesh.n_faces());
  std::vector<std::uint32_t> source(nf, kNone);
  if (!(fraction > 0))
  {
    std::iota(source.begin(), source.end(), 0u);
    return source;
  }
  std::vector<Vec3> centroid(nf), normal(nf);
  for (std::uint32_t f = 0; f < nf; ++f)
  {
    centroid[f] = (r.mesh.corner(f, 0) + r.mesh.corner(f, 1) + r.mesh.corner(f, 2)) / 3.0;
    normal[f] = face_normal(r.mesh, f);
  }
  std::vector<std::uint32_t> queue;
  for (std::uint32_t f = 0; f < nf; ++f)
  {
    if (source[f] != kNone)
    {
      continue;
    }
    const double d = fraction * r.radius[f], d2 = d * d;
    source[f] = f;
    queue.assign(1, f);
    for (std::size_t qi = 0; qi < queue.size(); ++qi)
    {
      for (int k = 0; k < 3; ++k)
      {
        const std::uint32_t g = r.adjacency.adjacent[3 * queue[qi] + k];
        if (g != kNone && source[g] == kNone && squared_distance(centroid[g], centroid[f]) <= d2 &&
          dot(normal[g], normal[f]) >= kClusterMinCosine &&
          r.radius[g] <= kClusterMaxRadiusRatio * r.radius[f] &&
          r.radius[f] <= kClusterMaxRadiusRatio * r.radius[g])
        {
          source[g] = f;
          queue.push_back(g);
        }
      }
    }
  }
  return source;
}

} // namespace

IncompatibilityTable compute_incompatibility(const TriangleMesh& mesh,
  const FaceAdjacency& adjacency,
  const std::vector<double>& face_radius,
  const CompatibilityParams& params)
{
  check_incompatibility_inputs(mesh, adjacency, face_radius);
  if (!(params.source_spacing >= 0 && params.source_spacing <= 1))
  {
    throw InvalidInput("compute_incompatibility: source_spacing must be in [0, 1]");
  }
  const auto t_start = Clock::now();
  const Renumbered r = renumber_faces(mesh, adjacency, face_radius);
  const detail::EdgeIds edges = detail::compute_edge_ids(r.mesh, r.adjacency);
  const std::vector<RValue> boxes = face_boxes(r.mesh);
  const RTree tree(boxes.begin(), boxes.end());
  const std::vector<double> shortcut = shortcut_edges(r.mesh);
  const std::vector<std::uint32_t> source = cluster_sources(r, params.source_spacing);
  std::vector<std::uint32_t> sources;
  for (std::uint32_t f = 0; f < source.size(); ++f)
  {
    if (source[f] == f)
    {
      sources.push_back(f);
    }
  }
  const double t_build = seconds_since(t_start);

  const Context context{ r.mesh,
    r.adjacency,
    r.radius,
    params,
    edges,
    boxes,
    tree,
    shortcut,
    r.original,
    params.compat_mode == CompatibilityMode::Flags };
  FaceLoop loop(sources.size());
  const auto t_loop = Clock::now();
  test_all_faces(context, sources, loop);
  const double t_parallel = seconds_since(t_loop);

  IncompatibilityTable table;
  build_table(loop.found, mesh.n_faces(), table);
  table.n_sources = sources.size();
  if (sources.size() < source.size())
  {
    table.source.resize(source.size());
    for (std::size_t f = 0; f < source.size(); ++f)
    {
      table.source[r.original[f]] = r.original[source[f]];
    }
    // A face its own source finds incompatible leaves the cluster (a cluster of its own,
    // not tested), so that no cluster holds a pair of the table.
    for (std::uint32_t f = 0; f < table.source.size(); ++f)
    {
      if (table.source[f] != f && table.incompatible(table.source[f], f))
      {
        table.source[f] = f;
      }
    }
  }
  add_statistics(loop, t_build, t_parallel, seconds_since(t_start), table);
  return table;
}

} // namespace kcvt
