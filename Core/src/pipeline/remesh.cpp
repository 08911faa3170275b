// The whole pipeline as a list of phases: prepare (lfs, curvature, segmentation, density),
// remesh the pieces (restricted CVT), finish (stitch, fit). Each stage is called with the
// parameters RemeshParams holds, so the VTK remesher, the CLI and the tests run the same
// thing.
#include "kcvt/remesh.h"

#include "kcvt/features.h"

#include "kcvt/cvt.h"
#include "kcvt/density.h"
#include "kcvt/errors.h"
#include "kcvt/names.h"
#include "kcvt/refine.h"
#include "kcvt/repair.h"
#include "kcvt/submesh.h"
#include "kcvt/topology.h"
#include "util/timing.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>
#include <utility>

namespace kcvt
{

RemeshParams::RemeshParams()
{
  // The pipeline's defaults where they differ from the stages' own (see remesh.h).
  segmentation.compatibility.cap_radius = true;
  // Sources at r_A / 8 (DESIGN §4.2.1): the segmentation's cost follows the input's size,
  // not its square over N.
  segmentation.compatibility.source_spacing = 0.125;
  cvt.cvt.project_to_surface = true;
  cvt.refine_short_loops = true;
  cvt.topology_retries = 5;
  // lfs from the vertices alone on a fine input (DESIGN §3.8, §19: the segmentation's
  // defaults were set on it; densifying triples the casting's vertex count at N = 1000);
  // a coarse input, refined, is densified regardless.
  lfs.add_surface_samples = false;
}

void set_paper_mode(RemeshParams& p)
{
  p.paper_mode = true;
  // A fixed seed count: N seeds, allocated by the integral of rho, nothing added.
  p.cvt.refine_short_loops = false;
  p.cvt.topology_retries = 0;
  p.cvt.cvt.repair_topology = false;
  p.cvt.allocation = SeedAllocation::Density;
  // Algorithm 1 as published: sweeps, r_A = 2.2 lfs uncapped, no post-passes.
  p.segmentation.compatibility.cap_radius = false;
  p.segmentation.compatibility.source_spacing = 0.0;
  p.segmentation.merging.order = MergeOrder::Sweep;
  p.segmentation.merging.min_segment_seeds = 0;
  p.segmentation.merging.smooth_passes = 0;
  // The paper's stitches: greedy zipping, left as they are.
  p.assembly = PieceAssembly::Stitch;
  p.stitch.zip = ZipMethod::Greedy;
  p.stitch.relax_iterations = 0;
  p.stitch.flip_edges = false;
  p.fit_to_surface = false;
  // The paper's CVT lets the seeds of border cells sit inside.
  p.preserve_boundary = false;
  p.feature_angle_deg = 0; // creases are rounded off, as in the paper
}

namespace
{

using detail::Clock;
using detail::seconds_since;

//! A wall time of the report (names.h: `<Stage>Seconds`).
bool is_seconds(const std::string& name)
{
  return name.size() > 7 && name.compare(name.size() - 7, 7, "Seconds") == 0;
}

//! Runs one stage; its precondition failures name the stage.
template <typename Body>
auto run_stage(const char* stage, Body&& body)
{
  try
  {
    return body();
  }
  catch (const InvalidInput& e)
  {
    throw InvalidInput(std::string("The ") + stage + " stage failed: " + e.what());
  }
}

//! A point of a caller's crease is on the surface's vertex within this much of the diagonal.
constexpr double kFeaturePointTolerance = 1e-6;

//! Creases shorter than this many local spacings are dropped (DESIGN §23.1).
constexpr double kMinLineSpacings = 2.0;

//! Corners closer than this many local spacings to kept ones are dropped (DESIGN §23.1).
constexpr double kCornerSeparation = 0.5;

//! Line edges closer than this many local spacings to kept ones of another line are dropped
//! (DESIGN §23.1): the strip between two lines d apart is made of triangles of base h and
//! height d, whose Q is 0.48 at d = 0.3 h (0.5 at 0.315 h): the quality the corner rule
//! keeps, above the target 0.30 with room for vertices off the ideal strip.
constexpr double kLineSeparation = 0.3;

//! A line's vertex where it turns by more than this is a knot (DESIGN §23.10): a chord that
//! skips it, its ends h / 2 away, passes h / 4 sin(turn) from it, under 1 % of h here.
constexpr double kKnotTurnDeg = 1.0;

//! A bend is a knot when the bends or ends next to it along its line, the other creases and
//! the corners are at least this many local spacings away (DESIGN §23.10): the corners' 1/2
//! with room, so that a knot is one of the line's own vertices at about its spacing.
constexpr double kKnotSeparation = 2.0 / 3.0;

//! The sharp creases and corners kappa-CVT keeps (RemeshParams::feature_angle_deg, DESIGN
//! §23): detected on the surface the phases work on (the same on every worker), the
//! corners thinned to the spacing of N seeds with the density \p rho.
FeatureSet surface_features(const TriangleMesh& surface,
  const std::vector<double>& rho,
  const RemeshParams& params)
{
  if (params.method != RemeshMethod::KappaCVT ||
    (!(params.feature_angle_deg > 0) && params.feature_polylines.empty()))
  {
    return {};
  }
  FeatureParams fp;
  fp.feature_angle_deg = params.feature_angle_deg;
  FeatureSet f = run_stage("features", [&] { return detect_features(surface, fp); });
  // A corner where a line turns by more than this (the default angle when detection is off).
  const double turn = fp.feature_angle_deg > 0 ? fp.feature_angle_deg : 40;
  if (!params.feature_polylines.empty())
  { // the caller's creases, with the detected ones
    std::vector<MeshEdge> edges = f.sharp_edges;
    const std::vector<MeshEdge> given = run_stage("features",
      [&]
      {
        return edges_along_polylines(surface,
          params.feature_polylines,
          kFeaturePointTolerance * bounding_box(surface).diagonal());
      });
    edges.insert(edges.end(), given.begin(), given.end());
    const std::vector<std::uint32_t> detected_corners = f.corners;
    f = features_from_edges(surface, edges, turn);
    add_corners(f, detected_corners);
  }
  const double h0 = cvt_unit_spacing(surface, rho, params.n_samples);
  std::vector<double> spacing(surface.n_vertices(), h0);
  for (std::size_t v = 0; v < spacing.size() && !rho.empty(); ++v)
  {
    spacing[v] = h0 * std::pow(rho[v], -0.25);
  }
  const std::vector<MeshEdge> detected = f.sharp_edges; // all, for the knots
  f.sharp_edges = thin_feature_lines(surface, f, spacing, kLineSeparation, kCornerSeparation);
  const std::vector<std::uint32_t> corners = f.corners;
  f = drop_short_lines(
    surface, features_from_edges(surface, f.sharp_edges, turn), spacing, kMinLineSpacings, turn);
  add_corners(f, corners); // the detected corners still on a kept line
  f.corners = thin_corners(surface, f, spacing, kCornerSeparation);
  // The bends of the lines, kept as vertices as the corners are (DESIGN §23.10).
  if (params.feature_knots)
  {
    f.knots = add_line_knots(surface, f, spacing, kKnotSeparation, kKnotTurnDeg, detected);
  }
  std::vector<std::uint32_t> corners_and_knots;
  std::set_union(f.corners.begin(),
    f.corners.end(),
    f.knots.begin(),
    f.knots.end(),
    std::back_inserter(corners_and_knots));
  f.corners = std::move(corners_and_knots);
  return f;
}

//! The largest N accepted (memory, not the input's size, limits it).
constexpr std::size_t kMaxSamples = 10000000;

void require_feature_angle(double angle)
{
  if (!(angle >= 0 && angle <= 180))
  {
    throw InvalidInput("The features stage failed: FeatureAngle is " + std::to_string(angle) +
      "; it must be between 0 and 180 degrees");
  }
}

void require_sample_count(std::size_t n)
{
  // Any count for any input: a coarse one is refined first (DESIGN §19).
  if (n < 4 || n > kMaxSamples)
  {
    throw InvalidInput("The cvt stage failed: NumberOfSamples is " + std::to_string(n) +
      "; it must be at least 4 and at most " + std::to_string(kMaxSamples));
  }
}

//! RepairInput, or the check that the input needs none (DESIGN §19).
void repair_phase(const TriangleMesh& input, const RemeshParams& params, PreparedSurface& p)
{
  if (!params.repair_input)
  {
    require_manifold(input, "Cannot remesh");
    return;
  }
  RepairResult r = run_stage("repair", [&] { return repair_mesh(input); });
  add_to_report(p.report, r.counts);
  p.surface = std::move(r.mesh);
}

//! Every stage reads S's orientation (normals, crease angles, the dual's triangles "oriented
//! like S"): an orientable input whose faces disagree across some edges is oriented first
//! (orient_faces, DESIGN §18.4). A repaired input is oriented already.
void orient_phase(const TriangleMesh& input, PreparedSurface& p)
{
  OrientResult o = orient_faces(working_surface(input, p));
  p.report.set(names::ReorientedFaces, static_cast<double>(o.reversed_faces));
  p.report.set(names::ReorientedPatches, static_cast<double>(o.patches));
  if (o.reversed_faces > 0)
  {
    p.surface = std::move(o.mesh);
  }
}

//! The fields and the segmentation live on a linear subdivision of a coarse input
//! (DESIGN §19); the baselines' uniform CVT needs no field and remeshes the input itself.
void refine_phase(const TriangleMesh& input, const RemeshParams& params, PreparedSurface& p)
{
  if (params.method == RemeshMethod::UniformCVT || !params.refine_coarse_input)
  {
    return;
  }
  const TriangleMesh& surface = working_surface(input, p);
  CoarseRefineParams rp;
  rp.n_samples = params.n_samples;
  rp.min_vertices = static_cast<std::size_t>(std::max(params.curvature.min_points, 1));
  CoarseRefinement r = refine_coarse_input(surface, rp);
  p.report.set(names::RefinedInput, r.refined ? 1 : 0);
  if (r.refined)
  {
    p.report.set(names::RefinedVertices, static_cast<double>(r.mesh.n_vertices()));
    p.report.set(names::RefineEdgeLength, r.max_edge_length);
    p.report.set(names::RefineSeconds, r.seconds);
    p.surface = std::move(r.mesh);
  }
}

// Shares of the progress bar: kappa-CVT lfs, curvature, segmentation | cvt | stitch.
constexpr double kPrepareShare = 0.45 / 0.95, kPiecesShare = 0.40 / 0.95;

std::vector<double> estimate_lfs_phase(const TriangleMesh& surface,
  bool refined,
  const RemeshParams& params,
  const ProgressCallback& progress,
  Report& report)
{
  LFSParams lp = params.lfs;
  lp.threads = params.threads;
  // A refined coarse input is sampled at the output's spacing, not at its feature size
  // (DESIGN §19): its lfs needs the surface samples.
  lp.add_surface_samples = lp.add_surface_samples || refined;
  lp.progress = progress;
  LFSResult lfs = run_stage("lfs", [&] { return estimate_lfs(surface, lp); });
  add_to_report(report, lfs);
  return std::move(lfs.lfs);
}

std::vector<double> estimate_curvature_phase(const TriangleMesh& surface,
  const RemeshParams& params,
  const ProgressCallback& progress,
  Report& report)
{
  CurvatureParams cp = params.curvature;
  cp.threads = params.threads;
  cp.progress = progress;
  CurvatureResult c = run_stage("curvature", [&] { return estimate_curvature(surface, cp); });
  add_to_report(report, c);
  return std::move(c.kappa_max);
}

std::vector<int> segment_phase(const TriangleMesh& surface,
  const std::vector<double>& lfs,
  const RemeshParams& params,
  const ProgressCallback& progress,
  Report& report)
{
  SegmentationParams sp = params.segmentation;
  sp.compatibility.n_samples = std::max<std::size_t>(4, params.n_samples);
  sp.merging.n_samples = sp.compatibility.n_samples;
  sp.threads = params.threads;
  sp.progress = progress;
  const SegmentationResult s =
    run_stage("segmentation", [&] { return segment_curvature_dominant(surface, lfs, sp); });
  add_to_report(report, s);
  return std::vector<int>(s.segment.begin(), s.segment.end());
}

} // namespace

const TriangleMesh& working_surface(const TriangleMesh& input, const PreparedSurface& prepared)
{
  return prepared.surface.triangles.empty() ? input : prepared.surface;
}

PreparedSurface prepare_remesh(const TriangleMesh& input,
  const RemeshParams& params,
  const ProgressCallback& progress)
{
  require_sample_count(params.n_samples);
  require_feature_angle(params.feature_angle_deg);
  PreparedSurface p;
  repair_phase(input, params, p);
  orient_phase(input, p);
  refine_phase(input, params, p);
  const TriangleMesh& surface = working_surface(input, p);
  const bool refined = p.report.value(names::RefinedInput, 0.0) > 0;
  switch (params.method)
  {
    case RemeshMethod::KappaCVT:
    {
      p.lfs =
        estimate_lfs_phase(surface, refined, params, sub_progress(progress, 0.0, 0.2), p.report);
      const std::vector<double> kappa =
        estimate_curvature_phase(surface, params, sub_progress(progress, 0.2, 0.4), p.report);
      p.segment = segment_phase(surface, p.lfs, params, sub_progress(progress, 0.4, 1.0), p.report);
      p.density = run_stage("cvt", [&] { return sqrt_curvature_density(surface, kappa); });
      break;
    }
    case RemeshMethod::LFSCVT:
      p.lfs = estimate_lfs_phase(surface, refined, params, progress, p.report);
      p.density = run_stage("cvt", [&] { return inverse_lfs_squared_density(surface, p.lfs); });
      break;
    case RemeshMethod::UniformCVT:
      break;
  }
  if (!p.density.empty())
  {
    apply_density_exponent(p.density, params.density_exponent);
  }
  return p;
}

RemeshedPieces remesh_pieces(const TriangleMesh& input,
  const PreparedSurface& prepared,
  const RemeshParams& params,
  const ProgressCallback& progress,
  int partition_index,
  int partition_count)
{
  const TriangleMesh& surface = working_surface(input, prepared);
  RemeshedPieces out;
  if (params.method == RemeshMethod::KappaCVT)
  {
    PiecewiseCVTParams pp = params.cvt;
    if (params.assembly == PieceAssembly::Dual)
    { // the dual's closed-ball refinement replaces the piece-topology steps
      pp.refine_short_loops = false;
      pp.topology_retries = 0;
      pp.cvt.repair_topology = false;
    }
    pp.cvt.n_samples = params.n_samples;
    pp.cvt.preserve_boundary = params.preserve_boundary;
    if (params.assembly == PieceAssembly::Dual)
    {
      const FeatureSet features = surface_features(surface, prepared.density, params);
      pp.feature_edges = features.sharp_edges;
      pp.feature_corners = features.corners;
    }
    pp.cvt.threads = params.threads;
    pp.cvt.progress = progress;
    pp.partition_index = partition_index;
    pp.partition_count = partition_count;
    PiecewiseCVTResult r = run_stage(
      "cvt", [&] { return run_piecewise_cvt(surface, prepared.segment, prepared.density, pp); });
    add_to_report(out.report, r);
    out.mesh = std::move(r.mesh);
    out.face_label = std::move(r.face_label);
    for (const PieceResult& piece : r.pieces) // gather() puts the pieces' points in this order
    {
      out.vertex_label.insert(out.vertex_label.end(), piece.cvt.mesh.n_vertices(), piece.label);
    }
    return out;
  }
  if (partition_index != 0)
  {
    return out; // a baseline is one piece: worker 0 does it
  }
  CVTParams cp = params.cvt.cvt;
  cp.n_samples = params.n_samples;
  cp.density = prepared.density;
  cp.repair_topology = false; // Table 1 counts the baselines' errors
  cp.preserve_boundary = params.preserve_boundary;
  cp.threads = params.threads;
  cp.progress = progress;
  CVTResult r = run_stage("cvt", [&] { return run_cvt(surface, cp); });
  add_to_report(out.report, r);
  out.mesh = std::move(r.mesh);
  out.face_label.assign(out.mesh.n_faces(), 0);
  return out;
}

RemeshedPieces merge_remeshed_pieces(const std::vector<RemeshedPieces>& parts)
{
  RemeshedPieces all;
  const std::vector<std::string>& summed = summed_piece_counters();
  for (const RemeshedPieces& part : parts)
  {
    const auto offset = static_cast<std::uint32_t>(all.mesh.n_vertices());
    all.mesh.points.insert(all.mesh.points.end(), part.mesh.points.begin(), part.mesh.points.end());
    for (Triangle t : part.mesh.triangles)
    {
      all.mesh.triangles.push_back({ t[0] + offset, t[1] + offset, t[2] + offset });
    }
    all.face_label.insert(all.face_label.end(), part.face_label.begin(), part.face_label.end());
    all.vertex_label.insert(
      all.vertex_label.end(), part.vertex_label.begin(), part.vertex_label.end());
    for (const auto& [name, value] : part.report.values)
    {
      const bool is_sum = std::find(summed.begin(), summed.end(), name) != summed.end();
      const bool is_time = is_seconds(name);
      const double before = all.report.value(name, 0.0);
      all.report.set(name, is_sum ? before + value : is_time ? std::max(before, value) : value);
    }
    for (const auto& [name, values] : part.report.arrays)
    {
      std::vector<double> sum = values;
      for (const auto& [n, v] : all.report.arrays)
      {
        if (n == name)
        {
          sum.resize(std::max(sum.size(), v.size()), 0.0);
          for (std::size_t i = 0; i < v.size(); ++i)
          {
            sum[i] += v[i];
          }
        }
      }
      all.report.set_array(name, std::move(sum));
    }
  }
  return all;
}

namespace
{

RemeshResult stitch_phase(const TriangleMesh& surface,
  const PreparedSurface& prepared,
  const RemeshedPieces& pieces,
  const RemeshParams& params,
  const ProgressCallback& progress)
{
  // One piece per label, with its own compact vertices.
  const int n_labels = pieces.face_label.empty()
    ? 0
    : *std::max_element(pieces.face_label.begin(), pieces.face_label.end()) + 1;
  std::vector<SubMesh> split = split_by_label(pieces.mesh, pieces.face_label, n_labels);
  std::vector<PieceInput> inputs;
  for (int label = 0; label < n_labels; ++label)
  {
    if (!split[label].mesh.triangles.empty())
    {
      inputs.push_back({ label, std::move(split[label].mesh) });
    }
  }
  StitchParams sp = params.stitch;
  sp.fit_to_surface = params.fit_to_surface;
  sp.threads = params.threads;
  sp.progress = progress;
  StitchResult s =
    run_stage("stitching", [&] { return stitch_pieces(surface, prepared.segment, inputs, sp); });
  RemeshResult r;
  add_to_report(r.report, s);
  r.mesh = std::move(s.mesh);
  r.segment = std::move(s.face_label);
  r.face_kind = std::move(s.face_kind);
  r.homeomorphic = s.validation.homeomorphic;
  return r;
}

//! The dual of the pieces' partition (DESIGN §20), then the surface fit.
RemeshResult dual_phase(const TriangleMesh& surface,
  const PreparedSurface& prepared,
  const RemeshedPieces& pieces,
  const RemeshParams& params,
  const ProgressCallback& progress)
{
  const int n_labels = prepared.segment.empty()
    ? 0
    : *std::max_element(prepared.segment.begin(), prepared.segment.end()) + 1;
  std::vector<std::vector<Vec3>> seeds(static_cast<std::size_t>(n_labels));
  for (std::size_t v = 0; v < pieces.mesh.n_vertices() && v < pieces.vertex_label.size(); ++v)
  {
    const int l = pieces.vertex_label[v];
    if (l >= 0 && l < n_labels)
    {
      seeds[static_cast<std::size_t>(l)].push_back(pieces.mesh.points[v]);
    }
  }
  DualAssemblyParams dp = params.dual;
  dp.preserve_boundary = params.preserve_boundary;
  const FeatureSet features = surface_features(surface, prepared.density, params);
  dp.feature_edges = features.sharp_edges;
  dp.feature_corners = features.corners;
  dp.feature_knots = features.knots;
  dp.threads = params.threads;
  if (dp.target_vertices == 0 && dp.max_rounds > 0)
  {
    dp.target_vertices = params.n_samples; // aim_at_n() sets the user's N when it moves the budget
  }
  dp.progress = sub_progress(progress, 0.0, 0.8);
  DualAssemblyResult d = run_stage("dual assembly",
    [&]
    { return assemble_dual(surface, prepared.segment, prepared.density, std::move(seeds), dp); });
  RemeshResult r;
  add_to_report(r.report, d);
  if (!features.knots.empty())
  {
    r.report.set(names::FeatureKnots, static_cast<double>(features.knots.size()));
  }
  r.mesh = std::move(d.mesh);
  r.segment = std::move(d.face_label);
  for (DualFaceKind k : d.face_kind)
  {
    r.face_kind.push_back(k == DualFaceKind::VoronoiVertex ? StitchFaceKind::Piece
        : k == DualFaceKind::Border                        ? StitchFaceKind::Strip
                                                           : StitchFaceKind::Connector);
  }
  if (params.fit_to_surface)
  {
    const auto t0 = Clock::now();
    SurfaceFitParams fp = params.fit;
    fp.threads = params.threads;
    fp.fixed_vertices = d.feature_vertex; // the vertices on the creases stay on them
    const SurfaceFitReport fit =
      run_stage("dual assembly", [&] { return fit_to_surface(r.mesh, surface, fp); });
    add_to_report(r.report, fit, seconds_since(t0));
  }
  return r;
}

RemeshResult fit_phase(const TriangleMesh& surface,
  const RemeshedPieces& pieces,
  const RemeshParams& params)
{
  RemeshResult r;
  r.mesh = pieces.mesh;
  r.segment = pieces.face_label;
  if (params.fit_to_surface)
  {
    const auto t0 = Clock::now();
    SurfaceFitParams fp = params.fit;
    fp.threads = params.threads;
    const SurfaceFitReport fit =
      run_stage("cvt", [&] { return fit_to_surface(r.mesh, surface, fp); });
    add_to_report(r.report, fit, seconds_since(t0));
  }
  return r;
}

//! What differs between the topology of the result and of the input, one line each.
std::vector<std::string> topology_defects(const TopologyReport& w, const TopologyReport& s)
{
  std::vector<std::string> defects;
  const auto differ = [&](std::size_t got, std::size_t want, const char* what)
  {
    if (got != want)
    {
      defects.push_back(
        std::to_string(got) + " " + what + " (the input has " + std::to_string(want) + ")");
    }
  };
  differ(w.n_components, s.n_components, "components");
  differ(w.n_boundary_loops, s.n_boundary_loops, "boundary loops");
  if (w.euler_characteristic != s.euler_characteristic)
  {
    defects.push_back("Euler characteristic " + std::to_string(w.euler_characteristic) +
      " (the input has " + std::to_string(s.euler_characteristic) + ")");
  }
  if (w.n_nonmanifold_edges > 0)
  {
    defects.push_back(std::to_string(w.n_nonmanifold_edges) + " non-manifold edges");
  }
  if (w.n_nonmanifold_vertices > 0)
  {
    defects.push_back(std::to_string(w.n_nonmanifold_vertices) + " non-manifold vertices");
  }
  if (!w.orientable && s.orientable)
  {
    defects.push_back("not orientable");
  }
  return defects;
}

void check_topology(const TriangleMesh& surface, RemeshResult& r)
{
  const TopologyReport w = analyse_topology(r.mesh), s = analyse_topology(surface);
  r.homeomorphic = homeomorphic(w, s);
  r.topology_defects = r.homeomorphic ? std::vector<std::string>{} : topology_defects(w, s);
  const auto both = [&](const std::string& name, double got, double want)
  {
    r.report.set(name, got);
    r.report.set(names::ReferencePrefix + name, want);
  };
  r.report.set(names::Homeomorphic, r.homeomorphic ? 1 : 0);
  both(names::Components, static_cast<double>(w.n_components), static_cast<double>(s.n_components));
  both(names::BoundaryLoops,
    static_cast<double>(w.n_boundary_loops),
    static_cast<double>(s.n_boundary_loops));
  both(names::EulerCharacteristic,
    static_cast<double>(w.euler_characteristic),
    static_cast<double>(s.euler_characteristic));
  r.report.set(names::NonManifoldEdges, static_cast<double>(w.n_nonmanifold_edges));
  r.report.set(names::NonManifoldVertices, static_cast<double>(w.n_nonmanifold_vertices));
}

} // namespace

RemeshResult finish_remesh(const TriangleMesh& input,
  const PreparedSurface& prepared,
  const RemeshedPieces& pieces,
  const RemeshParams& params,
  const ProgressCallback& progress)
{
  const TriangleMesh& surface = working_surface(input, prepared);
  RemeshResult r = params.method != RemeshMethod::KappaCVT ? fit_phase(surface, pieces, params)
    : params.assembly == PieceAssembly::Dual
    ? dual_phase(surface, prepared, pieces, params, progress)
    : stitch_phase(surface, prepared, pieces, params, progress);
  Report report = prepared.report;
  report.merge(pieces.report);
  report.merge(r.report);
  r.report = std::move(report);
  check_topology(surface, r);
  if (params.repair_input)
  {
    r.reference = surface;
  }
  return r;
}

namespace
{

//! |V - N| > 2% of N.
bool off_target(const RemeshResult& r, std::size_t n)
{
  const double v = static_cast<double>(r.mesh.n_vertices());
  return std::fabs(v - static_cast<double>(n)) > 0.02 * static_cast<double>(n);
}

//! The attempts of remesh(): each remeshes the pieces and assembles them once. The stage
//! times of each (those not of the prepared surface) add up, so that the report's stages
//! account for PipelineSeconds however many attempts the budget loop and the crease
//! fallback made.
struct AttemptLog
{
  int attempts = 0;
  double rerun_seconds = 0;                            // the attempts after the first
  std::vector<std::pair<std::string, double>> seconds; // per `<Stage>Seconds`: the sum

