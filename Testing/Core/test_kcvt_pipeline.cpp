// The whole kappa-CVT path in Core (lfs, curvature, segmentation, per-piece CVT with the
// piece-topology steps, stitching) on the shared meshes where the best open peer breaks
// (PEERS.md): the casting at 1000 samples (geogram loses handles) and the turbine at 800
// (geogram opens holes). Skipped when ../shared/data/meshes is absent.
#include "kcvt/curvature.h"
#include "kcvt/density.h"
#include "kcvt/lfs.h"
#include "kcvt/metrics.h"
#include "kcvt/piecewise_cvt.h"
#include "kcvt/segmentation.h"
#include "kcvt/stitching.h"
#include "kcvt/topology.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

using namespace kcvt;

namespace
{

struct PipelineRun
{
  PiecewiseCVTResult pieces;
  StitchResult stitched;
};

// The remesher's defaults (vtkKappaCVTRemesher with EnforcePieceTopology on).
PipelineRun kappa_cvt(const TriangleMesh& s, std::size_t n, bool enforce)
{
  const LFSResult lfs = estimate_lfs(s);
  const CurvatureResult curvature = estimate_curvature(s);
  SegmentationParams sp;
  sp.compatibility.radius_factor = 1.1;
  sp.compatibility.cap_radius = true;
  sp.compatibility.n_samples = n;
  sp.merging.n_samples = n;
  const SegmentationResult seg = segment_curvature_dominant(s, lfs.lfs, sp);
  const std::vector<int> label(seg.segment.begin(), seg.segment.end());
  PiecewiseCVTParams pp;
  pp.cvt.n_samples = n;
  pp.cvt.project_to_surface = true;
  pp.refine_short_loops = enforce;
  pp.topology_retries = enforce ? 5 : 0;
  PipelineRun r;
  r.pieces = run_piecewise_cvt(s, label, sqrt_curvature_density(s, curvature.kappa_max), pp);
  r.stitched = stitch_pieces(s, r.pieces);
  return r;
}

void expect_homeomorphic_and_well_shaped(const PipelineRun& r, const TriangleMesh& s, std::size_t n)
{
  EXPECT_TRUE(r.stitched.validation.homeomorphic);
  for (const std::string& m : r.stitched.validation.messages)
  {
    std::printf("  stitcher: %s\n", m.c_str());
  }
  EXPECT_EQ(r.pieces.n_topology_mismatches, 0u);
  const TopologyReport t = analyse_topology(r.stitched.mesh);
  EXPECT_EQ(t.n_error_faces, 0u);
  EXPECT_EQ(t.euler_characteristic, analyse_topology(s).euler_characteristic);
  // Seeds were added, but not without bound.
  EXPECT_LE(t.n_vertices, 2 * n + n / 4);
  const RemeshMetrics m = evaluate_remesh(r.stitched.mesh, s);
  EXPECT_GE(m.q_min, 0.30);
  EXPECT_GE(m.theta_min_deg, 15.0);
  std::printf("  %zu vertices for N = %zu, H_mean %.3fe-3, Q_min %.3f, theta_min %.1f deg\n",
    t.n_vertices,
    n,
    1e3 * m.reference_to_result.mean,
    m.q_min,
    m.theta_min_deg);
}

} // namespace

TEST(KappaCVTPipeline, CastingAt1000KeepsItsNineHandles)
{
  KCVT_READ_SHARED_MESH_OR_SKIP(casting, "casting_vhacd.off");
  const PipelineRun fixed = kappa_cvt(casting, 1000, false);
  EXPECT_FALSE(fixed.stitched.validation.homeomorphic); // the paper's fixed seed count fails
  const PipelineRun r = kappa_cvt(casting, 1000, true);
  expect_homeomorphic_and_well_shaped(r, casting, 1000);
  EXPECT_GT(r.pieces.n_retried_pieces + r.pieces.n_narrow_points, 0u);
}

TEST(KappaCVTPipeline, TurbineAt800KeepsItsHoles)
{
  KCVT_READ_SHARED_MESH_OR_SKIP(turbine, "turbine_cgal.off");
  const PipelineRun r = kappa_cvt(turbine, 800, true);
  expect_homeomorphic_and_well_shaped(r, turbine, 800);
  EXPECT_GT(r.pieces.n_short_loops, 0u); // the small holes were refined
}
