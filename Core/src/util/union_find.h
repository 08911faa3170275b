#ifndef KCVT_SRC_UNION_FIND_H
#define KCVT_SRC_UNION_FIND_H
// Disjoint sets with path halving and union by size (private to Core's .cpp files).

#include <cstdint>
#include <numeric>
#include <utility>
#include <vector>

namespace kcvt
{
namespace detail
{

class UnionFind
{
public:
  explicit UnionFind(std::size_t n)
    : parent_(n)
    , size_(n, 1)
  {
    std::iota(parent_.begin(), parent_.end(), 0u);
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
  //! Returns the new root; smaller index wins ties so results are order independent.
  std::uint32_t unite(std::uint32_t a, std::uint32_t b)
  {
    a = find(a);
    b = find(b);
    if (a == b)
    {
      return a;
    }
    if (size_[a] < size_[b] || (size_[a] == size_[b] && b < a))
    {
      std::swap(a, b);
    }
    parent_[b] = a;
    size_[a] += size_[b];
    return a;
  }
  std::size_t size() const { return parent_.size(); }

private:
  std::vector<std::uint32_t> parent_;
  std::vector<std::uint32_t> size_;
};

} // namespace detail
} // namespace kcvt

#endif