  //! One attempt: remesh_pieces() and finish_remesh() with \p params.
  RemeshResult run(const TriangleMesh& surface,
    const PreparedSurface& prepared,
    const RemeshParams& params,
    const ProgressCallback& pieces_progress = {},
    const ProgressCallback& finish_progress = {})
  {
    const auto t0 = Clock::now();
    const auto count = [&]
    {
      if (attempts++ > 0)
      {
        rerun_seconds += seconds_since(t0);
      }
    };
    try
    {
      RemeshResult r = finish_remesh(surface,
        prepared,
        remesh_pieces(surface, prepared, params, pieces_progress),
        params,
        finish_progress);
      count();
      add(r.report, prepared.report);
      return r;
    }
    catch (...)
    {
      count();
      throw;
    }
  }
  void add(const Report& report, const Report& prepared)
  {
    for (const auto& [name, value] : report.values)
    {
      if (!is_seconds(name) || prepared.has(name))
      {
        continue;
      }
      const auto it = std::find_if(
        seconds.begin(), seconds.end(), [&](const auto& entry) { return entry.first == name; });
      if (it == seconds.end())
      {
        seconds.emplace_back(name, value);
      }
      else
      {
        it->second += value;
      }
    }
  }
  //! The sums into the kept result's report, with AimAttempts and AimSeconds.
  void write(Report& report) const
  {
    for (const auto& [name, value] : seconds)
    {
      report.set(name, value);
    }
    report.set(names::AimAttempts, attempts);
    report.set(names::AimSeconds, rerun_seconds);
  }
};

//! The budget loop aims the dual's count (before its splits up to N) at this fraction of N
//! (DESIGN §20.5): the seeds the refinement inserts vary by a few percent between budgets.
constexpr double kAimFraction = 0.95;

//! kappa-CVT with the dual assembly: the seeds the closed-ball refinement inserted come out
//! of the rest of the surface. While the result has more than N (1 + 2%) vertices, the
//! pieces are remeshed again with the budget moved by the miss (the segmentation stays), up
//! to three times; the homeomorphic result nearest to N is kept. When it is still above,
//! MinimumSamples says how many vertices the topology took.
RemeshResult aim_at_n(const TriangleMesh& surface,
  const PreparedSurface& prepared,
  const RemeshParams& params,
  RemeshResult r,
  AttemptLog& log)
{
  const std::size_t n = params.n_samples;
  if (params.method != RemeshMethod::KappaCVT || params.assembly != PieceAssembly::Dual ||
    params.dual.max_rounds == 0 || !r.homeomorphic || r.mesh.n_vertices() <= n || !off_target(r, n))
  {
    return r;
  }
  RemeshParams p = params;
  const double nd = static_cast<double>(n);
  // The splits that topped a result up to N (DualAssemblyParams::target_vertices): the aim
  // leaves (1 - kAimFraction) N for them; a result that took more than twice that came from
  // a budget too low for the seeds the topology took, and its split edges are no CVT (man at
  // N = 1000: a budget of 4 seeds, 220 inserted, 776 splits, H_mean twice the others').
  const auto splits = [](const RemeshResult& x) { return x.report.value(names::DualSplits, 0.0); };
  const double max_splits = 2 * (1 - kAimFraction) * nd;
  // How far a result is from N seeds of a CVT: its count's miss, and the splits past the most.
  const auto gap = [&](const RemeshResult& x)
  {
    return std::fabs(static_cast<double>(x.mesh.n_vertices()) - nd) +
      std::max(0.0, splits(x) - max_splits);
  };
  const auto done = [&](const RemeshResult& x)
  { return !off_target(x, n) && splits(x) <= max_splits; };
  std::size_t budget = n, best_budget = n;
  p.dual.target_vertices = n;
  const double aim = kAimFraction * nd;
  // The dual's own count (before the splits): what the budget moves. The budgets tried so
  // far bracket the one that gives the aim: `high` gave more, `low` less (or no homeomorphic
  // result: the refinement inserts at most as many seeds as it was given, so a budget too low
  // for the topology fails), 0 while none did.
  double v = static_cast<double>(r.mesh.n_vertices()) - splits(r);
  double high = nd, low = 0;
  double previous_budget = 0, previous_v = 0; // the try before, homeomorphic
  for (int attempt = 0; attempt < 3 && !done(r); ++attempt)
  {
    // The seeds the topology takes barely depend on the budget: move it by the miss at
    // first, then by the secant through the last two homeomorphic tries (its slope
    // dV/dbudget kept within [1/4, 4]), inside the bracket (else half way across it). The
    // seeds the refinement inserts vary from one budget to the next by a few percent, so
    // the aim is 5% under N: the dual assembly tops a certified result up to N
    // (DualAssemblyParams::target_vertices).
    double slope = 1;
    if (previous_budget > 0 && static_cast<double>(budget) != previous_budget)
    {
      slope =
        std::clamp((v - previous_v) / (static_cast<double>(budget) - previous_budget), 0.25, 4.0);
    }
    double next = static_cast<double>(budget) + (aim - v) / slope;
    if (!(next > low && next < high))
    {
      next = low > 0 ? 0.5 * (low + high) : std::max(next, 4.0);
    }
    const std::size_t b = static_cast<std::size_t>(std::max(4.0, std::round(next)));
    if (b == budget)
    {
      break;
    }
    p.n_samples = b;
    RemeshResult again;
    try
    {
      again = log.run(surface, prepared, p);
    }
    catch (const Aborted&)
    {
      throw;
    }
    catch (const Error&)
    { // a budget the pieces cannot take: keep what there is
      break;
    }
    const double count = static_cast<double>(again.mesh.n_vertices()) - splits(again);
    if (!again.homeomorphic || count < aim)
    {
      low = std::max(low, static_cast<double>(b));
    }
    else
    {
      high = std::min(high, static_cast<double>(b));
    }
    if (again.homeomorphic)
    { // the secant's points
      previous_budget = static_cast<double>(budget);
      previous_v = v;
      budget = b;
      v = count;
    }
    if (again.homeomorphic && gap(again) < gap(r))
    {
      r = std::move(again);
      best_budget = b;
    }
  }
  p.n_samples = best_budget;
  r.report.set(names::SeedBudget, static_cast<double>(p.n_samples));
  if (off_target(r, n) && r.mesh.n_vertices() > n)
  {
    r.report.set(names::MinimumSamples, static_cast<double>(r.mesh.n_vertices()));
  }
  return r;
}

} // namespace

RemeshResult remesh(const TriangleMesh& surface,
  const RemeshParams& params,
  const ProgressCallback& progress)
{
  const auto t0 = Clock::now();
  const bool kcvt = params.method == RemeshMethod::KappaCVT;
  const double b1 = kcvt ? kPrepareShare : params.method == RemeshMethod::LFSCVT ? 0.2 : 0.0;
  const double b2 = kcvt ? kPrepareShare + kPiecesShare : 1.0;
  const PreparedSurface prepared = prepare_remesh(surface, params, sub_progress(progress, 0.0, b1));
  AttemptLog log;
  RemeshResult r = aim_at_n(surface,
    prepared,
    params,
    log.run(
      surface, prepared, params, sub_progress(progress, b1, b2), sub_progress(progress, b2, 1.0)),
    log);
  // A result that is not homeomorphic and had what `less` takes away is remeshed with less,
  // and that is kept if it is right (reported as `dropped`).
  const auto retry = [&](const char* had, const char* dropped, auto&& less)
  {
    if (r.homeomorphic || !(r.report.value(had, 0.0) > 0))
    {
      return;
    }
    RemeshParams p = params;
    less(p);
    RemeshResult plain = aim_at_n(surface, prepared, p, log.run(surface, prepared, p), log);
    if (plain.homeomorphic)
    {
      r = std::move(plain);
      r.report.set(dropped, 1);
    }
  };
  // The knots cost the topology (DESIGN §23.10): the creases without them; then the creases
  // (DESIGN §23.5): without them.
  retry(names::FeatureKnots, names::KnotsDropped, [](RemeshParams& p) { p.feature_knots = false; });
  retry(names::DualFeatureVertices,
    names::FeaturesDropped,
    [](RemeshParams& p) { p.feature_angle_deg = 0; });
  if (kcvt)
  {
    log.write(r.report);
  }
  r.report.set(names::PipelineSeconds, seconds_since(t0));
  r.report.set(names::Method, static_cast<double>(static_cast<int>(params.method)));
  r.report.set(names::PaperMode, params.paper_mode ? 1 : 0);
  return r;
}

} // namespace kcvt
