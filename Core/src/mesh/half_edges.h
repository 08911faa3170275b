#ifndef KCVT_SRC_MESH_HALF_EDGES_H
#define KCVT_SRC_MESH_HALF_EDGES_H
// Private to Core: the sorted half-edges and the degenerate-face rule that the topology
// report (topology.cpp) and the feature detection (features.cpp) share.

#include "kcvt/mesh.h"

#include <cstdint>
#include <vector>

namespace kcvt
{
namespace detail
{

// One face's side of an undirected edge.
struct HalfEdge
{
  std::uint32_t lo, hi; // undirected key
  std::uint32_t face;
  bool forward; // traversed lo -> hi
  bool operator<(const HalfEdge& o) const
  {
    return lo != o.lo ? lo < o.lo : (hi != o.hi ? hi < o.hi : face < o.face);
  }
};

inline bool same_edge(const HalfEdge& a, const HalfEdge& b)
{
  return a.lo == b.lo && a.hi == b.hi;
}

// The half-edges of the faces (without the collapsed ones, a -> a) sorted by undirected
// key, then face.
std::vector<HalfEdge> sorted_half_edges(const TriangleMesh& mesh);

// A face is degenerate when a corner index repeats or its area is at most 1e-12 times its
// longest squared edge: scale-free, and far below any face a mesher makes.
bool is_degenerate_face(const TriangleMesh& mesh, std::size_t f);

} // namespace detail
} // namespace kcvt

#endif
