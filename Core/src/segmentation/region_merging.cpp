// Region merging with cannot-link sets (paper Algorithm 1, DESIGN §4.4).
#include "kcvt/segmentation.h"

#include "kcvt/errors.h"
#include "kcvt/parallel.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <queue>
#include <tuple>
#include <unordered_map>
#include <unordered_set>

namespace kcvt
{

namespace
{

// Regions over current roots. Written here rather than reusing detail::UnionFind because
// the surviving root of a merge must be the one with the larger cannot-link/adjacency sets
// (small-to-large renaming), which union by face count does not give.
// The clusters of IncompatibilityTable::source (DESIGN §4.2.1): the faces of each source,
// in increasing order. Without sources every face is a cluster of its own.
struct Clusters
{
  explicit Clusters(const IncompatibilityTable& table, std::size_t nf)
    : source(table.source)
  {
    if (source.empty())
    {
      return;
    }
    offsets.assign(nf + 1, 0);
    for (std::uint32_t s : source)
    {
      ++offsets[s + 1];
    }
    for (std::size_t f = 0; f < nf; ++f)
    {
      offsets[f + 1] += offsets[f];
      if (source[f] == f)
      {
        roots.push_back(static_cast<std::uint32_t>(f));
      }
    }
    members.resize(nf);
    std::vector<std::uint32_t> fill(offsets.begin(), offsets.end() - 1);
    for (std::size_t f = 0; f < nf; ++f)
    {
      members[fill[source[f]]++] = static_cast<std::uint32_t>(f);
    }
  }
  bool empty() const { return source.empty(); }
  std::uint32_t of(std::uint32_t f) const { return source.empty() ? f : source[f]; }
  // Calls body(f) for every face of the cluster of source x.
  template <class Body>
  void for_members(std::uint32_t x, const Body& body) const
  {
    if (source.empty())
    {
      body(x);
      return;
    }
    for (std::uint32_t i = offsets[x]; i < offsets[x + 1]; ++i)
    {
      body(members[i]);
    }
  }

  const std::vector<std::uint32_t>& source;
  std::vector<std::uint32_t> offsets, members, roots;
};

class Regions
{
public:
  // One region per cluster (per face without sources); each region's sets are built by
  // one thread. Nothing when \p build is false (see unconstrained()).
  Regions(const TriangleMesh& mesh,
    const FaceAdjacency& adjacency,
    const IncompatibilityTable& table,
    const Clusters& clusters,
    int threads,
    bool build)
    : parent_(build ? mesh.n_faces() : 0)
    , area_(parent_.size())
    , cl_(parent_.size())
    , adj_(parent_.size())
  {
    if (!build)
    {
      return;
    }
    if (clusters.empty())
    {
      parallel_for(
        mesh.n_faces(), threads, [&](std::size_t f) { init_face(mesh, adjacency, table, f); });
      return;
    }
    parallel_for(clusters.roots.size(),
      threads,
      [&](std::size_t i) { init_cluster(mesh, adjacency, table, clusters, clusters.roots[i]); });
  }

  std::uint32_t find(std::uint32_t x)
  {
    while (parent_[x] != x)
    {
      parent_[x] = parent_[parent_[x]];
      x = parent_[x];
    }
    return x;
  }
  bool is_root(std::uint32_t x) const { return parent_[x] == x; }
  // Number of roots root x has an incompatible pair with.
  std::size_t n_cannot_link(std::uint32_t x) const { return cl_[x].size(); }
  // Λ_a ⊕ Λ_b for current roots: no face of a is incompatible with a face of b.
  bool compatible(std::uint32_t a, std::uint32_t b) const { return cl_[a].count(b) == 0; }
  double area(std::uint32_t x) const { return area_[x]; }
  const std::unordered_map<std::uint32_t, double>& neighbours(std::uint32_t x) const
  {
    return adj_[x];
  }
  // Shared boundary length of two current roots (0 when not adjacent).
  double shared(std::uint32_t a, std::uint32_t b) const
  {
    const auto it = adj_[a].find(b);
    return it == adj_[a].end() ? 0.0 : it->second;
  }

