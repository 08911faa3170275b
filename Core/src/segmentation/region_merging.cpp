// Region merging with cannot-link sets (paper Algorithm 1, DESIGN §4.4).
#include "kcvt/segmentation.h"

#include "kcvt/errors.h"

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
class Regions
{
public:
  Regions(const TriangleMesh& mesh,
    const FaceAdjacency& adjacency,
    const IncompatibilityTable& table)
    : parent_(mesh.n_faces())
    , area_(mesh.n_faces())
    , cl_(mesh.n_faces())
    , adj_(mesh.n_faces())
  {
    const std::size_t nf = mesh.n_faces();
    for (std::size_t f = 0; f < nf; ++f)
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
  //! Λ_a ⊕ Λ_b for current roots: no face of a is incompatible with a face of b.
  bool compatible(std::uint32_t a, std::uint32_t b) const { return cl_[a].count(b) == 0; }
  double area(std::uint32_t x) const { return area_[x]; }
  const std::unordered_map<std::uint32_t, double>& neighbours(std::uint32_t x) const
  {
    return adj_[x];
  }
  //! Shared boundary length of two current roots (0 when not adjacent).
  double shared(std::uint32_t a, std::uint32_t b) const
  {
    const auto it = adj_[a].find(b);
    return it == adj_[a].end() ? 0.0 : it->second;
  }

  //! Merges two compatible roots; calls touched(r, c, length) for every neighbour c whose
  //! shared length with the new root r changed. Returns r.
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

} // namespace

namespace
{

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
    std::map<std::uint32_t, double> border; // neighbour segment -> shared length
    for (std::size_t f = 0; f < mesh.n_faces(); ++f)
    {
      if (root(segment[f]) != s)
      {
        continue;
      }
      for (int k = 0; k < 3; ++k)
      {
        const std::uint32_t g = adjacency.adjacent[3 * f + k];
        if (g != kNone && root(segment[g]) != s)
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

} // namespace

RegionMerging merge_compatible_regions(const TriangleMesh& mesh,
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
  if (!(params.min_region_area >= 0) || !(params.min_region_seeds >= 0))
  {
    throw InvalidInput("merge_compatible_regions: thresholds must be >= 0");
  }
  RegionMerging result;
  report_progress(params.progress, 0.0, "region merging");
  Regions regions(mesh, adjacency, table);
  auto no_op = [](std::uint32_t, std::uint32_t, double) {};

  if (params.order == MergeOrder::SeededGrowth)
  {
    // Most constrained faces first; ties by face index.
    std::vector<std::uint32_t> seeds(nf);
    std::iota(seeds.begin(), seeds.end(), 0u);
    if (!table.offsets.empty())
    {
      std::stable_sort(seeds.begin(),
        seeds.end(),
        [&](std::uint32_t a, std::uint32_t b) {
          return table.offsets[a + 1] - table.offsets[a] > table.offsets[b + 1] - table.offsets[b];
        });
    }
    std::vector<std::uint8_t> grown(nf, 0);
    std::vector<std::uint32_t> queue;
    for (std::uint32_t seed : seeds)
    {
      if (grown[seed] || !regions.is_root(seed) || regions.neighbours(seed).empty())
      {
        grown[seed] = 1;
        continue;
      }
      std::uint32_t root = seed;
      grown[seed] = 1;
      queue.assign(1, seed);
      for (std::size_t qi = 0; qi < queue.size(); ++qi)
      {
        const std::uint32_t c = queue[qi];
        for (int k = 0; k < 3; ++k)
        {
          const std::uint32_t g = adjacency.adjacent[3 * c + k];
          if (g == kNone || grown[g] || !regions.is_root(g))
          {
            continue; // g already belongs to a region (this one or an earlier one)
          }
          if (regions.compatible(root, g))
          {
            root = regions.merge(root, g, no_op);
            grown[g] = 1;
            queue.push_back(g);
            ++result.n_merges;
          }
        }
      }
    }
  }
  if (params.order == MergeOrder::BoundaryLength || params.order == MergeOrder::SeededGrowth)
  {
    std::priority_queue<PairEntry> heap;
    for (std::uint32_t f = 0; f < nf; ++f)
    {
      for (const auto& [g, len] : regions.neighbours(f))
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
      if (!regions.is_root(e.a) || !regions.is_root(e.b) || regions.shared(e.a, e.b) != e.length)
      {
        continue;
      }
      if (regions.compatible(e.a, e.b))
      {
        regions.merge(e.a, e.b, push);
        ++result.n_merges;
      }
    }
  }
  else
  {
    // Paper: foreach region, foreach neighbour, merge when compatible; repeat until stable.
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
            x = regions.merge(x, y, no_op);
            visited[x] = sweep;
            merged = true;
            ++result.n_merges;
          }
        }
      }
    }
  }
  report_progress(params.progress, 0.8, "region merging");

  // Post-pass: small regions join the compatible neighbour with the longest shared border.
  double threshold = params.min_region_area;
  if (params.n_samples > 0)
  {
    threshold =
      std::max(threshold, params.min_region_seeds * surface_area(mesh) / double(params.n_samples));
  }
  std::unordered_set<std::uint32_t> flagged_roots;
  if (threshold > 0)
  {
    using Small = std::pair<double, std::uint32_t>; // (area, root), smallest first
    std::priority_queue<Small, std::vector<Small>, std::greater<Small>> small;
    for (std::uint32_t f = 0; f < nf; ++f)
    {
      if (regions.is_root(f) && regions.area(f) < threshold)
      {
        small.push({ regions.area(f), f });
      }
    }
    while (!small.empty())
    {
      const Small s = small.top();
      small.pop();
      const std::uint32_t x = s.second;
      if (!regions.is_root(x) || regions.area(x) != s.first || regions.area(x) >= threshold)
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
        flagged_roots.insert(x);
        continue;
      }
      const std::uint32_t r = regions.merge(x, best, no_op);
      ++result.n_merges;
      if (regions.area(r) < threshold)
      {
        small.push({ regions.area(r), r });
      }
    }
  }

  std::vector<std::uint32_t> label(nf);
  for (std::uint32_t f = 0; f < nf; ++f)
  {
    label[f] = regions.find(f);
  }

  // Boundary smoothing: leaf faces move to the region holding two of their edges.
  for (int pass = 0; pass < params.smooth_passes; ++pass)
  {
    std::size_t moved = 0;
    for (std::uint32_t f = 0; f < nf; ++f)
    {
      std::uint32_t nb[3];
      int n_own = 0;
      for (int k = 0; k < 3; ++k)
      {
        nb[k] = adjacency.adjacent[3 * f + k];
        nb[k] = nb[k] == kNone ? kNone : label[nb[k]];
        n_own += nb[k] == label[f];
      }
      if (n_own > 1)
      {
        continue;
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
      if (q == kNone)
      {
        continue;
      }
      bool ok = true;
      if (!table.offsets.empty())
      {
        for (std::uint32_t i = table.offsets[f]; i < table.offsets[f + 1] && ok; ++i)
        {
          ok = label[table.neighbors[i]] != q;
        }
      }
      if (ok)
      {
        label[f] = q;
        ++moved;
      }
    }
    result.n_moved_faces += moved;
    if (moved == 0)
    {
      break;
    }
  }

  // Small regions that could not join a neighbour as a whole are dissolved face by face:
  // a face moves to an adjacent region it is compatible with (preferring regions that are
  // not small, then more shared edges, then larger area). What is left stays flagged.
  std::vector<double> label_area;
  if (threshold > 0)
  {
    label_area.assign(nf, 0.0);
    for (std::uint32_t f = 0; f < nf; ++f)
    {
      label_area[label[f]] += face_area(mesh, f);
    }
    for (int pass = 0; pass < 8; ++pass)
    {
      std::size_t moved = 0;
      for (std::uint32_t f = 0; f < nf; ++f)
      {
        const std::uint32_t own = label[f];
        if (label_area[own] >= threshold)
        {
          continue;
        }
        std::uint32_t best = kNone;
        std::tuple<bool, int, double, std::uint32_t> best_key{ false, 0, 0.0, 0 };
        for (int k = 0; k < 3; ++k)
        {
          const std::uint32_t g = adjacency.adjacent[3 * f + k];
          if (g == kNone || label[g] == own)
          {
            continue;
          }
          const std::uint32_t q = label[g];
          int shared = 0;
          for (int j = 0; j < 3; ++j)
          {
            const std::uint32_t h = adjacency.adjacent[3 * f + j];
            shared += h != kNone && label[h] == q;
          }
          const auto key = std::make_tuple(label_area[q] >= threshold,
            shared,
            label_area[q],
            std::numeric_limits<std::uint32_t>::max() - q);
          if (best != kNone && key <= best_key)
          {
            continue;
          }
          bool ok = true;
          if (!table.offsets.empty())
          {
            for (std::uint32_t i = table.offsets[f]; i < table.offsets[f + 1] && ok; ++i)
            {
              ok = label[table.neighbors[i]] != q;
            }
          }
          if (ok)
          {
            best = q;
            best_key = key;
          }
        }
        if (best != kNone)
        {
          const double a = face_area(mesh, f);
          label[f] = best;
          label_area[own] -= a;
          label_area[best] += a;
          ++moved;
        }
      }
      result.n_moved_faces += moved;
      if (moved == 0)
      {
        break;
      }
    }
  }

  // Final regions: edge-connected components of the labels (moves may split a small
  // region), numbered by increasing smallest face index.
  result.segment.assign(nf, kNone);
  std::vector<double> segment_area;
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
      area += face_area(mesh, c);
      for (int k = 0; k < 3; ++k)
      {
        const std::uint32_t g = adjacency.adjacent[3 * c + k];
        if (g != kNone && result.segment[g] == kNone && label[g] == label[c])
        {
          result.segment[g] = id;
          stack.push_back(g);
        }
      }
    }
    segment_area.push_back(area);
  }
  absorb_sub_cell_segments(mesh, adjacency, params, result.segment, segment_area);
  result.n_segments = segment_area.size();
  for (std::uint32_t s = 0; s < result.n_segments; ++s)
  {
    if (segment_area[s] < threshold)
    {
      result.flagged.push_back(s);
    }
  }
  (void)flagged_roots;
  std::sort(result.flagged.begin(), result.flagged.end());
  report_progress(params.progress, 1.0, "region merging");
  return result;
}

} // namespace kcvt
