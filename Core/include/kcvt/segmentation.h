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
//! that for every sample p of a face A of a segment M_i, B(p, r_A) ∩ M_i lies in the one
//! connected component of p in B(p, r_A) ∩ S. (Connected through S, not necessarily
//! through M_i itself: next to a jagged boundary B(p, r_A) ∩ M_i can fall into pieces;
//! MergeParams::smooth_passes removes most of those.)
//!
//! What the segments guarantee. Every segment is edge-connected. A segment contains no
//! incompatible pair, with one exception: when MergeParams::n_samples > 0 and
//! MergeParams::min_segment_seeds > 0 (the default 3; the VTK filter and the remesher set
//! n_samples to the seed count, so there it is on), a segment smaller than
//! min_segment_seeds predicted cells is absorbed into the edge-adjacent segment with the
//! longest shared border whether or not they are compatible, and the merged segment may
//! then hold incompatible pairs. Small segments that remain are listed as flagged.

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
  //! (rho_mean / rho_lo)^(1/4) of DESIGN §4.1 when the caller knows the density; 1 = uniform
  //! (must be finite and >= 1).
  double spacing_contrast = 1.0;
  //! Optional per-face predicted largest seed spacing h_max(A) (size n_faces, finite, > 0);
  //! overrides n_samples for the cap.
  std::vector<double> predicted_spacing;

  CompatibilityMode compat_mode = CompatibilityMode::PerSample;
  //! Largest 1->4 subdivision depth of a face that is large relative to r_A. A source of
  //! longest edge l gets a lattice of ceil(4 l / r_A) subdivisions per side (at least 2), so
  //! samples at most r_A / 4 apart; a face whose lattice would need more than 9 (55 samples,
  //! one bit each of a 64-bit mask) is split into 4^level sub-sources until it needs at
  //! most 9. Beyond this depth the lattice stays at 9 and is coarser than r_A / 4 (counted
  //! in IncompatibilityTable::n_coarse_faces).
  int max_subdivision_level = 5;
  //! Sources at a fraction of r_A (DESIGN §4.2.1): 0 = every face is a source (the paper).
  //! With s > 0, the faces (in Morton order of their centroids) are grouped into
  //! edge-connected clusters: a face not yet in a cluster starts one and takes the faces
  //! reachable from it through edges whose centroids lie within s * r_A of its own
  //! centroid. Only the first face of each cluster (its source) gets a lattice and a BFS,
  //! over all the faces as before, so the table holds the pairs (source, face), and region
  //! merging starts from the clusters (IncompatibilityTable::source). The work then grows
  //! like the surface's area / (s r)^2 sources times (r / h)^2 candidates each, i.e. with
  //! the input's face count alone, not with its square over N. Must be finite and in
  //! [0, 1]. The remesher's default is 0.125 (RemeshParams).
  double source_spacing = 0.0;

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
  //! With CompatibilityParams::source_spacing > 0: per face, the source face of its
  //! cluster (source[source[f]] == source[f]); only sources have their own incompatibilities
  //! tested, so a face that is no source has in its row only the sources that found it
  //! incompatible. A face its cluster's source finds incompatible is taken out of the
  //! cluster (source[f] = f, though it was not tested), so no cluster holds a pair of the
  //! table. Empty: every face is its own source.
  std::vector<std::uint32_t> source;
  //! Faces tested as sources (n_faces when source is empty).
  std::size_t n_sources = 0;
  //! Seconds spent in R-tree build + queries and in raster + BFS (wall time of the parallel
  //! loop split in proportion to the threads' time in each part; edge ids and the
  //! symmetrised table count as raster + BFS).
  double seconds_candidates = 0;
  double seconds_raster_bfs = 0;

  //! True when {a, b} is an incompatible pair (false for an empty table or a out of range).
  bool incompatible(std::uint32_t a, std::uint32_t b) const;
};

//! r_A for every face: min over A's corners of 2*radius_factor*lfs(v), then the optional cap.
//! \pre lfs.size() == mesh.n_vertices(), every value finite and > 0, unreferenced vertices
//! included (estimate_lfs() gives them 0: replace those first); radius_factor finite and
//! > 0; with cap_radius: cap_factor finite and > 0, and predicted_spacing (n_faces finite
//! values > 0) or n_samples > 0 with spacing_contrast finite and >= 1. Throws InvalidInput.
std::vector<double> compute_face_radii(const TriangleMesh& mesh,
  const std::vector<double>& lfs,
  const CompatibilityParams& params);

//! The incompatibility table for given face radii (DESIGN §4.1-§4.3). Results are identical
//! for any thread count.
//! \pre face_radius.size() == mesh.n_faces(), values finite and > 0, and fewer than 2^30
//! faces (InvalidInput); \p adjacency computed from \p mesh; the mesh has no non-manifold
//! edge (not checked here: segment_curvature_dominant() checks it). A progress callback
//! returning false throws Aborted.
IncompatibilityTable compute_incompatibility(const TriangleMesh& mesh,
  const FaceAdjacency& adjacency,
  const std::vector<double>& face_radius,
  const CompatibilityParams& params);