  // Merges two compatible roots; calls touched(r, c, length) for every neighbour c whose
  // shared length with the new root r changed. Returns r.
  template <class Touched>
  std::uint32_t merge(std::uint32_t a, std::uint32_t b, const Touched& touched)
  {
    const std::size_t wa = cl_[a].size() + adj_[a].size();
    const std::size_t wb = cl_[b].size() + adj_[b].size();
    const bool keep_a = wa > wb || (wa == wb && a < b);
    const std::uint32_t r = keep_a ? a : b, o = keep_a ? b : a;
    parent_[o] = r;
    area_[r] += area_[o];
    for (std::uint32_t c : cl_[o])
    {
      cl_[c].erase(o);
      cl_[c].insert(r);
      cl_[r].insert(c);
    }
    std::unordered_set<std::uint32_t>().swap(cl_[o]);
    adj_[r].erase(o);
    for (const auto& [c, len] : adj_[o])
    {
      if (c == r)
      {
        continue;
      }
      adj_[c].erase(o);
      const double l = (adj_[c][r] += len);
      adj_[r][c] = l;
      touched(r, c, l);
    }
    std::unordered_map<std::uint32_t, double>().swap(adj_[o]);
    return r;
  }

private:
  void init_face(const TriangleMesh& mesh,
    const FaceAdjacency& adjacency,
    const IncompatibilityTable& table,
    std::size_t f)
  {
    parent_[f] = static_cast<std::uint32_t>(f);
    area_[f] = face_area(mesh, f);
    for (int k = 0; k < 3; ++k)
    {
      const std::uint32_t g = adjacency.adjacent[3 * f + k];
      if (g != kNone && g != f)
      {
        adj_[f][g] += distance(mesh.corner(f, k), mesh.corner(f, (k + 1) % 3));
      }
    }
    if (!table.offsets.empty() && table.offsets[f + 1] > table.offsets[f])
    {
      cl_[f].reserve(table.offsets[f + 1] - table.offsets[f]);
      for (std::uint32_t i = table.offsets[f]; i < table.offsets[f + 1]; ++i)
      {
        cl_[f].insert(table.neighbors[i]);
      }
    }
  }

  // The region of the cluster of source x: its area, the shared lengths with the adjacent
  // clusters and the clusters holding a face of its faces' rows.
  void init_cluster(const TriangleMesh& mesh,
    const FaceAdjacency& adjacency,
    const IncompatibilityTable& table,
    const Clusters& clusters,
    std::uint32_t x)
  {
    clusters.for_members(x,
      [&](std::uint32_t f)
      {
        parent_[f] = x;
        area_[x] += face_area(mesh, f);
        for (int k = 0; k < 3; ++k)
        {
          const std::uint32_t g = adjacency.adjacent[3 * f + k];
          if (g != kNone && clusters.of(g) != x)
          {
            adj_[x][clusters.of(g)] += distance(mesh.corner(f, k), mesh.corner(f, (k + 1) % 3));
          }
        }
        for (std::uint32_t i = table.offsets[f]; i < table.offsets[f + 1]; ++i)
        {
          const std::uint32_t y = clusters.of(table.neighbors[i]);
          if (y != x)
          {
            cl_[x].insert(y);
          }
        }
      });
  }

  std::vector<std::uint32_t> parent_;
  std::vector<double> area_;
  std::vector<std::unordered_set<std::uint32_t>> cl_;
  std::vector<std::unordered_map<std::uint32_t, double>> adj_;
};

// Heap entry of an adjacent pair: longest shared border first, then smaller ids.
struct PairEntry
{
  double length;
  std::uint32_t a, b; // a < b
  bool operator<(const PairEntry& o) const
  {
    return std::tie(length, o.a, o.b) < std::tie(o.length, a, b);
  }
};

// Regions::merge callback for the loops that keep no heap.
struct IgnoreTouched
{
  void operator()(std::uint32_t, std::uint32_t, double) const {}
};

// An empty table constrains nothing: Algorithm 1 (any order) then merges every edge-connected
// set of faces into one region, the small-region joins find no neighbour, and the regions
// need not be built (label_components()).
bool unconstrained(const IncompatibilityTable& table)
{
  return table.neighbors.empty();
}

// The state of one merge_compatible_regions() run, handed from phase to phase.
struct MergeState
{
  MergeState(const TriangleMesh& m,
    const FaceAdjacency& a,
    const IncompatibilityTable& t,
    const MergeParams& p)
    : mesh(m)
    , adjacency(a)
    , table(t)
    , params(p)
    , clusters(t, m.n_faces())
    , regions(m, a, t, clusters, p.threads, !unconstrained(t))
  {
  }

