#ifndef KCVT_SURFACE_DISTANCE_H
#define KCVT_SURFACE_DISTANCE_H
// Private to Core: the sampled one-way distance behind one_way_distance() and
// evaluate_remesh(), with progress reporting (metrics.h documents the sampling).

#include "kcvt/features.h"
#include "kcvt/metrics.h"

#include <string>
#include <vector>

namespace kcvt
{
namespace detail
{

// One-way distance from samples of `from` to the surface `to`, absolute units. The
// callback is called from the calling thread only, with fractions in [f0, f1]. If
// vertex_distance is non-null it receives the distance of every vertex of `from` (NaN for
// unreferenced vertices).
DistanceStats sampled_distance(const TriangleMesh& from,
  const TriangleMesh& to,
  double target_face_samples,
  int threads,
  const ProgressCallback& progress,
  double f0,
  double f1,
  const std::string& stage,
  std::vector<double>* vertex_distance = nullptr);

// Length-weighted distance from evenly spaced samples along the edges `edges` of `from` to
// the surface `to`, absolute units: an edge of length L gets n = ceil(L * linear_density)
// equal sub-segments (at least 1, at most 4096), sampled at their midpoints with weight
// L / n (the midpoint rule for the integral of d along the edge), and its two end points
// with weight 0 (for max). So mean and rms are over the edges' total length, which
// sampled_area holds; n_face_samples counts the midpoint samples.
DistanceStats sampled_edge_distance(const TriangleMesh& from,
  const std::vector<MeshEdge>& edges,
  const TriangleMesh& to,
  double linear_density,
  int threads,
  const ProgressCallback& progress,
  double f0,
  double f1,
  const std::string& stage);

} // namespace detail
} // namespace kcvt

#endif
