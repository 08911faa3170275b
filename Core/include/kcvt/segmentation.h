#ifndef KCVT_SEGMENTATION_H
#define KCVT_SEGMENTATION_H
//! \file segmentation.h
//! \brief Curvature-dominant segmentation (paper section 3, DESIGN §4): the incompatibility
//! table of triangle pairs and region merging with cannot-link sets.
//!
//! A face A gets the radius r_A = min_{v in A} 2*alpha*lfs(v) (DESIGN §0.2 reads the
//! paper's argmin as min). A and B are incompatible when some point p of A has
//! B(p, r_A) ∩ B outside the connected component of p in B(p, r_A) ∩ S. The test is
//! evaluated exactly at the points of a barycentric lattice on A (DESIGN §4.2, §4.3; it is
//! the reversed difference of DESIGN §0.1, i.e. Fig. 7 of the paper). Regions are then
//! grown by merging adjacent regions that contain no incompatible pair (Algorithm 1), so
//! that B(p, r_A) ∩ M_i is (at the samples) one connected component for every p in M_i.

#include "kcvt/junctions.h"
#include "kcvt/mesh.h"
#include "kcvt/progress.h"

#include <cstdint>
#include <vector>

namespace kcvt
{

//! How incompatibility is decided from the sampled sets P_{A,Δ}.
enum class CompatibilityMode
{
  //! Per-sample BFS (DESIGN §4.3): for every lattice sample p of A, the connected component
  //! of p in B(p, r_A) ∩ S is followed across shared edges; B is incompatible when some
  //! sample's ball meets B outside that component. Exact at the samples.
  PerSample,
  //! The paper's flag version: B becomes compatible once P_{A,B} is covered by the union of
  //! P_{A,CB} over its already compatible edge neighbours C (Fig. 7). Conservative (it can
  //! report more incompatible pairs than PerSample).
  Flags
};

//! Order in which Algorithm 1 visits adjacent region pairs.
enum class MergeOrder
{
  //! Max-heap of adjacent region pairs keyed by shared boundary length (default; gives
  //! compact regions). Ties: smaller region ids first.
  BoundaryLength,
  //! The paper's sweeps: every region in face order merges with each compatible neighbour,
  //! repeated until a sweep merges nothing.
  Sweep,
  //! Region growing first: faces in order of decreasing number of incompatible partners
  //! (the most constrained first, e.g. the middle of a thin sheet) seed a region that
  //! absorbs compatible edge neighbours breadth-first; then the BoundaryLength heap merges
  //! whatever adjacent regions are still compatible. Avoids the "bridge" regions that the
  //! pure heap builds first from faces compatible with both sides of a thin part (rims,
  //! caps, bends) and that then block both sides.
  SeededGrowth
};

//! Parameters of the radii and of the incompatibility table.
struct CompatibilityParams
{
  //! alpha of the paper: r_v = 2 * radius_factor * lfs(v).
  double radius_factor = 1.1;

  //! Cap r_A by cap_factor times the predicted seed spacing (DESIGN §4.1). Off = paper mode:
  //! r_A ~ 2.2 lfs can be huge on open, nearly flat or convex parts, and the cost then grows
  //! like O(n (r/h)^2) (O(n^2) on a sphere).
  bool cap_radius = false;
  //! Cap factor c_cap: r_A <- min(r_A, cap_factor * h_max(A)).
  double cap_factor = 2.0;
  //! Predicted number of seeds N of the whole remesh; with it h_avg = sqrt(2 Area /
  //! (sqrt(3) N)) and h_max = h_avg * spacing_contrast. Used when cap_radius is on and
  //! predicted_spacing is empty.
  std::size_t n_samples = 0;
  //! (rho_mean / rho_lo)^(1/4) of DESIGN §4.1 when the caller knows the density; 1 = uniform.
  double spacing_contrast = 1.0;
  //! Optional per-face predicted largest seed spacing h_max(A) (size n_faces, finite, > 0);
  //! overrides n_samples for the cap.
  std::vector<double> predicted_spacing;

  CompatibilityMode compat_mode = CompatibilityMode::PerSample;
  //! Largest 1->4 subdivision depth of a face that is large relative to r_A (a face whose
  //! lattice would need more than 9 subdivisions is split into 4^level sub-sources). Beyond
  //! this depth the lattice gets coarser than r_A / 4 (counted in IncompatibilityTable).
  int max_subdivision_level = 5;

  //! Worker threads (0 = all). Results are identical for any count.
  int threads = 0;
  //! Called after each chunk of faces (stage "incompatibility"), from a worker thread but
  //! never concurrently; returning false stops the loop and throws Aborted.
  ProgressCallback progress;
};

//! Symmetric incompatibility table, compressed rows: the faces incompatible with face f are
//! neighbors[offsets[f] .. offsets[f+1]), sorted ascending, unique, never f itself.
struct IncompatibilityTable
{
  std::vector<std::uint32_t> offsets;
  std::vector<std::uint32_t> neighbors;
  //! Number of unordered incompatible pairs {A, B} (= neighbors.size() / 2).
  std::size_t n_pairs = 0;
  //! Sum over faces of the candidate triangles the R-tree returned.
  std::size_t n_candidates = 0;
  //! Faces that needed more than max_subdivision_level subdivisions (coarser lattice).
  std::size_t n_coarse_faces = 0;
  //! Seconds spent in R-tree build + queries and in raster + BFS (wall time of the parallel
  //! loop split in proportion to the threads' time in each part).
  double seconds_candidates = 0;
  double seconds_raster_bfs = 0;