  const TriangleMesh& mesh;
  const FaceAdjacency& adjacency;
  const IncompatibilityTable& table;
  const MergeParams& params;
  Clusters clusters;
  // Algorithm 1 and the small-region joins work on whole regions...
  Regions regions;
  // ...then boundary smoothing and dissolution move single faces: per-face region label
  // (a root of \c regions).
  std::vector<std::uint32_t> label;
  // Area below which a region is small (0 = no small-region handling).
  double threshold = 0;
  // Per final segment, its area (after split_into_segments()).
  std::vector<double> segment_area;
  RegionMerging result;
};

void check_merge_inputs(const TriangleMesh& mesh,
  const FaceAdjacency& adjacency,
  const IncompatibilityTable& table,
  const MergeParams& params)
{
  const std::size_t nf = mesh.n_faces();
  if (adjacency.adjacent.size() != 3 * nf ||
    (!table.offsets.empty() && table.offsets.size() != nf + 1))
  {
    throw InvalidInput("merge_compatible_regions: adjacency/table do not match the mesh");
  }
  if (!table.source.empty())
  {
    bool ok = table.source.size() == nf && !table.offsets.empty();
    for (std::size_t f = 0; ok && f < nf; ++f)
    {
      ok = table.source[f] < nf && table.source[table.source[f]] == table.source[f];
    }
    if (!ok)
    {
      throw InvalidInput("merge_compatible_regions: the table's sources do not match the mesh");
    }
  }
  if (!(params.min_region_area >= 0) || !(params.min_region_seeds >= 0))
  {
    throw InvalidInput("merge_compatible_regions: thresholds must be >= 0");
  }
}

// True when no face of row f of the table is labelled q.
bool row_avoids_label(const IncompatibilityTable& table,
  const std::vector<std::uint32_t>& label,
  std::uint32_t f,
  std::uint32_t q)
{
  for (std::uint32_t i = table.offsets[f]; i < table.offsets[f + 1]; ++i)
  {
    if (label[table.neighbors[i]] == q)
    {
      return false;
    }
  }
  return true;
}

// True when face f is compatible with every face labelled q: neither its row nor, with
// sources, its source's row holds one (an empty table constrains nothing).
bool compatible_with_label(const IncompatibilityTable& table,
  const std::vector<std::uint32_t>& label,
  std::uint32_t f,
  std::uint32_t q)
{
  if (table.offsets.empty())
  {
    return true;
  }
  const std::uint32_t src = table.source.empty() ? f : table.source[f];
  return row_avoids_label(table, label, f, q) &&
    (src == f || row_avoids_label(table, label, src, q));
}

// One region of MergeOrder::SeededGrowth: from \p seed, takes every compatible edge
// neighbour that is still a region of its own, breadth-first.
void grow_region(MergeState& s,
  std::uint32_t seed,
  std::vector<std::uint8_t>& grown,
  std::vector<std::uint32_t>& queue)
{
  std::uint32_t root = seed;
  grown[seed] = 1;
  queue.assign(1, seed);
  for (std::size_t qi = 0; qi < queue.size(); ++qi)
  {
    s.clusters.for_members(queue[qi],
      [&](std::uint32_t c)
      {
        for (int k = 0; k < 3; ++k)
        {
          const std::uint32_t e = s.adjacency.adjacent[3 * c + k];
          const std::uint32_t g = e == kNone ? kNone : s.clusters.of(e);
          if (g == kNone || grown[g] || !s.regions.is_root(g))
          {
            continue; // g already belongs to a region (this one or an earlier one)
          }
          if (s.regions.compatible(root, g))
          {
            root = s.regions.merge(root, g, IgnoreTouched{});
            grown[g] = 1;
            queue.push_back(g);
            ++s.result.n_merges;
          }
        }
      });
  }
}

// The growing phase of MergeOrder::SeededGrowth: faces with more incompatible partners
// seed first (ties by face index).
void grow_seeded_regions(MergeState& s)
{
  const std::size_t nf = s.mesh.n_faces();
  const IncompatibilityTable& table = s.table;
  std::vector<std::uint32_t> seeds(nf);
  std::iota(seeds.begin(), seeds.end(), 0u);
  // The number of incompatible partners of a face (of a cluster, counted in clusters).
  std::vector<std::size_t> partners(nf, 0);
  for (std::uint32_t f = 0; f < nf && !table.offsets.empty(); ++f)
  {
    partners[f] =
      s.clusters.empty() ? table.offsets[f + 1] - table.offsets[f] : s.regions.n_cannot_link(f);
  }
  std::stable_sort(seeds.begin(),
    seeds.end(),
    [&](std::uint32_t a, std::uint32_t b) { return partners[a] > partners[b]; });
  std::vector<std::uint8_t> grown(nf, 0);
  std::vector<std::uint32_t> queue;
  for (std::uint32_t seed : seeds)
  {
    if (grown[seed] || !s.regions.is_root(seed) || s.regions.neighbours(seed).empty())
    {
      grown[seed] = 1;
      continue;
    }
    grow_region(s, seed, grown, queue);
  }
}

// Algorithm 1 with a max-heap of adjacent region pairs by shared border length. When it
// ends, every pair of adjacent regions is incompatible.
void merge_by_boundary_length(MergeState& s)
{
  const auto nf = static_cast<std::uint32_t>(s.mesh.n_faces());
  std::priority_queue<PairEntry> heap;
  for (std::uint32_t f = 0; f < nf; ++f)
  {
    for (const auto& [g, len] : s.regions.neighbours(f))
    {
      if (f < g)
      {
        heap.push({ len, f, g });
      }
    }
  }
  auto push = [&](std::uint32_t r, std::uint32_t c, double l) {
    heap.push({ l, std::min(r, c), std::max(r, c) });
  };
  while (!heap.empty())
  {
    const PairEntry e = heap.top();
    heap.pop();
    // Stale entries: a side is no longer a root, or the shared length changed since.
    if (!s.regions.is_root(e.a) || !s.regions.is_root(e.b) ||
      s.regions.shared(e.a, e.b) != e.length)
    {
      continue;
    }
    if (s.regions.compatible(e.a, e.b))
    {
      s.regions.merge(e.a, e.b, push);
      ++s.result.n_merges;
    }
  }
}

// The paper's Algorithm 1: foreach region, foreach neighbour (by increasing root id), merge
// when compatible; repeated until a sweep merges nothing.
void merge_by_sweeps(MergeState& s)
{
  const auto nf = static_cast<std::uint32_t>(s.mesh.n_faces());
  Regions& regions = s.regions;
  std::vector<std::uint32_t> visited(nf, 0), snapshot;
  std::uint32_t sweep = 0;
  bool merged = true;
  while (merged)
  {
    merged = false;
    ++sweep;
    for (std::uint32_t f = 0; f < nf; ++f)
    {
      std::uint32_t x = regions.find(f);
      if (visited[x] == sweep)
      {
        continue;
      }
      visited[x] = sweep;
      snapshot.clear();
      for (const auto& kv : regions.neighbours(x))
      {
        snapshot.push_back(kv.first);
      }
      std::sort(snapshot.begin(), snapshot.end());
      for (std::uint32_t c : snapshot)
      {
        x = regions.find(x);
        const std::uint32_t y = regions.find(c);
        if (x != y && regions.compatible(x, y))
        {
          x = regions.merge(x, y, IgnoreTouched{});
          visited[x] = sweep;
          merged = true;
          ++s.result.n_merges;
        }
      }
    }
  }
}

// Area below which a region is small: min_region_area, raised to min_region_seeds
// predicted cells when n_samples > 0.
double small_region_threshold(const TriangleMesh& mesh, const MergeParams& params)
{
  double threshold = params.min_region_area;
  if (params.n_samples > 0)
  {
    threshold =
      std::max(threshold, params.min_region_seeds * surface_area(mesh) / double(params.n_samples));
  }
  return threshold;
}

// Small regions, smallest first, join the compatible neighbour with the longest shared
// border (ties: smaller root). Those without a compatible neighbour are left to
// dissolve_small_regions(). Each of the three orders runs Algorithm 1 until no adjacent
// pair is compatible (cannot-link sets only grow), so after them this finds no compatible
// neighbour; it stays as the paper's post-pass for an Algorithm 1 stopped early.
void join_small_regions(MergeState& s)
{
  if (!(s.threshold > 0))
  {
    return;
  }
  const auto nf = static_cast<std::uint32_t>(s.mesh.n_faces());
  Regions& regions = s.regions;
  using Small = std::pair<double, std::uint32_t>; // (area, root), smallest first
  std::priority_queue<Small, std::vector<Small>, std::greater<Small>> small;
  for (std::uint32_t f = 0; f < nf; ++f)
  {
    if (regions.is_root(f) && regions.area(f) < s.threshold)
    {
      small.push({ regions.area(f), f });
    }
  }
  while (!small.empty())
  {
    const Small e = small.top();
    small.pop();
    const std::uint32_t x = e.second;
    if (!regions.is_root(x) || regions.area(x) != e.first || regions.area(x) >= s.threshold)
    {
      continue;
    }
    std::uint32_t best = kNone;
    double best_len = -1;
    for (const auto& [c, len] : regions.neighbours(x))
    {
      if (regions.compatible(x, c) && (len > best_len || (len == best_len && c < best)))
      {
        best = c;
        best_len = len;
      }
    }
    if (best == kNone)
    {
      continue;
    }
    const std::uint32_t r = regions.merge(x, best, IgnoreTouched{});
    ++s.result.n_merges;
    if (regions.area(r) < s.threshold)
    {
      small.push({ regions.area(r), r });
    }
  }
}

// Per-face labels without constraints: the edge-connected components, each labelled by its
// smallest face (what Algorithm 1 and label_faces() give then, up to the label values,
// which only split_into_segments() and the post-passes compare).
void label_components(MergeState& s)
{
  const auto nf = static_cast<std::uint32_t>(s.mesh.n_faces());
  s.label.assign(nf, kNone);
  std::vector<std::uint32_t> stack;
  for (std::uint32_t f = 0; f < nf; ++f)
  {
    if (s.label[f] != kNone)
    {
      continue;
    }
    s.label[f] = f;
    stack.assign(1, f);
    while (!stack.empty())
    {
      const std::uint32_t c = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k)
      {
        const std::uint32_t g = s.adjacency.adjacent[3 * c + k];
        if (g != kNone && s.label[g] == kNone)
        {
          s.label[g] = f;
          stack.push_back(g);
          ++s.result.n_merges;
        }
      }
    }
  }
}

// Per-face labels from the regions (from here on single faces move).
void label_faces(MergeState& s)
{
  const auto nf = static_cast<std::uint32_t>(s.mesh.n_faces());
  s.label.resize(nf);
  for (std::uint32_t f = 0; f < nf; ++f)
  {
    s.label[f] = s.regions.find(f);
  }
}

// The region a leaf face f (at most one edge neighbour with its own label) would move to:
// the first label other than its own that holds two of its edge neighbours; kNone if none.
std::uint32_t smoothing_target(const MergeState& s, std::uint32_t f)
{
  const std::vector<std::uint32_t>& label = s.label;
  std::uint32_t nb[3];
  int n_own = 0;
  for (int k = 0; k < 3; ++k)
  {
    nb[k] = s.adjacency.adjacent[3 * f + k];
    nb[k] = nb[k] == kNone ? kNone : label[nb[k]];
    n_own += nb[k] == label[f];
  }
  if (n_own > 1)
  {
    return kNone;
  }
  std::uint32_t q = kNone;
  for (int k = 0; k < 3 && q == kNone; ++k)
  {
    if (nb[k] != kNone && nb[k] != label[f] && nb[k] == nb[(k + 1) % 3])
    {
      q = nb[k];
    }
    else if (nb[k] != kNone && nb[k] != label[f] && nb[k] == nb[(k + 2) % 3])
    {
      q = nb[k];
    }
  }
  return q;
}

// Boundary smoothing (MergeParams::smooth_passes): leaf faces move, in face order, to the
// region holding two of their edges when compatible with all of it.
void smooth_boundaries(MergeState& s)
{
  const auto nf = static_cast<std::uint32_t>(s.mesh.n_faces());
  for (int pass = 0; pass < s.params.smooth_passes; ++pass)
  {
    std::size_t moved = 0;
    for (std::uint32_t f = 0; f < nf; ++f)
    {
      const std::uint32_t q = smoothing_target(s, f);
      if (q != kNone && compatible_with_label(s.table, s.label, f, q))
      {
        s.label[f] = q;
        ++moved;
      }
    }
    s.result.n_moved_faces += moved;
    if (moved == 0)
    {
      break;
    }
  }
}

// Where face f of the small region \p own may go: the edge-adjacent region it is compatible
// with that is best by (not small, shared edges with f, area, smaller label); kNone if none.
std::uint32_t dissolve_target(const MergeState& s,
  const std::vector<double>& label_area,
  std::uint32_t f,
  std::uint32_t own)
{
  const std::vector<std::uint32_t>& label = s.label;
  std::uint32_t best = kNone;
  std::tuple<bool, int, double, std::uint32_t> best_key{ false, 0, 0.0, 0 };
  for (int k = 0; k < 3; ++k)
  {
    const std::uint32_t g = s.adjacency.adjacent[3 * f + k];
    if (g == kNone || label[g] == own)
    {
      continue;
    }
    const std::uint32_t q = label[g];
    int shared = 0;
    for (int j = 0; j < 3; ++j)
    {
      const std::uint32_t h = s.adjacency.adjacent[3 * f + j];
      shared += h != kNone && label[h] == q;
    }
    const auto key = std::make_tuple(label_area[q] >= s.threshold,
      shared,
      label_area[q],
      std::numeric_limits<std::uint32_t>::max() - q);
    if (best != kNone && key <= best_key)
    {
      continue;
    }
    if (compatible_with_label(s.table, label, f, q))
    {
      best = q;
      best_key = key;
    }
  }
  return best;
}

// Small regions that could not join a neighbour as a whole are dissolved face by face, in
// face order, for up to MergeParams::dissolve_passes passes: a face moves to an adjacent
// region it is compatible with (dissolve_target()). What is left stays (and is flagged).
void dissolve_small_regions(MergeState& s)
{
  if (!(s.threshold > 0))
  {
    return;
  }
  const auto nf = static_cast<std::uint32_t>(s.mesh.n_faces());
  std::vector<std::uint32_t>& label = s.label;
  std::vector<double> label_area(nf, 0.0);
  for (std::uint32_t f = 0; f < nf; ++f)
  {
    label_area[label[f]] += face_area(s.mesh, f);
  }
  for (int pass = 0; pass < s.params.dissolve_passes; ++pass)
  {
    std::size_t moved = 0;
    for (std::uint32_t f = 0; f < nf; ++f)
    {
      const std::uint32_t own = label[f];
      if (label_area[own] >= s.threshold)
      {
        continue;
      }
      const std::uint32_t best = dissolve_target(s, label_area, f, own);
      if (best != kNone)
      {
        const double a = face_area(s.mesh, f);
        label[f] = best;
        label_area[own] -= a;
        label_area[best] += a;
        ++moved;
      }
    }
    s.result.n_moved_faces += moved;
    if (moved == 0)
    {
      break;
    }
  }
}

// Final regions: edge-connected components of the labels (moves may split a region),
// numbered by increasing smallest face index, with their areas.
void split_into_segments(MergeState& s)
{
  const auto nf = static_cast<std::uint32_t>(s.mesh.n_faces());
  RegionMerging& result = s.result;
  result.segment.assign(nf, kNone);
  std::vector<std::uint32_t> stack;
  for (std::uint32_t f = 0; f < nf; ++f)
  {
    if (result.segment[f] != kNone)
    {
      continue;
    }
    const auto id = static_cast<std::uint32_t>(result.n_segments++);
    double area = 0;
    result.segment[f] = id;
    stack.assign(1, f);
    while (!stack.empty())
    {
      const std::uint32_t c = stack.back();
      stack.pop_back();
      area += face_area(s.mesh, c);
      for (int k = 0; k < 3; ++k)
      {
        const std::uint32_t g = s.adjacency.adjacent[3 * c + k];
        if (g != kNone && result.segment[g] == kNone && s.label[g] == s.label[c])
        {
          result.segment[g] = id;
          stack.push_back(g);
        }
      }
    }
    s.segment_area.push_back(area);
  }
}

// The edge-adjacent segment (through \p root) with the longest border shared with segment
// \p seg (ties: the smaller id); kNone when \p seg has no edge neighbour.
template <class Root>
std::uint32_t longest_border_neighbour(const TriangleMesh& mesh,
  const FaceAdjacency& adjacency,
  const std::vector<std::uint32_t>& segment,
  std::uint32_t seg,
  const Root& root)
{
  std::map<std::uint32_t, double> border; // neighbour segment -> shared length
  for (std::size_t f = 0; f < mesh.n_faces(); ++f)
  {
    if (root(segment[f]) != seg)
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      const std::uint32_t g = adjacency.adjacent[3 * f + k];
      if (g != kNone && root(segment[g]) != seg)
      {
        border[root(segment[g])] += distance(mesh.corner(f, k), mesh.corner(f, (k + 1) % 3));
      }
    }
  }
  std::uint32_t best = kNone;
  double best_len = -1;
  for (const auto& [q, len] : border)
  {
    if (len > best_len)
    {
      best = q;
      best_len = len;
    }
  }
  return best;
}

