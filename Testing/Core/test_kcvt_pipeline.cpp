// The whole pipeline in Core, kcvt::remesh() (remesh.h): on generated shapes (what the
// pipeline composes, paper mode, determinism, partitions, bad input), and on the shared
// meshes where the best open peer breaks (PEERS.md): the casting at 1000 samples (geogram
// loses handles) and the turbine at 800 (geogram opens holes). The shared-mesh tests skip
// when ../shared/data/meshes is absent.
#include "kcvt/errors.h"
#include "kcvt/metrics.h"
#include "kcvt/names.h"
#include "kcvt/primitives.h"
#include "kcvt/remesh.h"
#include "kcvt/topology.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace kcvt;

namespace
{

//! A closed thin slab: its two sides are incompatible, so kappa-CVT cuts it in pieces.
TriangleMesh slab()
{
  return make_box(1.0, 1.0, 0.1, 0.05);
}

RemeshParams params_with(std::size_t n, int threads = 2)
{
  RemeshParams p;
  p.n_samples = n;
  p.threads = threads;
  return p;
}

void expect_same_mesh(const TriangleMesh& a, const TriangleMesh& b)
{
  ASSERT_EQ(a.n_vertices(), b.n_vertices());
  ASSERT_EQ(a.n_faces(), b.n_faces());
  for (std::size_t i = 0; i < a.n_vertices(); ++i)
  {
    ASSERT_EQ(a.points[i].x, b.points[i].x) << "vertex " << i;
    ASSERT_EQ(a.points[i].y, b.points[i].y) << "vertex " << i;
    ASSERT_EQ(a.points[i].z, b.points[i].z) << "vertex " << i;
  }
  EXPECT_TRUE(a.triangles == b.triangles);
}

void expect_homeomorphic_and_well_shaped(const RemeshResult& r,
  const TriangleMesh& s,
  std::size_t n)
{
  EXPECT_TRUE(r.homeomorphic);
  for (const std::string& m : r.report.messages)
  {
    std::printf("  stitcher: %s\n", m.c_str());
  }
  if (!r.report.has(names::DualCertified))
  { // the stitcher needs every piece's remesh right; the dual needs the partition right
    EXPECT_EQ(r.report.value(names::PieceTopologyMismatches, -1), 0.0);
  }
  const TopologyReport t = analyse_topology(r.mesh);
  EXPECT_EQ(t.n_error_faces, 0u);
  EXPECT_EQ(t.euler_characteristic, analyse_topology(s).euler_characteristic);
  // Seeds were added, but not without bound.
  EXPECT_LE(t.n_vertices, 2 * n + n / 4);
  const RemeshMetrics m = evaluate_remesh(r.mesh, s);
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

TEST(Remesh, KappaCVTCutsAThinSlabAndStitchesItBackHomeomorphic)
{
  const TriangleMesh s = slab();
  const RemeshResult r = remesh(s, params_with(300));
  EXPECT_TRUE(r.homeomorphic);
  EXPECT_GE(r.report.value(names::NumberOfSegments), 2.0); // top and bottom apart
  const TopologyReport t = analyse_topology(r.mesh);
  EXPECT_EQ(t.n_error_faces, 0u);
  EXPECT_EQ(t.euler_characteristic, 2);
  ASSERT_EQ(r.segment.size(), r.mesh.n_faces());
  ASSERT_EQ(r.face_kind.size(), r.mesh.n_faces());
  EXPECT_TRUE(std::any_of(r.face_kind.begin(),
    r.face_kind.end(),
    [](StitchFaceKind k) { return k != StitchFaceKind::Piece; }));
  // Every stage reported its time, and the whole took at least as long as its stages.
  for (const char* stage : { names::LFSSeconds,
         names::CurvatureSeconds,
         names::SegmentationSeconds,
         names::CVTSeconds,
         names::DualSeconds,
         names::FitSeconds })
  {
    EXPECT_TRUE(r.report.has(stage)) << stage;
  }
  EXPECT_GE(r.report.value(names::PipelineSeconds),
    r.report.value(names::CVTSeconds) + r.report.value(names::SegmentationSeconds));
}

TEST(Remesh, ThePhasesGiveWhatRemeshGives)
{
  const TriangleMesh s = slab();
  // Without the slab's creases: with them the first pass lands 5 % above N, and remesh()
  // runs again at a smaller budget (aim_at_n), which the phases alone do not.
  RemeshParams p = params_with(300);
  p.feature_angle_deg = 0;
  const RemeshResult whole = remesh(s, p);
  const PreparedSurface prepared = prepare_remesh(s, p);
  ASSERT_EQ(prepared.segment.size(), s.n_faces());
  ASSERT_EQ(prepared.density.size(), s.n_vertices());
  const RemeshResult phased = finish_remesh(s, prepared, remesh_pieces(s, prepared, p), p);
  expect_same_mesh(whole.mesh, phased.mesh);
  EXPECT_EQ(whole.segment, phased.segment);
}

TEST(Remesh, OneAttemptWhenTheFirstLandsOnN)
{
  RemeshParams p = params_with(300);
  p.feature_angle_deg = 0;
  const RemeshResult r = remesh(slab(), p);
  EXPECT_EQ(r.report.value(names::SeedBudget, 300), 300.0);
  EXPECT_EQ(r.report.value(names::AimAttempts, -1), 1.0);
  EXPECT_EQ(r.report.value(names::AimSeconds, -1), 0.0);
  kcvt_test::expect_consistent_attempts(r.report, 300);
}

TEST(Remesh, PiecesSplitOverWorkersMergeIntoTheSerialResult)
{
  const TriangleMesh s = slab();
  const RemeshParams p = params_with(300);
  const PreparedSurface prepared = prepare_remesh(s, p);
  const RemeshedPieces serial = remesh_pieces(s, prepared, p);
  std::vector<RemeshedPieces> parts;
  for (int w = 0; w < 3; ++w)
  {
    parts.push_back(remesh_pieces(s, prepared, p, {}, w, 3));
  }
  const RemeshedPieces merged = merge_remeshed_pieces(parts);
  EXPECT_EQ(merged.mesh.n_vertices(), serial.mesh.n_vertices());
  EXPECT_EQ(merged.mesh.n_faces(), serial.mesh.n_faces());
  for (const std::string& counter : summed_piece_counters())
  {
    EXPECT_EQ(merged.report.value(counter), serial.report.value(counter)) << counter;
  }
  // Stitched, the merged pieces give the serial result exactly.
  expect_same_mesh(
    finish_remesh(s, prepared, merged, p).mesh, finish_remesh(s, prepared, serial, p).mesh);
}

TEST(Remesh, TheResultDoesNotDependOnTheThreadCount)
{
  const TriangleMesh s = slab();
  expect_same_mesh(remesh(s, params_with(300, 1)).mesh, remesh(s, params_with(300, 2)).mesh);
}

TEST(Remesh, PaperModeKeepsExactlyNSeedsAndTheRawStitches)
{
  const TriangleMesh s = slab();
  RemeshParams p = params_with(300);
  set_paper_mode(p);
  EXPECT_EQ(p.stitch.zip, ZipMethod::Greedy);
  EXPECT_EQ(p.segmentation.merging.order, MergeOrder::Sweep);
  EXPECT_FALSE(p.segmentation.compatibility.cap_radius);
  const RemeshResult r = remesh(s, p);
  EXPECT_EQ(r.report.value(names::NumberOfSeeds), 300.0);
  EXPECT_EQ(r.report.value(names::LoopSeeds), 0.0);
  EXPECT_EQ(r.report.value(names::RetrySeeds), 0.0);
  EXPECT_EQ(r.report.value(names::StitchFlips), 0.0);
  EXPECT_EQ(r.report.value(names::StitchCollapses), 0.0);
  EXPECT_EQ(r.report.value(names::FitMaxDisplacement), 0.0); // no fit
  EXPECT_EQ(r.report.value(names::PaperMode), 1.0);
  // The defaults are not the paper's.
  const RemeshParams d;
  EXPECT_TRUE(d.cvt.refine_short_loops);
  EXPECT_GT(d.cvt.topology_retries, 0);
  EXPECT_TRUE(d.fit_to_surface);
  EXPECT_FALSE(d.paper_mode);
}

TEST(Remesh, BaselinesAreOneUnstitchedPiece)
{
  const TriangleMesh s = make_torus(1.0, 0.4, 48, 24);
  for (RemeshMethod m : { RemeshMethod::UniformCVT, RemeshMethod::LFSCVT })
  {
    RemeshParams p = params_with(400);
    p.method = m;
    const RemeshResult r = remesh(s, p);
    EXPECT_EQ(r.mesh.n_vertices(), 400u);
    EXPECT_TRUE(r.face_kind.empty());
    ASSERT_EQ(r.segment.size(), r.mesh.n_faces());
    EXPECT_TRUE(std::all_of(r.segment.begin(), r.segment.end(), [](int l) { return l == 0; }));
    EXPECT_FALSE(r.report.has(names::NumberOfSegments));
    EXPECT_EQ(r.report.has(names::LFSSeconds), m == RemeshMethod::LFSCVT);
    EXPECT_EQ(r.report.value(names::Method), static_cast<double>(static_cast<int>(m)));
  }
}

TEST(Remesh, AWrongResultSaysWhatDiffers)
{
  // Uniform CVT with few seeds on a slab thinner than the spacing: cells straddle the two
  // sheets (the CLI test's case).
  const TriangleMesh s = make_box(1.0, 1.0, 0.05, 0.025);
  RemeshParams p = params_with(300);
  p.method = RemeshMethod::UniformCVT;
  const RemeshResult r = remesh(s, p);
  EXPECT_FALSE(r.homeomorphic);
  ASSERT_FALSE(r.topology_defects.empty());
  EXPECT_EQ(r.report.value(names::Homeomorphic, -1), 0.0);
  const TopologyReport w = analyse_topology(r.mesh);
  const bool names_a_defect = std::any_of(r.topology_defects.begin(),
    r.topology_defects.end(),
    [&](const std::string& d)
    {
      return (w.n_nonmanifold_edges > 0 && d.find("non-manifold edges") != std::string::npos) ||
        d.find("Euler characteristic") != std::string::npos ||
        d.find("components") != std::string::npos;
    });
  EXPECT_TRUE(names_a_defect) << r.topology_defects.front();
  EXPECT_EQ(r.report.value(std::string(names::ReferencePrefix) + names::Components, -1), 1.0);
  // kappa-CVT on the same slab is homeomorphic and says nothing.
  const RemeshResult k = remesh(s, params_with(300));
  EXPECT_TRUE(k.homeomorphic);
  EXPECT_TRUE(k.topology_defects.empty());
}

TEST(Remesh, ASampleCountOutOfRangeNamesTheStage)
{
  // Any N in [4, 10^7] is accepted whatever the input's size (DESIGN §19).
  const TriangleMesh s = make_icosphere(1);
  for (std::size_t n : { std::size_t(3), std::size_t(10000001) })
  {
    try
    {
      remesh(s, params_with(n));
      ADD_FAILURE() << "N = " << n << " was accepted";
    }
    catch (const InvalidInput& e)
    {
      EXPECT_NE(
        std::string(e.what()).find("The cvt stage failed: NumberOfSamples is"), std::string::npos)
        << e.what();
    }
  }
}

TEST(Remesh, AnAbortStopsThePipeline)
{
  const TriangleMesh s = slab();
  int calls = 0;
  EXPECT_THROW(
    remesh(s, params_with(300), [&](double, const std::string&) { return ++calls < 3; }), Aborted);
  EXPECT_EQ(calls, 3);
}

TEST(KappaCVTPipeline, CastingAt1000KeepsItsNineHandles)
{
  KCVT_READ_SHARED_MESH_OR_SKIP(casting, "casting_vhacd.off");
  // The stitcher: the paper's fixed seed count fails, the piece-topology steps fix it.
  RemeshParams fixed = params_with(1000, 0);
  fixed.assembly = PieceAssembly::Stitch;
  fixed.cvt.refine_short_loops = false; // kcvt --fixed-count: the paper's seed count
  fixed.cvt.topology_retries = 0;
  EXPECT_FALSE(remesh(casting, fixed).homeomorphic);
  RemeshParams stitch = params_with(1000, 0);
  stitch.assembly = PieceAssembly::Stitch;
  // Every face a source (DESIGN §4.2.1): the stitcher's worst triangle on this casting is
  // fragile to the segmentation (Q_min 0.31 so, 0.18 with the default sources, which
  // leave a fourth, flagged segment of 3.2 cells; 0.29 and 0.22 at source_spacing 0.1 and
  // 0.15), and the test is about the piece-topology steps.
  stitch.segmentation.compatibility.source_spacing = 0.0;
  const RemeshResult s = remesh(casting, stitch);
  expect_homeomorphic_and_well_shaped(s, casting, 1000);
  EXPECT_GT(s.report.value(names::RetriedPieces) + s.report.value(names::NarrowBandPoints), 0.0);
  // With the default sources the stitcher's result stays homeomorphic.
  stitch.segmentation.compatibility.source_spacing =
    RemeshParams().segmentation.compatibility.source_spacing;
  EXPECT_TRUE(remesh(casting, stitch).homeomorphic);
  // The default, the dual: certified, at N within 2%.
  const RemeshResult r = remesh(casting, params_with(1000, 0));
  expect_homeomorphic_and_well_shaped(r, casting, 1000);
  EXPECT_EQ(r.report.value(names::DualCertified), 1.0);
  EXPECT_NEAR(static_cast<double>(r.mesh.n_vertices()), 1000.0, 20.0);
}

TEST(KappaCVTPipeline, TurbineAt800KeepsItsHoles)
{
  KCVT_READ_SHARED_MESH_OR_SKIP(turbine, "turbine_cgal.off");
  RemeshParams stitch = params_with(800, 0);
  stitch.assembly = PieceAssembly::Stitch;
  const RemeshResult s = remesh(turbine, stitch);
  expect_homeomorphic_and_well_shaped(s, turbine, 800);
  EXPECT_GT(s.report.value(names::ShortLoops), 0.0); // the small holes were refined
  // The dual without the creases (FeatureAngle 0): certified, N within 2 %, well shaped.
  RemeshParams round = params_with(800, 0);
  round.feature_angle_deg = 0;
  const RemeshResult r = remesh(turbine, round);
  expect_homeomorphic_and_well_shaped(r, turbine, 800);
  EXPECT_EQ(r.report.value(names::DualCertified), 1.0);
  EXPECT_NEAR(static_cast<double>(r.mesh.n_vertices()), 800.0, 16.0);
  // With them (the default): the same, but two vertices of one crease 0.15 spacings apart
  // where its holder changes leave Q_min at 0.25 (DESIGN §23.6); the creases are closer.
  const RemeshResult c = remesh(turbine, params_with(800, 0));
  EXPECT_TRUE(c.homeomorphic);
  EXPECT_EQ(c.report.value(names::DualCertified), 1.0);
  EXPECT_NEAR(static_cast<double>(c.mesh.n_vertices()), 800.0, 16.0);
  const RemeshMetrics mc = evaluate_remesh(c.mesh, turbine), mr = evaluate_remesh(r.mesh, turbine);
  EXPECT_GE(mc.q_min, 0.2);
  EXPECT_LT(mc.feature_distance.mean, mr.feature_distance.mean);
}
