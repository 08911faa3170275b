#ifndef KCVT_SRC_UTIL_EDGE_KEY_H
#define KCVT_SRC_UTIL_EDGE_KEY_H
// 64-bit keys of mesh edges and vertex pairs (private to Core's .cpp files).

#include <algorithm>
#include <cstdint>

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

} // namespace detail
} // namespace kcvt

#endif