// Segments smaller than min_segment_seeds predicted cells cannot be remeshed: no Voronoi
// vertex falls in them, and the stitcher would drop them and bridge over them anyway.
// Each one (smallest first) joins the edge-adjacent segment with the longest shared
// border, compatibility aside; then the segments are renumbered by increasing smallest
// face index. segment_area is updated.
void absorb_sub_cell_segments(const TriangleMesh& mesh,
  const FaceAdjacency& adjacency,
  const MergeParams& params,
  std::vector<std::uint32_t>& segment,
  std::vector<double>& segment_area)
{
  if (params.n_samples == 0 || !(params.min_segment_seeds > 0) || segment_area.size() < 2)
  {
    return;
  }
  const double cell = params.min_segment_seeds * surface_area(mesh) / double(params.n_samples);
  const std::size_t n = segment_area.size();
  // target[s]: the segment s was absorbed into. A plain forest rather than
  // detail::UnionFind, whose union by size would not keep the chosen neighbour as root.
  std::vector<std::uint32_t> target(n);
  std::iota(target.begin(), target.end(), 0u);
  const auto root = [&](std::uint32_t x)
  {
    while (target[x] != x)
    {
      x = target[x];
    }
    return x;
  };
  std::vector<double> area = segment_area;
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(),
    order.end(),
    [&](std::uint32_t a, std::uint32_t b) { return area[a] < area[b]; });
  bool merged = false;
  for (std::uint32_t s : order)
  {
    if (root(s) != s || area[s] >= cell)
    {
      continue;
    }
    const std::uint32_t best = longest_border_neighbour(mesh, adjacency, segment, s, root);
    if (best == kNone)
    {
      continue; // a whole component of S: it stays
    }
    target[s] = best;
    area[best] += area[s];
    merged = true;
  }
  if (!merged)
  {
    return;
  }
  std::vector<std::uint32_t> renumber(n, kNone);
  std::uint32_t next = 0;
  segment_area.clear();
  for (std::size_t f = 0; f < mesh.n_faces(); ++f)
  {
    const std::uint32_t r = root(segment[f]);
    if (renumber[r] == kNone)
    {
      renumber[r] = next++;
      segment_area.push_back(0.0);
    }
    segment[f] = renumber[r];
    segment_area[segment[f]] += face_area(mesh, f);
  }
}

