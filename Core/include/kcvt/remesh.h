#ifndef KCVT_REMESH_H
#define KCVT_REMESH_H
//! \file remesh.h
//! \brief The whole pipeline: kappa-CVT (lfs, curvature, segmentation, restricted CVT of
//! each piece, stitching, surface fit) and its two baselines (one restricted CVT of the
//! whole surface with density 1 or 1/lfs^2), with every default in one place.
//!
//! \code
//! kcvt::RemeshParams params;           // the defaults of kcvt remesh and the VTK filter
//! params.n_samples = 2000;
//! kcvt::RemeshResult r = kcvt::remesh(surface, params);
//! \endcode
//! Documentation/DESIGN.md §12 describes the phases.

#include "kcvt/curvature.h"
#include "kcvt/dual_assembly.h"
#include "kcvt/lfs.h"
#include "kcvt/mesh.h"
#include "kcvt/piecewise_cvt.h"
#include "kcvt/progress.h"
#include "kcvt/report.h"
#include "kcvt/segmentation.h"
#include "kcvt/stitching.h"
#include "kcvt/surface_fit.h"

#include <cstddef>
#include <string>
#include <vector>

namespace kcvt
{

//! The remeshing method.
enum class RemeshMethod
{
  KappaCVT = 0,   //!< the paper's method: segment, remesh each piece, stitch
  UniformCVT = 1, //!< baseline: one restricted CVT of the whole surface, density 1
  LFSCVT = 2      //!< baseline: one restricted CVT of the whole surface, density 1/lfs^2
};

//! How kappa-CVT puts its remeshed pieces together.
enum class PieceAssembly
{
  //! The dual of the piece-restricted Voronoi partition, refined to the closed-ball
  //! property (dual_assembly.h, DESIGN §20): homeomorphic by construction when certified.
  Dual = 0,
  //! The paper's: each piece's RDT on its own, stitched along the borders (stitching.h).
  Stitch = 1
};

//! Every parameter of the pipeline. The constructor sets the pipeline's defaults, which are
//! those of `kcvt remesh` and of vtkKappaCVTRemesher; where they differ from a stage's own
//! defaults (the stage structs default to the paper where the paper says something), it is
//! said below.
struct RemeshParams
{
  RemeshParams();

  RemeshMethod method = RemeshMethod::KappaCVT;
  //! N, the number of seeds (output vertices before stitching; the piece-topology steps may
  //! add seeds, see cvt). remesh() copies it into segmentation (the radius cap and the
  //! small-segment thresholds predict the spacing from it) and into cvt.cvt.n_samples.
  //! Default 2000. \pre 4 <= n_samples <= 10^7, for any input (a coarse one is refined,
  //! see refine_coarse_input).
  std::size_t n_samples = 2000;
  //! Worker threads of every stage (0 = all cores); the result does not depend on it.
  //! remesh() copies it into every stage's params.
  int threads = 0;