//! Parameters of region merging (Algorithm 1 and the small-region post-passes).
//! A predicted cell is surface area / n_samples (the area one seed gets).
struct MergeParams
{
  MergeOrder order = MergeOrder::BoundaryLength;
  //! Small regions: after Algorithm 1, a region with area below the small-region threshold
  //! max(min_region_area, min_region_seeds predicted cells when n_samples > 0) joins, as a
  //! whole, the compatible neighbour with the longest shared border. (Every MergeOrder runs
  //! Algorithm 1 until adjacent regions are pairwise incompatible, so in practice this
  //! join finds none.) Then, after boundary smoothing, the faces of regions still below the
  //! threshold move one by one to edge-adjacent regions they are compatible with
  //! (dissolve_passes). Final segments still below the threshold are kept and flagged.
  //! 0 = off.
  double min_region_area = 0.0;
  //! Predicted number of seeds N of the remesh; 0 = unknown, which turns off
  //! min_region_seeds and min_segment_seeds.
  std::size_t n_samples = 0;
  //! With n_samples > 0: regions whose predicted seed count n_samples * area / total area is
  //! below min_region_seeds are small as well (see min_region_area; DESIGN §4.4).
  double min_region_seeds = 8.0;
  //! With n_samples > 0: final segments smaller than this many predicted cells (no remesh
  //! can hold them; the stitcher would drop them) are absorbed, smallest first, into the
  //! edge-adjacent segment with the longest shared border (ties: smaller id) even when
  //! incompatible, so the result can hold incompatible pairs; a segment without an edge
  //! neighbour (a whole component of S) stays. 0 = off (paper). Default 3 (a segment of
  //! one or two cells cannot be stitched well either).
  double min_segment_seeds = 3.0;
  //! Boundary smoothing passes after merging: a face with at most one edge neighbour in its
  //! own region and at least two in another region Q moves to Q when it is compatible with
  //! every face of Q (a leaf face never disconnects its region). Removes the saw-tooth and
  //! comb boundaries greedy merging leaves, where B(p, r_A) ∩ M_i falls into several pieces
  //! even though pairwise compatibility holds through S. Stops early after a pass that
  //! moves no face. 0 = off (paper).
  int smooth_passes = 4;
  //! At most this many face-by-face passes dissolve the small regions (see
  //! min_region_area); the loop also stops after a pass that moves no face.
  int dissolve_passes = 8;
  //! Worker threads of the set-up of the regions (0 = all); the merging itself is
  //! sequential and the result is the same for any count.
  int threads = 0;
  ProgressCallback progress;
};

//! Result of merge_compatible_regions().
struct RegionMerging
{
  //! Per-face segment id in 0..n_segments-1, numbered by increasing smallest face index.
  std::vector<std::uint32_t> segment;
  std::size_t n_segments = 0;
  //! Ids of the final segments whose area is below the small-region threshold (see
  //! MergeParams::min_region_area), sorted; empty when that threshold is 0.
  std::vector<std::uint32_t> flagged;
  //! Region merges of Algorithm 1 and of the whole-region small joins.
  std::size_t n_merges = 0;
  //! Face moves of boundary smoothing and of small-region dissolution.
  std::size_t n_moved_faces = 0;
};

//! Algorithm 1 with union-find and cannot-link sets: adjacent regions merge when no pair of
//! their faces is incompatible; then the small-region joins, boundary smoothing, the
//! face-by-face dissolution of small regions, the split into edge-connected segments and
//! the absorption of sub-cell segments (MergeParams). Output segments are edge-connected;
//! they contain no incompatible pair unless a sub-cell segment was absorbed into them
//! (min_segment_seeds with n_samples > 0). With IncompatibilityTable::source, the merge
//! starts from the clusters (one region per source) and a face counts as incompatible with
//! the faces of its own row and of its source's row. Deterministic (the regions are set up on
//! MergeParams::threads, the merging is sequential). \pre adjacency from \p mesh; table empty (no
//! constraints) or with n_faces + 1 offsets; min_region_area >= 0, min_region_seeds >= 0
//! (InvalidInput).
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
  //! Progress in [0,1] over the whole run; when set, it replaces the per-step callbacks.
  ProgressCallback progress;
};

//! Wall-clock seconds per step.
struct SegmentationTimings
{
  double validation = 0; //!< input checks, adjacency, radii
  double candidates = 0; //!< R-tree build and queries
  double raster_bfs = 0; //!< sampled sets, per-sample BFS, symmetrised table
  double merging = 0;    //!< region merging and its post-passes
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
  //! Faces tested as sources (IncompatibilityTable::n_sources).
  std::size_t n_sources = 0;
  //! r_A per face (after the optional cap).
  std::vector<double> face_radius;
  //! Segments still below the small-region threshold at the end (RegionMerging::flagged).
  std::vector<std::uint32_t> flagged;
  //! JUNCTIONS table and arcs (empty when compute_boundaries is off).
  SegmentBoundaries boundaries;
  //! Only with keep_incompatibility.
  IncompatibilityTable incompatibility;
  SegmentationTimings timings;
};

//! Curvature-dominant segmentation of \p mesh for the per-vertex local feature size \p lfs:
//! radii, incompatibility table, region merging, then (compute_boundaries) the JUNCTIONS
//! table and arcs. What the segments guarantee: see the top of this file.
//! \pre mesh passes require_valid_input, no face repeats a vertex, no non-manifold edge;
//! lfs.size() == mesh.n_vertices() with finite values > 0 (unreferenced vertices included);
//! optional predicted_spacing has n_faces finite values > 0; cap_radius needs n_samples > 0
//! or predicted_spacing. Violations throw InvalidInput; a progress callback returning
//! false throws Aborted.
SegmentationResult segment_curvature_dominant(const TriangleMesh& mesh,
  const std::vector<double>& lfs,
  const SegmentationParams& params);

} // namespace kcvt

#endif
