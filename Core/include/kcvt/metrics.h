#ifndef KCVT_METRICS_H
#define KCVT_METRICS_H
//! \file metrics.h
//! \brief Evaluation of a remesh W against its reference S, as in the paper's Table 1
//! (DESIGN §9.1): topology, triangle quality and Metro-style sampled distances.
//!
//! Sampling (deterministic, Metro's vertex + edge + face scheme). For a target of T face
//! samples on a mesh of total area A:
//! - every referenced vertex is one sample;
//! - every distinct undirected edge of length L gets floor(L * sqrt(T / A)) samples (at
//!   most 4096), evenly spaced strictly inside the edge (its end points are vertex samples);
//! - every face of area a is split into k^2 similar sub-triangles,
//!   k = max(1, ceil(sqrt(T * a / A))) (at most 4096), and gets one sample at each
//!   sub-triangle's centroid.
//!
//! Weights: a face sample has weight a / k^2 (the area of its sub-triangle), vertex and edge
//! samples have weight 0. So mean = sum(w d) / sum(w) and rms = sqrt(sum(w d^2) / sum(w))
//! are midpoint-rule estimates of the area integrals of d and d^2 over the sampled surface
//! (sum(w) = its area), while max is taken over all samples: the vertex and edge samples
//! are there to catch the extremes (one-sided Hausdorff distance), as in Metro. When the
//! total weight is 0 (only degenerate faces), mean and rms are plain averages over all
//! samples.
//!
//! Feature distance (DESIGN §21.2): the sharp edges of S (detect_features() at
//! MetricsParams::feature_angle_deg) are sampled at the same linear density sqrt(T / A)
//! as the edges above, at the midpoints of ceil(L * sqrt(T / A)) equal sub-segments (at
//! least one per edge) with weight L / n, plus both end points with weight 0; mean and rms
//! are then length-weighted integrals along the feature lines, max over all their samples.
//!
//! Closest points come from a CGAL AABB tree over the target's triangles. Queries run on
//! kcvt::parallel_chunks with per-chunk sums reduced in chunk order, so results are
//! bit-identical for any thread count.

#include "kcvt/mesh.h"
#include "kcvt/progress.h"
#include "kcvt/topology.h"
#include "kcvt/vec3.h"

#include <cstddef>
#include <vector>

namespace kcvt
{

//! Q = 6/sqrt(3) * inradius / longest edge (1 for equilateral, 0 for degenerate).
double triangle_quality(const Vec3& a, const Vec3& b, const Vec3& c);
//! Smallest interior angle in degrees (0 for degenerate).
double triangle_min_angle_deg(const Vec3& a, const Vec3& b, const Vec3& c);

//! Statistics of a sampled one-way distance (see the file comment for the weights).
struct DistanceStats
{
  double mean = 0;                //!< area-weighted mean over face samples
  double rms = 0;                 //!< sqrt(area-weighted mean of d^2) over face samples
  double max = 0;                 //!< over all samples (one-sided Hausdorff distance)
  std::size_t n_samples = 0;      //!< all samples: vertices + edges + faces
  std::size_t n_face_samples = 0; //!< the weighted ones
  double sampled_area = 0; //!< sum of the weights (= area of the sampled mesh, absolute units)
};

//! Parameters of evaluate_remesh().
struct MetricsParams
{
  //! ~ this many face samples per face of the larger mesh (Metro's default). Default 10.
  double samples_per_face = 10;
  int threads = 0;             //!< 0 = all
  bool both_directions = true; //!< also W -> S. Default true.
  //! The sharp edges of S whose distance to W is measured (detect_features(), features.h):
  //! dihedral angle deviation above this, degrees; 0 measures none. Default 40.
  double feature_angle_deg = 40;
  ProgressCallback progress; //!< called from the calling thread only
};

//! What evaluate_remesh() measures: Table 1's columns and per-element arrays.
struct RemeshMetrics
{
  TopologyReport result_topology;    //!< of W
  TopologyReport reference_topology; //!< of S
  bool homeomorphic = false;
  DistanceStats reference_to_result; //!< S -> W, divided by diag(bbox(S)) (Table 1's H)
  DistanceStats result_to_reference; //!< W -> S, same normalisation (zero unless both_directions)
  //! From the sharp edges of S to W, same normalisation; mean and rms length-weighted,
  //! sampled_area = their total length (absolute). All zero when S has no sharp edge.
  DistanceStats feature_distance;
  std::size_t n_feature_edges = 0; //!< sharp edges of S at feature_angle_deg
  //! The largest distance from a border vertex of W (one on an edge with one face) to S's
  //! border, same normalisation; 0 when W has no border or S has none.
  double border_distance_max = 0;
  //! Border vertices of W farther than 1e-6 diag(bbox(S)) from S's border (all of them
  //! when S has no border): W's border should follow S's (DESIGN §21.2).
  std::size_t n_border_vertices_off = 0;
  double q_min = 0, q_ave = 0, theta_min_deg = 0, theta_min_ave_deg = 0;
  std::vector<double> face_quality;       //!< per face of W
  std::vector<double> face_min_angle_deg; //!< per face of W
  //! Per vertex of S: distance to W / diag(bbox(S)) (NaN for unreferenced vertices).
  std::vector<double> reference_vertex_distance;
  //! Per vertex of W: distance to S / diag(bbox(S)) (NaN if unreferenced; empty unless
  //! both_directions).
  std::vector<double> result_vertex_distance;
  double reference_diagonal = 0; //!< diagonal of the bbox of S's referenced vertices
  double seconds = 0;            //!< wall time of evaluate_remesh
};

//! Evaluates the remesh \p result (W) against \p reference (S): topology of both, the
//! paper's "homeomorphic", per-face Q and minimum angle of W with their min and mean
//! (degenerate faces give 0 and count), and sampled distances with about
//! samples_per_face * max(|F_S|, |F_W|) face samples per direction, divided by diag(bbox(S))
//! (only the sample counts and sampled_area stay absolute; nothing is divided when that
//! diagonal is 0).
//! \pre both meshes valid (require_valid_input), else InvalidInput.
//! \pre params.samples_per_face > 0 and finite, else InvalidInput.
//! \pre 0 <= params.feature_angle_deg <= 180, else InvalidInput.
RemeshMetrics evaluate_remesh(const TriangleMesh& result,
  const TriangleMesh& reference,
  const MetricsParams& params = {});

//! One-way distance from samples of `from` to the surface `to`, in absolute units.
//! About \p target_samples face samples (at least one per face), plus the vertex and edge
//! samples.
//! \pre both meshes valid (require_valid_input), else InvalidInput.
DistanceStats one_way_distance(const TriangleMesh& from,
  const TriangleMesh& to,
  std::size_t target_samples,
  int threads = 0);

//! Bounding box of the vertices referenced by faces (unreferenced points are ignored).
BoundingBox referenced_bounding_box(const TriangleMesh& mesh);

} // namespace kcvt

#endif
