#ifndef KCVT_SRC_RVD_IMPL_H
#define KCVT_SRC_RVD_IMPL_H
// Private to rvd.cpp / rvd_setup.cpp: the data of RestrictedVoronoiDiagram (facets in Morton
// order, seeds with their kd-tree and k-nearest-neighbour lists, per-thread scratch).

#include "cvt/rvd_clip.h"
#include "kcvt/rvd.h"

#include <nanoflann.hpp>
#include <tbb/enumerable_thread_specific.h>

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace kcvt
{

namespace detail
{

// geogram's security radius: with R the largest distance of the cell's polygon to x_i, a
// seed with |x_j - x_i|^2 > 4 R^2 cannot clip it; 4.1 keeps a margin for rounding.
constexpr double kSecurityRadiusFactor = 4.1;
// Leaf size of the seeds' kd-tree (nanoflann).
constexpr std::size_t kKDTreeLeafSize = 24;
// Seeds per parallel chunk of the k-nearest-neighbour queries.
constexpr std::size_t kNeighborGrain = 1024;
// Facets per traversal chunk: nf / kFacetChunkDivisor, clamped to [kMinFacetGrain,
// kMaxFacetGrain]; a function of the facet count only (determinism for any thread count).
constexpr std::size_t kFacetChunkDivisor = 64;
constexpr std::size_t kMinFacetGrain = 256;
constexpr std::size_t kMaxFacetGrain = 8192;

// nanoflann dataset adaptor over the seeds.
static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles");

struct SeedCloud
{
  const std::vector<Vec3>* pts = nullptr;
  std::size_t kdtree_get_point_count() const { return pts->size(); }
  // Vec3 is layout-compatible with double[3] (vec3.h): index the coordinates directly,
  // Vec3::operator[] branches on the component.
  double kdtree_get_pt(std::size_t i, std::size_t d) const
  {
    return reinterpret_cast<const double*>(pts->data())[3 * i + d];
  }
  template <class B>
  bool kdtree_get_bbox(B&) const
  {
    return false;
  }
};
using KDTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, SeedCloud>,
  SeedCloud,
  3,
  std::uint32_t>;

// Per-seed accumulator of one chunk.
struct Entry
{
  std::uint32_t seed;
  double mass;
  Vec3 mloc; // int rho (y - x_i)
  double energy;
};

// Per-thread scratch memory, reused across chunks and calls. Stamps only grow, so they
// never need resetting.
struct Scratch
{
  std::vector<std::uint64_t> seed_stamp;
  std::uint64_t seed_gen = 0;
  std::vector<std::uint32_t> slot;
  std::vector<std::uint64_t> slot_stamp;
  std::uint64_t slot_gen = 0;
  std::vector<std::uint8_t> facet_mark;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> facet_stack;
  std::vector<std::uint32_t> seed_stack;
  std::vector<std::pair<std::uint32_t, double>> radius_hits;
  ClipPolygon facet;
  ClipPolygon buf[2];
  ClipDistances s;
  InlineBuffer<RVDVertex, kInlinePolygon> global;

  void prepare(std::size_t n_seeds, std::size_t grain)
  {
    if (seed_stamp.size() < n_seeds)
    {
      seed_stamp.resize(n_seeds, 0);
      slot.resize(n_seeds, 0);
      slot_stamp.resize(n_seeds, 0);
    }
    facet_mark.assign(grain, 0);
  }
};

} // namespace detail

struct RestrictedVoronoiDiagram::Impl
{
  const TriangleMesh* mesh = nullptr;
  std::vector<double> rho;
  std::size_t nf = 0;
  std::size_t grain = 1;
  // Facets renumbered in Morton order ("internal" ids).
  std::vector<std::uint32_t> original; // internal -> original facet
  std::vector<std::uint32_t> internal; // original -> internal facet
  std::vector<Vec3> corner;            // 3 per facet
  std::vector<double> corner_rho;      // 3 per facet
  std::vector<std::uint32_t> adj_int;  // 3 per facet, internal id or kNone
  std::vector<std::uint32_t> adj_orig; // 3 per facet, original id or kNone
  std::vector<Vec3> centroid;
  // Seeds.
  std::vector<Vec3> seeds;
  detail::SeedCloud cloud;
  std::unique_ptr<detail::KDTree> tree;
  int k = 0;                      // k of the current lists
  int default_k = 20;             // geogram's Delaunay_NearestNeighbors default
  std::vector<std::uint32_t> nbr; // k per seed, sorted by distance
  std::vector<double> nbr_d2;
  std::vector<std::uint32_t> nbr_n; // valid neighbours per seed
  std::vector<std::uint32_t> alias; // lowest-index seed at the same position
  mutable tbb::enumerable_thread_specific<detail::Scratch> scratch;

  std::uint32_t nearest(const Vec3& p) const
  {
    const double q[3] = { p.x, p.y, p.z };
    std::uint32_t idx = 0;
    double d2 = 0;
    tree->knnSearch(q, 1, &idx, &d2);
    return alias[idx];
  }

  // Clips facet polygon S.facet (seed-local copy made here) by cell i; returns the result
  // buffer or nullptr when empty.
  inline const detail::ClipPolygon* clip_cell(std::uint32_t i,
    bool check_sr,
    detail::Scratch& S) const;

  template <class Action>
  void traverse_chunk(std::size_t b, std::size_t e, bool check_sr, detail::Scratch& S, Action& act)
    const;
};

} // namespace kcvt

#endif
