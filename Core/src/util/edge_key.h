#ifndef KCVT_SRC_UTIL_EDGE_KEY_H
#define KCVT_SRC_UTIL_EDGE_KEY_H
// 64-bit keys of mesh edges and vertex pairs (private to Core's .cpp files).

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace kcvt
{
namespace detail
{

//! The key of the directed pair (a, b): a in the high word, b in the low word.
inline std::uint64_t directed_edge_key(std::uint32_t a, std::uint32_t b)
{
  return (static_cast<std::uint64_t>(a) << 32) | b;
}

//! The key of the undirected edge {a, b}: the same for (a, b) and (b, a).
inline std::uint64_t edge_key(std::uint32_t a, std::uint32_t b)
{
  return directed_edge_key(std::min(a, b), std::max(a, b));
}

//! The first (high) and second (low) index of a key.
inline std::uint32_t edge_key_first(std::uint64_t key)
{
  return static_cast<std::uint32_t>(key >> 32);
}
inline std::uint32_t edge_key_second(std::uint64_t key)
{
  return static_cast<std::uint32_t>(key & 0xffffffffu);
}

//! One more than the largest corner index of \p triangles (0 when there is none).
inline std::size_t corner_bound(const std::vector<std::array<std::uint32_t, 3>>& triangles)
{
  std::uint32_t m = 0;
  for (const auto& t : triangles)
  {
    m = std::max({ m, t[0], t[1], t[2] });
  }
  return triangles.empty() ? 0 : std::size_t(m) + 1;
}

//! Sorts \p items by low(item) (in [0, n)), then by \p less among those of one low(item),
//! as std::sort(items, by (low, less)) would: a counting sort by low(item), then a sort of
//! each bucket (an insertion sort for the few edges of a vertex). Items equal under both
//! keep their input order. O(n + size) against std::sort's O(size log size); the edge sorts
//! of the topology report, the face adjacency and the edge counts (DESIGN §7.4) use it.
template <typename T, typename Low, typename Less>
void sort_by_low_vertex(std::vector<T>& items, std::size_t n, Low low, Less less)
{
  constexpr std::size_t kInsertionSortMax = 32;
  std::vector<std::uint32_t> start(n + 1, 0);
  for (const T& x : items)
  {
    ++start[low(x) + 1];
  }
  for (std::size_t v = 0; v < n; ++v)
  {
    start[v + 1] += start[v];
  }
  std::vector<T> out(items.size());
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (const T& x : items)
    {
      out[fill[low(x)]++] = x;
    }
  }
  for (std::size_t v = 0; v < n; ++v)
  {
    const auto b = out.begin() + start[v], e = out.begin() + start[v + 1];
    if (std::size_t(e - b) > kInsertionSortMax)
    {
      std::stable_sort(b, e, less);
      continue;
    }
    for (auto i = b + (b == e ? 0 : 1); i < e; ++i)
    {
      T x = *i;
      auto j = i;
      for (; j > b && less(x, *(j - 1)); --j)
      {
        *j = *(j - 1);
      }
      *j = x;
    }
  }
  items.swap(out);
}

//! Calls f(key, count) for every undirected edge of \p triangles (corner triples) with the
//! number of faces on it, in increasing key order.
template <typename F>
void for_each_edge_count(const std::vector<std::array<std::uint32_t, 3>>& triangles, F&& f)
{
  std::vector<std::uint64_t> edges;
  edges.reserve(3 * triangles.size());
  for (const auto& t : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      edges.push_back(edge_key(t[k], t[(k + 1) % 3]));
    }
  }
  sort_by_low_vertex(
    edges,
    corner_bound(triangles),
    [](std::uint64_t key) { return edge_key_first(key); },
    [](std::uint64_t a, std::uint64_t b) { return a < b; });
  for (std::size_t i = 0; i < edges.size();)
  {
    std::size_t j = i;
    while (j < edges.size() && edges[j] == edges[i])
    {
      ++j;
    }
    f(edges[i], j - i);
    i = j;
  }
}

} // namespace detail
} // namespace kcvt

#endif
