#ifndef KCVT_LFS_H
#define KCVT_LFS_H
//! \file lfs.h
//! \brief Local feature size per vertex from the poles of the Voronoi diagram (DESIGN §3).
//!
//! The surface samples (the mesh vertices, optionally densified) are put in a 3D Delaunay
//! triangulation together with 8 dummy points, the corners of the bounding box scaled 3x
//! about its centre, so that every sample's Voronoi cell is bounded. The Voronoi vertices
//! of a sample are the circumcentres of its incident tetrahedra (slivers skipped). Its
//! positive pole is the farthest of them, its negative pole the farthest one on the other
//! side, (c - v).(p+ - v) < 0 (Amenta-Bern). The poles approximate the medial axis, and
//! lfs(v) is the distance from v to the nearest pole. On a thin slab of thickness t the
//! poles lie on the mid-plane, so lfs is about t/2 on both sheets.

#include "kcvt/mesh.h"
#include "kcvt/progress.h"

#include <cstddef>
#include <vector>

namespace kcvt
{

//! Parameters of estimate_lfs().
struct LFSParams
{
  //! Add samples on triangles sampled coarser than their feature size (DESIGN §3.8): a
  //! first pass on the vertices estimates lfs; a face whose longest edge is longer than
  //! the estimate at each of its corners (so that estimate may be too large: a slab
  //! sampled coarser than its thickness) gets a lattice of extra points with spacing
  //! surface_sample_spacing * (smallest estimate of its corners), and the poles are
  //! computed again from all samples. Default true. It fires where a part is thinner
  //! than its sampling: a sphere gets nothing, the Toy Elk 49k extra samples (lfs 0.28 s ->
  //! 1.4 s), the casting 130k (0.06 s -> 2.2 s, median lfs -37%). remesh() keeps it off
  //! on an input used as it is (RemeshParams).
  bool add_surface_samples = true;
  //! Target spacing of the extra samples, as a fraction of the lfs estimate. The lfs error
  //! of a sampling of spacing s is about s^2 / (4 lfs^2): 0.7 gives at most 12% (measured
  //! 7% on a slab; 0.5 gives 3% for 2.9 times the samples).
  double surface_sample_spacing = 0.7;
  //! At most this many densification passes, each from the lfs of the previous one and at
  //! most four times as fine per edge as the one before (a sharp crease, where lfs tends
  //! to 0, cannot ask for more); they stop when no face needs a finer lattice. A plate
  //! sampled coarser than its thickness needs 2.
  int surface_sample_passes = 2;
  //! A pass that would add more extra samples than this is not made, 0 = no limit.
  std::size_t max_surface_samples = 1000000;
  //! A tetrahedron with a dihedral angle below this (or above 180 minus this), in degrees,
  //! is a sliver: its circumcentre is unreliable and is not a Voronoi vertex candidate.
  double sliver_angle_deg = 0.01;
  //! Angle filter: the pole a sample selects (its farthest Voronoi vertex) is dropped
  //! unless two corners of its cell are at least this far apart as seen from the
  //! circumcentre (degrees). A medial ball touches the surface at points far apart (about
  //! 180 deg on a slab, 180 - alpha in a wedge of angle alpha), while the circumsphere of a
  //! few nearby samples is narrow and its centre moves a lot with noise: on a sphere
  //! jittered by 1% of h, such centres spread over 0.3 R and lfs drops by a third. Dropped
  //! poles are not replaced by the next candidate, which would be a nearer, shallower
  //! ball. Not in geogram (0 reproduces plain Amenta-Bern poles). 0 = off.
  double min_pole_angle_deg = 30;
  //! Noise filter: a pole whose polar-ball radius |p - v| is below this factor times the
  //! mean length of the edges at v (for an extra surface sample: its spacing) is dropped
  //! (noise makes small balls; DESIGN §3.7).
  //! Keep it small: a thin plate of thickness 2h has polar balls of radius h. 0 = off.
  double noise_filter_factor = 0.5;
  //! lfs is clamped below at min_lfs_factor * mean edge length (it tends to 0 at sharp
  //! convex edges, and rho = 1/lfs^2 must stay finite) and above at the bbox diagonal.
  double min_lfs_factor = 0.1;
  //! Points closer than merge_tolerance * bbox diagonal are merged into one sample before
  //! the triangulation (duplicates would be dropped by it). 0 merges exact duplicates only.
  double merge_tolerance = 1e-9;
  //! Worker threads, 0 = all. Results do not depend on it.
  int threads = 0;
  //! Progress/abort callback (stage "lfs").
  ProgressCallback progress;
};

//! Output of estimate_lfs().
struct LFSResult
{
  //! Per mesh point: the clamped lfs; 0 for unreferenced points.
  std::vector<double> lfs;
  //! The distinct poles (circumcentres) the lfs is measured to. This and the cell and pole
  //! counters below are those of the last triangulation.
  std::vector<Vec3> poles;
  //! Surface samples in the triangulation (merged vertices plus extra samples).
  std::size_t n_samples = 0;
  std::size_t n_surface_samples = 0;   //!< extra samples added (add_surface_samples)
  int n_surface_passes = 0;            //!< densification passes made
  int n_capped_passes = 0;             //!< 1 when a pass was refused by max_surface_samples
  std::size_t n_merged_vertices = 0;   //!< referenced vertices merged into another one
  std::size_t n_cells = 0;             //!< finite tetrahedra of the (last) triangulation
  std::size_t n_slivers = 0;           //!< of which slivers, skipped
  std::size_t n_narrow_cells = 0;      //!< of which narrower than min_pole_angle_deg
  std::size_t n_filtered_poles = 0;    //!< selected poles dropped by noise_filter_factor
  std::size_t n_narrow_poles = 0;      //!< selected poles dropped by min_pole_angle_deg
  std::size_t n_clamped_low = 0;       //!< referenced vertices raised to the lower clamp
  std::size_t n_clamped_high = 0;      //!< referenced vertices lowered to the diagonal
  double min = 0, median = 0, max = 0; //!< of lfs over referenced vertices
  double lower_clamp = 0;              //!< min_lfs_factor * mean edge length
  double upper_clamp = 0;              //!< bbox diagonal
  double seconds = 0;                  //!< wall time of estimate_lfs()
  double seconds_delaunay = 0;         //!< of which building the triangulation(s)
};

//! Local feature size of every vertex by poles.
//! \pre the mesh passes require_valid_input (triangles, finite points, valid indices)
//! \pre at least 4 distinct referenced points (after merging). Coplanar input is fine: the
//!      dummy box is given a thickness of at least half the diagonal in every axis, and a
//!      flat mesh gets an lfs limited by its border only.
//! \pre sliver_angle_deg in [0, 45), min_pole_angle_deg in [0, 180),
//!      noise_filter_factor >= 0, min_lfs_factor >= 0, surface_sample_spacing > 0,
//!      surface_sample_passes >= 1, merge_tolerance >= 0.
//! Deterministic: the triangulation is built sequentially (parallel insertion would
//! make the triangulation of cospherical points, common on generated grids, depend on
//! thread timing); the per-cell and per-sample loops run on \c threads threads with
//! per-item writes, so any thread count gives bit-identical output.
//! Throws InvalidInput on a violated precondition, Aborted when progress says stop.
LFSResult estimate_lfs(const TriangleMesh& mesh, const LFSParams& params = {});

} // namespace kcvt

#endif
