#include "kcvt/report.h"

#include "kcvt/curvature.h"
#include "kcvt/cvt.h"
#include "kcvt/dual_assembly.h"
#include "kcvt/lfs.h"
#include "kcvt/names.h"
#include "kcvt/piecewise_cvt.h"
#include "kcvt/segmentation.h"
#include "kcvt/stitching.h"
#include "kcvt/surface_fit.h"

#include <algorithm>

namespace kcvt
{

void Report::set(const std::string& name, double value)
{
  for (auto& [n, v] : values)
  {
    if (n == name)
    {
      v = value;
      return;
    }
  }
  values.emplace_back(name, value);
}

void Report::set_array(const std::string& name, std::vector<double> value)
{
  for (auto& [n, v] : arrays)
  {
    if (n == name)
    {
      v = std::move(value);
      return;
    }
  }
  arrays.emplace_back(name, std::move(value));
}

double Report::value(const std::string& name, double fallback) const
{
  for (const auto& [n, v] : values)
  {
    if (n == name)
    {
      return v;
    }
  }
  return fallback;
}

bool Report::has(const std::string& name) const
{
  return std::any_of(
    values.begin(), values.end(), [&](const auto& nv) { return nv.first == name; });
}

void Report::merge(const Report& other)
{
  for (const auto& [n, v] : other.values)
  {
    set(n, v);
  }
  for (const auto& [n, v] : other.arrays)
  {
    set_array(n, v);
  }
  messages.insert(messages.end(), other.messages.begin(), other.messages.end());
}

namespace
{
double d(std::size_t n)
{
  return static_cast<double>(n);
}
} // namespace

void add_to_report(Report& r, const LFSResult& lfs)
{
  r.set(names::LFSMin, lfs.min);
  r.set(names::LFSMedian, lfs.median);
  r.set(names::LFSMax, lfs.max);
  r.set(names::LFSPoles, d(lfs.poles.size()));
  r.set(names::LFSSurfaceSamples, d(lfs.n_surface_samples));
  r.set(names::LFSSeconds, lfs.seconds);
}

void add_to_report(Report& r, const CurvatureResult& c)
{
  r.set(names::CurvatureFailedFits, d(c.n_failed));
  r.set(names::CurvatureLowerDegreeFits, d(c.n_lower_degree));
  r.set(names::CurvatureSeconds, c.seconds);
}

void add_to_report(Report& r, const SegmentationResult& s)
{
  r.set(names::NumberOfSegments, d(s.n_segments));
  r.set(names::IncompatiblePairs, d(s.n_incompatible_pairs));
  r.set(names::SegmentationSources, d(s.n_sources));
  r.set(names::FlaggedSegments, d(s.flagged.size()));
  r.set(names::NumberOfJunctions, d(s.boundaries.junctions.size()));
  r.set(names::NumberOfArcs, d(s.boundaries.arcs.size()));
  r.set(names::CandidatesSeconds, s.timings.candidates);
  r.set(names::IncompatibilitySeconds, s.timings.raster_bfs);
  r.set(names::MergingSeconds, s.timings.merging);
  r.set(names::JunctionsSeconds, s.timings.junctions);
  r.set(names::SegmentationSeconds, s.timings.total);
}

const std::vector<std::string>& summed_piece_counters()
{
  static const std::vector<std::string> counters = { names::NumberOfSeeds,
    names::TBPViolations,
    names::DuplicateTriangles,
    names::SeedsAdded,
    names::BorderSeeds,
    names::ShortLoops,
    names::NarrowBandPoints,
    names::LoopSeeds,
    names::RetriedPieces,
    names::RetrySeeds,
    names::PieceTopologyMismatches };
  return counters;
}

void add_to_report(Report& r, const PiecewiseCVTResult& c)
{
  std::vector<double> per_piece(c.pieces.empty() ? 0 : c.pieces.back().label + 1, 0.0);
  double t_sampling = 0, t_lloyd = 0, t_lbfgs = 0, t_rdt = 0, border_seeds = 0;
  for (const PieceResult& p : c.pieces)
  {
    per_piece[static_cast<std::size_t>(p.label)] = d(p.cvt.seeds.size());
    t_sampling += p.cvt.time_sampling;
    t_lloyd += p.cvt.time_lloyd;
    t_lbfgs += p.cvt.time_lbfgs;
    t_rdt += p.cvt.time_rdt;
    border_seeds += d(p.cvt.n_border_seeds);
  }
  r.set(names::BorderSeeds, border_seeds);
  r.set_array(names::SegmentSeeds, std::move(per_piece));
  r.set(names::NumberOfSeeds, d(c.n_seeds));
  r.set(names::TBPViolations, d(c.n_tbp_violations));
  r.set(names::DuplicateTriangles, d(c.n_duplicate_triangles));
  r.set(names::SeedsAdded, d(c.n_seeds_added));
  r.set(names::ShortLoops, d(c.n_short_loops));
  r.set(names::NarrowBandPoints, d(c.n_narrow_points));
  r.set(names::LoopSeeds, d(c.n_loop_seeds));
  r.set(names::RetriedPieces, d(c.n_retried_pieces));
  r.set(names::RetrySeeds, d(c.n_retry_seeds));
  r.set(names::PieceTopologyMismatches, d(c.n_topology_mismatches));
  // Summed over the pieces (which may run concurrently): CPU-like seconds of each step.
  r.set(names::SamplingSeconds, t_sampling);
  r.set(names::LloydSeconds, t_lloyd);
  r.set(names::LBFGSSeconds, t_lbfgs);
  r.set(names::RDTSeconds, t_rdt);
  r.set(names::CVTSeconds, c.seconds);
}

void add_to_report(Report& r, const CVTResult& c)
{
  r.set_array(names::CVTEnergy, c.history.energy);
  r.set_array(names::CVTGradientNorm, c.history.gradient_norm);
  r.set(names::NumberOfSeeds, d(c.seeds.size()));
  r.set(names::TBPViolations, d(c.n_tbp_violations));
  r.set(names::DuplicateTriangles, d(c.n_duplicate_triangles));
  r.set(names::SeedsAdded, d(c.n_seeds_added));
  r.set(names::BorderSeeds, d(c.n_border_seeds));
  r.set(names::SamplingSeconds, c.time_sampling);
  r.set(names::LloydSeconds, c.time_lloyd);
  r.set(names::LBFGSSeconds, c.time_lbfgs);
  r.set(names::RDTSeconds, c.time_rdt);
  r.set(names::CVTSeconds, c.time_total);
}

void add_to_report(Report& r, const StitchResult& s)
{
  const StitchValidation& v = s.validation;
  r.set(names::Homeomorphic, v.homeomorphic ? 1 : 0);
  r.set(names::EulerCharacteristic, static_cast<double>(v.euler_characteristic));
  r.set(names::ReferenceEulerCharacteristic, static_cast<double>(v.surface_euler_characteristic));
  r.set(names::NonManifoldEdges, d(v.topology.n_nonmanifold_edges));
  r.set(names::NonManifoldVertices, d(v.topology.n_nonmanifold_vertices));
  r.set(names::BoundaryEdges, d(v.topology.n_boundary_edges));
  r.set(names::Orientable, v.topology.orientable ? 1 : 0);
  r.set(names::ConsistentlyOriented, v.topology.consistently_oriented ? 1 : 0);
  r.set(names::Connectors, d(s.n_connectors));
  r.set(names::Strips, d(s.n_strips));
  r.set(names::CyclicStrips, d(s.n_cyclic_strips));
  r.set(names::FallbackHoles, d(s.n_fallback_holes));
  r.set(names::OpenHoles, d(s.n_open_holes));
  r.set(names::BowtiesSplit, d(s.n_bowties_split));
  r.set(names::EmptyPieces, d(s.n_empty_pieces));
  r.set(names::StitchQ_min, s.stitch_q_min);
  r.set(names::StitchTheta_min, s.stitch_theta_min_deg);
  r.set(names::StitchQ_minBeforeRelax, s.stitch_q_min_before_relax);
  r.set(names::StitchTheta_minBeforeRelax, s.stitch_theta_min_before_relax_deg);
  r.set(names::StitchSeconds, s.seconds);
  r.set(names::StitchFlips, d(s.n_flips));
  r.set(names::StitchCollapses, d(s.n_collapses));
  add_to_report(r, s.fit, s.seconds_fit);
  r.messages.insert(r.messages.end(), v.messages.begin(), v.messages.end());
}

void add_to_report(Report& r, const DualAssemblyResult& a)
{
  r.set(names::DualCertified, a.certified ? 1 : 0);
  r.set(names::DualRounds, a.n_rounds);
  r.set(names::DualInsertedSeeds, d(a.n_inserted_seeds));
  r.set(names::DualSplitPieces, d(a.n_split_pieces));
  r.set(names::DualSplits, d(a.n_splits));
  r.set(names::DualQualitySplits, d(a.n_quality_splits));
  r.set(names::DualBorderNotches, d(a.n_border_notches));
  r.set(names::DualNonDiskCells, d(a.n_nondisk_cells));
  r.set(names::DualBorderArcs, d(a.n_border_arcs));
  r.set(names::DualNonManifoldEdges, d(a.n_nonmanifold_edges));
  r.set(names::DualNonManifoldVertices, d(a.n_nonmanifold_vertices));
  r.set(names::DualOpenCells, d(a.n_open_cells));
  r.set(names::DualDegenerateJunctions, d(a.n_degenerate_polygons));
  r.set(names::DualBorderVerticesMoved, d(a.n_border_vertices_moved));
  r.set(names::DualFeatureVertices, d(a.n_feature_vertices));
  r.set(names::DualLineEdgeFlips, d(a.n_line_edge_flips));
  r.set(names::DualFlips, d(a.n_flips));
  r.set(names::DualCollapses, d(a.n_collapses));
  r.set(names::DualSeconds, a.seconds);
  r.set(names::DualRefinementSeconds, a.seconds_refinement);
  for (const std::string& m : a.messages)
  {
    r.messages.push_back("dual assembly: " + m);
  }
}

void add_to_report(Report& r, const SurfaceFitReport& fit, double seconds)
{
  r.set(names::FitSeconds, seconds);
  r.set(names::FitMaxDisplacement, fit.max_displacement);
  r.set(names::FitRevertedVertices, d(fit.n_reverted));
}

} // namespace kcvt