  //! kappa-CVT and lfs CVT. Differs from the stage's defaults: lfs.add_surface_samples =
  //! false on an input used as it is (the segmentation's defaults were set on the
  //! vertices' lfs), always on for a refined coarse input (DESIGN §19).
  LFSParams lfs;
  CurvatureParams curvature; //!< kappa-CVT; the stage's defaults
  //! kappa-CVT. Differs from the stage's defaults: compatibility.cap_radius = true (r_A
  //! capped at compatibility.cap_factor = 2 spacings; the paper has no cap) and
  //! compatibility.source_spacing = 0.125 (sources at r_A / 8, DESIGN §4.2.1; 0 in paper mode).
  SegmentationParams segmentation;
  //! rho^exponent: the density of the CVT is rho = sqrt(kappa) (kappa-CVT) or 1/lfs^2 (lfs
  //! CVT), raised to this power. Default 1.
  double density_exponent = 1.0;
  //! The restricted CVT: cvt.cvt for the baselines' single CVT and for every piece.
  //! Differs from the stage's defaults: cvt.cvt.project_to_surface = true (the output
  //! vertices lie on the input), refine_short_loops = true and topology_retries = 5 (the
  //! piece-topology steps, kappa-CVT only; the output then has more vertices than N where
  //! the pieces need them). cvt.cvt.repair_topology (Yan et al.) applies to kappa-CVT only:
  //! the baselines are never repaired, Table 1 counts their errors.
  PiecewiseCVTParams cvt;
  //! kappa-CVT: how the pieces become one surface. Default Dual; set_paper_mode() sets
  //! Stitch. With Dual the pieces' CVT runs without its piece-topology steps
  //! (refine_short_loops, topology_retries and the Yan repair are ignored, every piece gets
  //! at least one seed): the closed-ball refinement of the dual replaces them.
  PieceAssembly assembly = PieceAssembly::Dual;
  DualAssemblyParams dual; //!< assembly == Dual; the stage's defaults
  //! kappa-CVT with assembly == Stitch: the stitcher. Its fit_to_surface is overridden by
  //! fit_to_surface below.
  StitchParams stitch;
  //! Fit the output to the input at the end (kappa-CVT: once, after the stitching; the
  //! baselines: their one piece). Default true.
  bool fit_to_surface = true;
  SurfaceFitParams fit; //!< the stage's defaults
  //! Keep the input's border loops (DESIGN §22): the seeds of the cells along a border
  //! loop lie on it, spaced by a 1D CVT of the density along it, so the output's border
  //! vertices are on the input's border and its border edges chords of it; a hole smaller
  //! than the spacing keeps its loop. remesh() copies it into cvt.cvt.preserve_boundary
  //! and dual.preserve_boundary. Default true; set_paper_mode() sets false.
  bool preserve_boundary = true;
  //! kappa-CVT with assembly == Dual: keep the input's sharp creases (DESIGN §23). The
  //! edges whose faces' normals differ by more than this angle (degrees) and their corners
  //! are detected on the working surface (detect_features()); the cells that meet a crease
  //! get their seeds on it (a 1D CVT of the density along each line), each corner holds a
  //! seed that never moves, and the dual keeps those vertices on the lines through its
  //! clean-up and the surface fit, so the output has vertices on every corner and edges
  //! along the lines. 0 turns it off (the paper's behaviour; set_paper_mode() sets 0).
  //! Default 40. \pre 0 <= feature_angle_deg <= 180.
  double feature_angle_deg = 40;
  //! With the creases kept: the bends of a line that the spacing resolves (the bends next to
  //! them at least 2/3 of the spacing away, none near another line) are output vertices too,
  //! fixed seeds like the corners (add_line_knots(), DESIGN §23.10), so the output's edges
  //! follow a coarse crease polyline exactly. A result with them that is not homeomorphic is
  //! remeshed without them first (KnotsDropped), then without the creases. Default true.
  bool feature_knots = true;
  //! kappa-CVT with assembly == Dual: creases given by the caller (ParaView's Feature Edges
  //! on the second input of KappaCVT Remesh, kcvt remesh --features FILE): polylines of
  //! points of the input's vertices (each within 1e-6 of the diagonal of one), every segment
  //! followed along the input's edges (edges_along_polylines()). Kept like the detected
  //! creases, and with them (feature_angle_deg 0 keeps these only). Default none.
  std::vector<std::vector<Vec3>> feature_polylines;
  //! kappa-CVT and lfs CVT: an input with fewer vertices than max(N, curvature.min_points)
  //! is linearly subdivided first (refine.h, DESIGN §19) and every stage works on the
  //! subdivision, the same surface. Default true; the uniform CVT never needs it.
  bool refine_coarse_input = true;
  //! Repair the input first (repair.h: degenerate faces, non-manifold edges and vertices
  //! cut apart, coincident borders stitched, components oriented). Default false: a
  //! non-manifold input is then refused with its counts and this hint. The result is then
  //! homeomorphic to the repaired input (RemeshResult::reference), not to the input.
  bool repair_input = false;
  //! Set by set_paper_mode(); recorded in the report.
  bool paper_mode = false;
};

//! Switches \p params to the paper's method as published: a fixed seed count (no
//! piece-topology steps, no Yan repair), sweep merging, no radius cap, no sub-cell segment
//! absorption, greedy zipping, no stitch relaxation, flips or collapses, no surface fit,
//! border cells' seeds free (preserve_boundary false).
//! Documentation/DESIGN.md §0 lists what each of these changes.
void set_paper_mode(RemeshParams& params);

//! Output of prepare_remesh(): the fields on the input (or its refinement) and its
//! segmentation.
struct PreparedSurface
{
  std::vector<double> lfs;     //!< per vertex of working_surface() (kappa-CVT, lfs CVT)
  std::vector<double> density; //!< rho per vertex of working_surface() (empty = uniform)
  std::vector<int> segment;    //!< per input face (kappa-CVT), else empty
  //! The surface the fields, the segmentation and the later phases work on when it is not
  //! the input: the repaired input (RemeshParams::repair_input) and/or its linear
  //! subdivision (RemeshParams::refine_coarse_input). Empty when the input is used as it
  //! is. lfs, density and segment refer to its vertices and faces.
  TriangleMesh surface;
  Report report;
};

//! The surface the phases work on: prepared.surface when it is set, else the input.
const TriangleMesh& working_surface(const TriangleMesh& input, const PreparedSurface& prepared);

//! The remeshed pieces, side by side (not stitched).
struct RemeshedPieces
{
  //! Each piece's RDT; its vertices are all the piece's seeds (projected to S when
  //! cvt.cvt.project_to_surface), also those without a triangle.
  TriangleMesh mesh;
  std::vector<int> face_label;   //!< segment of each face (0 for the baselines)
  std::vector<int> vertex_label; //!< kappa-CVT: segment of each vertex (its piece)
  Report report;
};

//! What remesh() returns.
struct RemeshResult
{
  TriangleMesh mesh;
  std::vector<int> segment;              //!< segment of each output face
  std::vector<StitchFaceKind> face_kind; //!< kappa-CVT: what made each face; else empty
  //! The result is homeomorphic to the input (homeomorphic() of topology.h: manifold and
  //! orientable, with the input's components, boundary loops and Euler characteristic),
  //! checked at the end of every method.
  bool homeomorphic = false;
  //! When it is not: what differs, one human-readable line each ("2 components (the input
  //! has 1)", "12 non-manifold edges", ...); also in the report as Homeomorphic, Components,
  //! BoundaryLoops, EulerCharacteristic, NonManifoldEdges, NonManifoldVertices and their
  //! Reference... counterparts.
  std::vector<std::string> topology_defects;
  //! The repaired input when RemeshParams::repair_input (its subdivision when it was also
  //! coarse: the same surface), what the result is to be measured against; empty otherwise (measure
  //! against the input: a refinement does not change the surface).
  TriangleMesh reference;
  //! Everything the stages reported, with the names of names.h (`<Stage>Seconds` for the
  //! wall times, PipelineSeconds for the whole).
  Report report;
};

//! The whole pipeline: prepare_remesh(), remesh_pieces(), finish_remesh().
//! \pre surface valid (require_valid_input), params as documented. Throws InvalidInput
//! (with the stage that refused) or Aborted when \p progress returns false.
RemeshResult remesh(const TriangleMesh& surface,
  const RemeshParams& params,
  const ProgressCallback& progress = {});

//! The phases of remesh(), for callers that distribute the CVT over processes
//! (vtkKappaCVTRemesher under MPI): phase 1 computes the fields and the segmentation;
//! phase 2, the restricted CVT, can run on several workers, each with its share of the
//! pieces; phase 3 stitches and fits. The progress fractions are those of each phase.
PreparedSurface prepare_remesh(const TriangleMesh& surface,
  const RemeshParams& params,
  const ProgressCallback& progress = {});
//! Phase 2: worker \p partition_index of \p partition_count remeshes its pieces (the
//! baselines are one piece: worker 0 does it, the others get nothing).
RemeshedPieces remesh_pieces(const TriangleMesh& surface,
  const PreparedSurface& prepared,
  const RemeshParams& params,
  const ProgressCallback& progress = {},
  int partition_index = 0,
  int partition_count = 1);
//! The workers' pieces as one: meshes side by side in the given order, the counters of
//! summed_piece_counters() and the arrays added up, the largest of each `...Seconds`.
RemeshedPieces merge_remeshed_pieces(const std::vector<RemeshedPieces>& parts);
//! Phase 3: stitching (kappa-CVT) and the surface fit, then the topology check of the
//! result against the input (RemeshResult::homeomorphic, topology_defects).
RemeshResult finish_remesh(const TriangleMesh& surface,
  const PreparedSurface& prepared,
  const RemeshedPieces& pieces,
  const RemeshParams& params,
  const ProgressCallback& progress = {});

} // namespace kcvt

#endif
