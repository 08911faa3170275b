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
  std::sort(edges.begin(), edges.end());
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