  bool incompatible(std::uint32_t a, std::uint32_t b) const;
};

//! r_A for every face: min over A's corners of 2*radius_factor*lfs(v), then the optional cap.
//! \pre lfs.size() == mesh.n_vertices(), every value finite and > 0 (InvalidInput).
std::vector<double> compute_face_radii(const TriangleMesh& mesh,
  const std::vector<double>& lfs,
  const CompatibilityParams& params);

//! The incompatibility table for given face radii (DESIGN §4.1-§4.3).
//! \pre face_radius.size() == mesh.n_faces(), values finite and > 0; \p adjacency computed
//! from \p mesh; the mesh has no non-manifold edge (InvalidInput).
IncompatibilityTable compute_incompatibility(const TriangleMesh& mesh,
  const FaceAdjacency& adjacency,
  const std::vector<double>& face_radius,
  const CompatibilityParams& params);

//! Parameters of region merging (Algorithm 1 and the small-region post-pass).
struct MergeParams
{
  MergeOrder order = MergeOrder::BoundaryLength;
  //! Small regions: a region with area below this joins the compatible neighbour with the
  //! longest shared border; if none is compatible as a whole, its faces move one by one to
  //! adjacent regions they are compatible with; what remains is kept and flagged (0 = off).
  double min_region_area = 0.0;
  //! With n_samples > 0: regions whose predicted seed count n_samples * area / total area is
  //! below min_region_seeds are absorbed as well (DESIGN §4.4).
  std::size_t n_samples = 0;
  double min_region_seeds = 8.0;
  //! With n_samples > 0: final segments smaller than this many predicted cells (no remesh
  //! can hold them; the stitcher would drop them) join the edge-adjacent segment with the
  //! longest shared border even when incompatible. 0 = off (paper). Default 3 (a segment
  //! of one or two cells cannot be stitched well either).
  double min_segment_seeds = 3.0;
  //! Boundary smoothing passes after merging: a face with at most one edge neighbour in its
  //! own region and at least two in another region Q moves to Q when it is compatible with
  //! every face of Q (a leaf face never disconnects its region). Removes the saw-tooth and
  //! comb boundaries greedy merging leaves, where B(p, r_A) ∩ M_i falls into several pieces
  //! even though pairwise compatibility holds through S. 0 = off (paper).
  int smooth_passes = 4;
  //! At most this many face-by-face passes dissolve the small regions (see
  //! min_region_area); the loop also stops after a pass that moves no face.
  int dissolve_passes = 8;
  ProgressCallback progress;
};

//! Result of merge_compatible_regions().
struct RegionMerging
{
  //! Per-face segment id in 0..n_segments-1, numbered by increasing smallest face index.
  std::vector<std::uint32_t> segment;
  std::size_t n_segments = 0;
  //! Segment ids of small regions (below the thresholds) that could not be absorbed (sorted).
  std::vector<std::uint32_t> flagged;
  std::size_t n_merges = 0;
  //! Faces moved by boundary smoothing.
  std::size_t n_moved_faces = 0;
};

//! Algorithm 1 with union-find and cannot-link sets: adjacent regions merge when no pair of
//! their faces is incompatible; then boundary smoothing and the small-region pass. Output
//! regions are edge-connected and contain no incompatible pair. Sequential (deterministic).
//! \pre adjacency from \p mesh; table empty (no constraints) or with n_faces + 1 offsets.
RegionMerging merge_compatible_regions(const TriangleMesh& mesh,
  const FaceAdjacency& adjacency,
  const IncompatibilityTable& table,
  const MergeParams& params);

//! Parameters of the whole segmentation.
struct SegmentationParams
{
  CompatibilityParams compatibility;
  MergeParams merging;
  //! Build the JUNCTIONS table and the boundary arcs (junctions.h).
  bool compute_boundaries = true;
  //! Keep the incompatibility table in the result (it can be tens of MB).
  bool keep_incompatibility = false;
  //! Worker threads (0 = all); overrides compatibility.threads.
  int threads = 0;
  //! Progress in [0,1] over the whole run; overrides the per-step callbacks.
  ProgressCallback progress;
};

//! Wall-clock seconds per step.
struct SegmentationTimings
{
  double validation = 0; //!< input checks, adjacency, radii
  double candidates = 0; //!< R-tree build and queries
  double raster_bfs = 0; //!< sampled sets and per-sample BFS
  double merging = 0;    //!< symmetrisation and region merging
  double junctions = 0;  //!< JUNCTIONS table and arcs
  double total = 0;
};

//! Output of segment_curvature_dominant().
struct SegmentationResult
{
  //! Per-face segment id ("SegmentId"), 0..n_segments-1 by increasing smallest face index.
  std::vector<std::uint32_t> segment;
  std::size_t n_segments = 0;
  //! Unordered incompatible face pairs found.
  std::size_t n_incompatible_pairs = 0;
  //! r_A per face (after the optional cap).
  std::vector<double> face_radius;
  //! Segment ids of small regions without a compatible neighbour (kept, flagged).
  std::vector<std::uint32_t> flagged;
  //! JUNCTIONS table and arcs (empty when compute_boundaries is off).
  SegmentBoundaries boundaries;
  //! Only with keep_incompatibility.
  IncompatibilityTable incompatibility;
  SegmentationTimings timings;
};

//! Curvature-dominant segmentation of \p mesh for the per-vertex local feature size \p lfs.
//! \pre mesh passes require_valid_input and has no non-manifold edge; lfs.size() ==
//! mesh.n_vertices() with finite values > 0; optional predicted_spacing has n_faces finite
//! values > 0; cap_radius needs n_samples > 0 or predicted_spacing. Violations throw
//! InvalidInput; a progress callback returning false throws Aborted.
SegmentationResult segment_curvature_dominant(const TriangleMesh& mesh,
  const std::vector<double>& lfs,
  const SegmentationParams& params);

} // namespace kcvt

#endif