// RegionMerging::flagged: the final segments still below the small-region threshold.
void flag_small_segments(MergeState& s)
{
  RegionMerging& result = s.result;
  result.n_segments = s.segment_area.size();
  for (std::uint32_t seg = 0; seg < result.n_segments; ++seg)
  {
    if (s.segment_area[seg] < s.threshold)
    {
      result.flagged.push_back(seg);
    }
  }
  std::sort(result.flagged.begin(), result.flagged.end());
}

} // namespace

RegionMerging merge_compatible_regions(const TriangleMesh& mesh,
  const FaceAdjacency& adjacency,
  const IncompatibilityTable& table,
  const MergeParams& params)
{
  check_merge_inputs(mesh, adjacency, table, params);
  report_progress(params.progress, 0.0, "region merging");
  MergeState s(mesh, adjacency, table, params);

  s.threshold = small_region_threshold(mesh, params);
  if (unconstrained(table))
  {
    label_components(s);
  }
  else
  {
    // Algorithm 1.
    if (params.order == MergeOrder::SeededGrowth)
    {
      grow_seeded_regions(s);
    }
    if (params.order == MergeOrder::BoundaryLength || params.order == MergeOrder::SeededGrowth)
    {
      merge_by_boundary_length(s);
    }
    else
    {
      merge_by_sweeps(s);
    }
    // The small-region joins, then per-face labels.
    join_small_regions(s);
    label_faces(s);
  }
  report_progress(params.progress, 0.8, "region merging");

  // Post-passes: boundary smoothing, final segments.
  smooth_boundaries(s);
  dissolve_small_regions(s);
  split_into_segments(s);
  absorb_sub_cell_segments(mesh, adjacency, params, s.result.segment, s.segment_area);
  flag_small_segments(s);
  report_progress(params.progress, 1.0, "region merging");
  return std::move(s.result);
}

} // namespace kcvt
