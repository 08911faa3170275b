#include "kcvt/cvt.h"

#include "cvt/border_cvt.h"
#include "kcvt/errors.h"
#include "kcvt/features.h"
#include "kcvt/sampling.h"
#include "kcvt/topology.h"
#include "util/timing.h"

#include <Eigen/Core>
#include <LBFGS.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace kcvt
{

namespace
{

void record(CVTHistory* h, double f, double g, int stage)
{
  if (h)
  {
    h->energy.push_back(f);
    h->gradient_norm.push_back(g);
    h->stage.push_back(stage);
  }
}

// The variables of the L-BFGS iterations: the three coordinates of a free seed, the arc
// length along its chain of a seed on the border (preserve_boundary, DESIGN §22), so that
// border seeds slide along the border in the same minimisation.
struct Layout
{
  Layout(std::size_t n_seeds,
    const detail::BorderChains* c = nullptr,
    std::vector<detail::ChainPosition> b = {})
    : chains(c)
    , border(std::move(b))
  {
    border.resize(n_seeds);
    for (std::size_t i = 0; i < n_seeds; ++i)
    {
      first.push_back(size);
      size += on_border(i) ? 1 : 3;
    }
  }
  bool on_border(std::size_t i) const { return chains && border[i].valid(); }
  detail::ChainPosition position(std::size_t i, double s) const
  {
    return chains->moved({ border[i].chain, 0.0 }, s);
  }
  //! The seeds at z (scaled by D).
  void seeds_at(const Eigen::VectorXd& z, const Eigen::VectorXd& D, std::vector<Vec3>& x) const
  {
    for (std::size_t i = 0; i < x.size(); ++i)
    {
      const Eigen::Index o = first[i];
      if (on_border(i))
      {
        x[i] = chains->point(position(i, z[o] / D[o]));
        continue;
      }
      for (int d = 0; d < 3; ++d)
      {
        x[i][d] = z[o + d] / D[o + d];
      }
    }
  }
  //! dF/dz from the cells' gradients at z: along the chain for a border seed.
  void gradient(const RVDIntegrals& I,
    const Eigen::VectorXd& z,
    const Eigen::VectorXd& D,
    Eigen::VectorXd& g) const
  {
    g.resize(size);
    for (std::size_t i = 0; i < first.size(); ++i)
    {
      const Eigen::Index o = first[i];
      if (on_border(i))
      {
        g[o] = dot(I.gradient[i], chains->tangent(position(i, z[o] / D[o]))) / D[o];
        continue;
      }
      for (int d = 0; d < 3; ++d)
      {
        g[o + d] = I.gradient[i][d] / D[o + d];
      }
    }
  }

  //! |dF/dx| over the variables: along the chain for a border seed (what vanishes at a
  //! constrained minimum).
  double gradient_norm(const RVDIntegrals& I,
    const Eigen::VectorXd& z,
    const Eigen::VectorXd& D) const
  {
    if (!chains)
    {
      return I.gradient_norm();
    }
    double sum = 0;
    for (std::size_t i = 0; i < first.size(); ++i)
    {
      const Eigen::Index o = first[i];
      const double t = on_border(i) ? dot(I.gradient[i], chains->tangent(position(i, z[o] / D[o])))
                                    : norm(I.gradient[i]);
      sum += t * t;
    }
    return std::sqrt(sum);
  }

  const detail::BorderChains* chains;
  std::vector<detail::ChainPosition> border; // per seed (invalid: free)
  std::vector<Eigen::Index> first;           // per seed: its first variable
  Eigen::Index size = 0;
};

// The CVT energy as a function of z = D x, D = diag(sqrt(2 m_i^0)) fixed per run
// (DESIGN §6): the Hessian of F is close to diag(2 m_i), so in z it is close to the
// identity, which makes the unit first step (the Lloyd step) and the BFGS initial scaling
// sensible under density contrast. Keeps the best (f, z) seen: a failed line search leaves
// z at its last trial point.
class Objective
{
public:
  Objective(RestrictedVoronoiDiagram& rvd,
    const Layout& layout,
    const Eigen::VectorXd& scale,
    int threads,
    CVTHistory* history)
    : rvd_(rvd)
    , layout_(layout)
    , history_(history)
    , scale_(scale)
    , threads_(threads)
    , seeds_(layout.first.size())
  {
  }

  double operator()(const Eigen::VectorXd& z, Eigen::VectorXd& g)
  {
    layout_.seeds_at(z, scale_, seeds_);
    rvd_.set_seeds(seeds_, threads_);
    rvd_.integrate(I_, true, threads_);
    if (history_)
    {
      ++history_->n_evaluations;
    }
    layout_.gradient(I_, z, scale_, g);
    last_gnorm_ = layout_.gradient_norm(I_, z, scale_);
    const double f = I_.energy;
    if (std::isfinite(f) && f < best_f_)
    {
      best_f_ = f;
      best_z_ = z;
      best_g_ = g;
      best_gnorm_ = last_gnorm_;
    }
    return f;
  }

  void set_start(const Eigen::VectorXd& z, double f, const Eigen::VectorXd& g, double gnorm)
  {
    best_f_ = f;
    best_z_ = z;
    best_g_ = g;
    best_gnorm_ = last_gnorm_ = gnorm;
  }
  double best_f() const { return best_f_; }
  const Eigen::VectorXd& best_z() const { return best_z_; }
  const Eigen::VectorXd& best_g() const { return best_g_; }
  double best_gnorm() const { return best_gnorm_; }
  double last_gnorm() const { return last_gnorm_; }

private:
  RestrictedVoronoiDiagram& rvd_;
  const Layout& layout_;
  CVTHistory* history_;
  const Eigen::VectorXd& scale_;
  int threads_;
  std::vector<Vec3> seeds_;
  RVDIntegrals I_;
  double best_f_ = std::numeric_limits<double>::infinity();
  Eigen::VectorXd best_z_, best_g_;
  double best_gnorm_ = 0, last_gnorm_ = 0;
};

} // namespace

void lloyd_iterations(RestrictedVoronoiDiagram& rvd,
  std::vector<Vec3>& seeds,
  int iterations,
  int threads,
  CVTHistory* history,
  const ProgressCallback& progress)
{
  std::vector<detail::ChainPosition> free;
  detail::constrained_lloyd(
    rvd, nullptr, seeds, free, iterations, false, threads, history, progress);
}

namespace
{

// Masses below this fraction of the mean (cells that nearly miss the surface) take the mean
// in the L-BFGS scaling, which would otherwise blow their coordinates up.
constexpr double kMinScaleMassFraction = 1e-6;

// The LBFGS++ settings of lbfgs_iterations(): stop on |g| <= 1e-10 in the scaled
// coordinates (no relative or progress-based test), backtracking line search with the
// Wolfe curvature condition (the default Armijo one can break s'y > 0), at most 20 trials,
// Armijo constant 1e-4, curvature constant 0.9, steps within [1e-20, 1e20].
LBFGSpp::LBFGSParam<double> lbfgs_settings(int iterations, int memory)
{
  LBFGSpp::LBFGSParam<double> p;
  p.m = memory;
  p.max_iterations = iterations;
  p.epsilon = 1e-10;
  p.epsilon_rel = 0;
  p.past = 0;
  p.delta = 0;
  p.linesearch = LBFGSpp::LBFGS_LINESEARCH_BACKTRACKING_WOLFE;
  p.max_linesearch = 20;
  p.ftol = 1e-4;
  p.wolfe = 0.9;
  p.min_step = 1e-20;
  p.max_step = 1e20;
  p.check_param();
  return p;
}

// The state of an L-BFGS run in the scaled coordinates z = D x of Objective.
struct LBFGSState
{
  Eigen::VectorXd scale; // D (per coordinate), fixed for the run
  Eigen::VectorXd z, g;  // current point and gradient (in z)
  Eigen::VectorXd zp, gp, d;
  double fx = 0;
  LBFGSpp::BFGSMat<double> bfgs;
  bool fresh = true; // the memory is empty: the next direction is -g
  std::size_t failures = 0;
};

// Evaluates the start point (its masses give the fixed scaling) and fills scale, z and g.
RVDIntegrals scaled_start(RestrictedVoronoiDiagram& rvd,
  const std::vector<Vec3>& seeds,
  const Layout& layout,
  int threads,
  LBFGSState& s)
{
  rvd.set_seeds(seeds, threads);
  RVDIntegrals I0 = rvd.integrate(true, threads);
  const double mean_mass = I0.total_mass / static_cast<double>(seeds.size());
  s.scale.resize(layout.size);
  s.z.resize(layout.size);
  s.d.resize(layout.size);
  for (std::size_t i = 0; i < seeds.size(); ++i)
  {
    const double m = I0.mass[i] > kMinScaleMassFraction * mean_mass ? I0.mass[i] : mean_mass;
    const Eigen::Index o = layout.first[i];
    if (layout.on_border(i))
    {
      s.scale[o] = std::sqrt(2.0 * m);
      s.z[o] = layout.border[i].s * s.scale[o];
      continue;
    }
    for (int c = 0; c < 3; ++c)
    {
      s.scale[o + c] = std::sqrt(2.0 * m);
      s.z[o + c] = seeds[i][c] * s.scale[o + c];
    }
  }
  layout.gradient(I0, s.z, s.scale, s.g);
  s.fx = I0.energy;
  return I0;
}

// One iteration of LBFGSSolver::minimize's loop, written out with the same LBFGS++ pieces
// (BFGSMat, LineSearchBacktracking) so that every iteration can be recorded and aborted,
// and a failed line search restarts from the best point with a fresh memory instead of
// ending the run. Returns false when the run is over.
bool lbfgs_step(LBFGSState& s,
  Objective& obj,
  const LBFGSpp::LBFGSParam<double>& p,
  int memory,
  CVTHistory* history)
{
  if (s.g.norm() <= p.epsilon)
  {
    return false;
  }
  // In z the Hessian is close to the identity, so the unit step along -g is the Lloyd
  // step; LBFGS++'s own first step 1/|g| would overshoot by orders of magnitude.
  double step = 1.0;
  if (s.fresh)
  {
    s.d = -s.g;
  }
  else
  {
    s.bfgs.apply_Hv(s.g, -1.0, s.d);
  }
  s.zp = s.z;
  s.gp = s.g;
  try
  {
    LBFGSpp::LineSearchBacktracking<double>::LineSearch(obj, s.fx, s.z, s.g, step, s.d, s.zp, p);
  }
  catch (const std::exception&)
  {
    // Line-search failure: z is the last trial point. Restore the best point seen.
    ++s.failures;
    s.z = obj.best_z();
    s.g = obj.best_g();
    s.fx = obj.best_f();
    record(history, s.fx, obj.best_gnorm(), 1);
    if (s.fresh)
    {
      return false; // even steepest descent failed: converged to rounding
    }
    s.bfgs.reset(static_cast<int>(s.z.size()), memory);
    s.fresh = true;
    return true;
  }
  record(history, s.fx, obj.last_gnorm(), 1);
  s.bfgs.add_correction(s.z - s.zp, s.g - s.gp);
  s.fresh = false;
  return true;
}

} // namespace

namespace
{

// lbfgs_iterations() over the variables of \p layout; on return \p seeds (and the border
// positions in \p layout) are the best point evaluated.
std::size_t lbfgs_run(RestrictedVoronoiDiagram& rvd,
  std::vector<Vec3>& seeds,
  Layout& layout,
  int iterations,
  int memory,
  int threads,
  CVTHistory* history,
  const ProgressCallback& progress)
{
  if (iterations <= 0 || seeds.empty())
  {
    return 0;
  }
  LBFGSState s;
  const RVDIntegrals I0 = scaled_start(rvd, seeds, layout, threads, s);
  if (history)
  {
    ++history->n_evaluations;
  }
  Objective obj(rvd, layout, s.scale, threads, history);
  const LBFGSpp::LBFGSParam<double> p = lbfgs_settings(iterations, memory);
  s.bfgs.reset(static_cast<int>(s.z.size()), memory);
  // The first point was just evaluated (for the scaling): hand it to the objective.
  obj.set_start(s.z, s.fx, s.g, layout.gradient_norm(I0, s.z, s.scale));
  for (int k = 0; k < iterations; ++k)
  {
    report_progress(progress, double(k) / iterations, "cvt: L-BFGS");
    if (!lbfgs_step(s, obj, p, memory, history))
    {
      break;
    }
  }
  const Eigen::VectorXd& zb = obj.best_z();
  layout.seeds_at(zb, s.scale, seeds);
  for (std::size_t i = 0; i < seeds.size(); ++i)
  {
    if (layout.on_border(i))
    {
      const Eigen::Index o = layout.first[i];
      layout.border[i] = layout.position(i, zb[o] / s.scale[o]);
    }
  }
  return s.failures;
}

} // namespace

std::size_t lbfgs_iterations(RestrictedVoronoiDiagram& rvd,
  std::vector<Vec3>& seeds,
  int iterations,
  int memory,
  int threads,
  CVTHistory* history,
  const ProgressCallback& progress)
{
  Layout layout(seeds.size());
  return lbfgs_run(rvd, seeds, layout, iterations, memory, threads, history, progress);
}

namespace
{

void validate(const TriangleMesh& surface, const CVTParams& params)
{
  require_valid_input(surface, "restricted CVT");
  if (params.initial_seeds.empty() && params.n_samples < 4)
  {
    throw InvalidInput(
      "restricted CVT: n_samples must be >= 4 (got " + std::to_string(params.n_samples) + ")");
  }
  if (!params.initial_seeds.empty() && params.initial_seeds.size() < 4)
  {
    throw InvalidInput("restricted CVT: at least 4 initial seeds are needed");
  }
  for (const Vec3& s : params.initial_seeds)
  {
    if (!is_finite(s))
    {
      throw InvalidInput("restricted CVT: an initial seed is not finite");
    }
  }
  if (params.lloyd_iterations < 0 || params.lbfgs_iterations < 0 || params.max_repair_rounds < 0)
  {
    throw InvalidInput("restricted CVT: iteration counts and max_repair_rounds must be >= 0");
  }
  if (params.lbfgs_memory < 1)
  {
    throw InvalidInput("restricted CVT: lbfgs_memory must be >= 1");
  }
  if (params.n_neighbors < 1)
  {
    throw InvalidInput("restricted CVT: n_neighbors must be >= 1");
  }
  require_feature_indices(surface, params.feature_edges, params.corner_vertices, "restricted CVT");
}

// What the phases of run_cvt() share.
struct CVTRun
{
  RestrictedVoronoiDiagram& rvd;
  const CVTParams& params;
  std::vector<Vec3> seeds;
  CVTResult result;
  RDTResult rdt; // of the current seeds, after triangulate()
  // preserve_boundary on a mesh with a border: its chains, and per seed its place on them
  const detail::BorderChains* chains = nullptr;
  std::vector<detail::ChainPosition> on_border;
  bool border_chosen = false;
};

// Snapped free seeds (cells that still meet the border) get this many Lloyd iterations.
constexpr int kSnapLloydIterations = 2;
constexpr int kSnapRounds = 2;

// preserve_boundary (DESIGN §22): the first time, Lloyd as usual, then the seeds of the
// border cells go onto the border (the 1D CVT's count per chain); then Lloyd with them
// sliding along it, and the free seeds whose cells still meet it put there too.
void border_lloyd(CVTRun& run)
{
  const CVTParams& params = run.params;
  CVTHistory* h = &run.result.history;
  if (!run.border_chosen)
  {
    lloyd_iterations(
      run.rvd, run.seeds, params.lloyd_iterations, params.threads, h, params.progress);
    run.on_border = detail::locate_seeds(*run.chains, run.seeds);
    run.rvd.set_seeds(run.seeds, params.threads);
    detail::select_border_seeds(run.rvd, *run.chains, run.seeds, run.on_border, params.threads);
    run.border_chosen = true;
  }
  else
  { // seeds the repair added: those on the border stay on it
    const std::vector<Vec3> added(
      run.seeds.begin() + static_cast<std::ptrdiff_t>(run.on_border.size()), run.seeds.end());
    const std::vector<detail::ChainPosition> at = detail::locate_seeds(*run.chains, added);
    run.on_border.insert(run.on_border.end(), at.begin(), at.end());
  }
  detail::constrained_lloyd(run.rvd,
    run.chains,
    run.seeds,
    run.on_border,
    params.lloyd_iterations,
    false,
    params.threads,
    h,
    params.progress);
  for (int round = 0; round < kSnapRounds; ++round)
  {
    run.rvd.set_seeds(run.seeds, params.threads);
    if (detail::snap_border_cells(run.rvd, *run.chains, run.seeds, run.on_border, params.threads) ==
      0)
    {
      break;
    }
    detail::constrained_lloyd(run.rvd,
      run.chains,
      run.seeds,
      run.on_border,
      kSnapLloydIterations,
      false,
      params.threads,
      h,
      params.progress);
  }
}

// Lloyd then L-BFGS from the current seeds; the history restarts.
void optimize(CVTRun& run)
{
  const CVTParams& params = run.params;
  CVTResult& R = run.result;
  R.history = CVTHistory{};
  auto t = detail::Clock::now();
  if (run.chains)
  {
    border_lloyd(run);
  }
  else
  {
    lloyd_iterations(
      run.rvd, run.seeds, params.lloyd_iterations, params.threads, &R.history, params.progress);
  }
  R.time_lloyd += detail::seconds_since(t);
  t = detail::Clock::now();
  // With preserve_boundary the border seeds slide along the border in the same
  // minimisation; a free seed whose cell reaches the border then goes onto it, and the
  // L-BFGS iterations run once more (a third as many).
  for (int pass = 0; pass < (run.chains ? 2 : 1); ++pass)
  {
    if (pass > 0)
    {
      run.rvd.set_seeds(run.seeds, params.threads);
      if (detail::snap_border_cells(
            run.rvd, *run.chains, run.seeds, run.on_border, params.threads) == 0)
      {
        break;
      }
    }
    Layout layout(run.seeds.size(), run.chains, run.on_border);
    R.n_lbfgs_line_search_failures += lbfgs_run(run.rvd,
      run.seeds,
      layout,
      pass == 0 ? params.lbfgs_iterations : (params.lbfgs_iterations + 2) / 3,
      params.lbfgs_memory,
      params.threads,
      &R.history,
      params.progress);
    if (run.chains)
    {
      run.on_border = std::move(layout.border);
    }
  }
  R.time_lbfgs += detail::seconds_since(t);
}

// The RDT and the cell diagnostics of the current seeds.
void triangulate(CVTRun& run)
{
  const CVTParams& params = run.params;
  CVTResult& R = run.result;
  report_progress(params.progress, 1.0, "cvt: restricted Delaunay triangulation");
  const auto t = detail::Clock::now();
  run.rvd.set_seeds(run.seeds, params.threads);
  if (params.lbfgs_iterations == 0)
  { // otherwise the last L-BFGS entry already is the final point
    const RVDIntegrals I = run.rvd.integrate(true, params.threads);
    record(&R.history, I.energy, I.gradient_norm(), 2);
    ++R.history.n_evaluations;
  }
  run.rdt = compute_rdt(run.rvd, RDTParams{ false, params.threads });
  R.time_rdt += detail::seconds_since(t);
}

// Where the repair inserts seeds: split multi-component and other non-disk cells first;
// when no cell needs a split but some Voronoi edge still crosses the surface twice
// (duplicated triples, crowded RDT edges), separate those seeds.
std::vector<Vec3> repair_points(const RDTResult& rdt)
{
  std::vector<Vec3> add = rdt.extra_component_centroids;
  add.insert(add.end(), rdt.non_disk_split_points.begin(), rdt.non_disk_split_points.end());
  if (add.empty())
  {
    add = rdt.duplicate_voronoi_vertices;
    add.insert(add.end(), rdt.nonmanifold_edge_points.begin(), rdt.nonmanifold_edge_points.end());
  }
  return add;
}

// CVTParams::repair_topology: insert seeds, re-optimize, re-triangulate, until nothing is
// left to repair or the rounds are used up.
void repair_topology(CVTRun& run)
{
  for (int round = 0; round < run.params.max_repair_rounds; ++round)
  {
    const std::vector<Vec3> add = repair_points(run.rdt);
    if (add.empty())
    {
      break;
    }
    run.seeds.insert(run.seeds.end(), add.begin(), add.end());
    run.result.n_seeds_added += add.size();
    ++run.result.n_repair_rounds;
    optimize(run);
    triangulate(run);
  }
}

// Moves the seeds, the RDT and its diagnostics into the result (projecting when asked).
void finish(CVTRun& run, const TriangleMesh& surface)
{
  CVTResult& R = run.result;
  RDTResult& rdt = run.rdt;
  R.seeds = run.seeds;
  R.mesh = std::move(rdt.mesh);
  if (run.params.project_to_surface)
  {
    const auto t = detail::Clock::now();
    R.mesh.points = project_to_surface(surface, run.seeds, run.params.threads);
    R.time_rdt += detail::seconds_since(t);
  }
  R.n_tbp_violations = rdt.n_violating_cells;
  R.n_multi_component_cells = rdt.n_multi_component_cells;
  R.n_empty_cells = rdt.n_empty_cells;
  R.n_duplicate_triangles = rdt.n_duplicate_triangles;
  R.n_nonmanifold_edges = rdt.n_nonmanifold_edges;
  R.cells = std::move(rdt.cells);
  R.n_border_seeds = static_cast<std::size_t>(std::count_if(run.on_border.begin(),
    run.on_border.end(),
    [](const detail::ChainPosition& p) { return p.valid(); }));
}

} // namespace

CVTResult run_cvt(const TriangleMesh& surface, const CVTParams& params)
{
  const auto t_start = detail::Clock::now();
  validate(surface, params);
  // Validates the density too.
  RestrictedVoronoiDiagram rvd(surface, params.density);
  rvd.set_neighbor_count(params.n_neighbors);

  CVTRun run{ rvd, params, {}, {}, {}, nullptr, {}, false };
  const bool features = !params.feature_edges.empty() || !params.corner_vertices.empty();
  detail::BorderChains chains = params.preserve_boundary || features
    ? detail::BorderChains(surface,
        detail::ChainInput{ params.free_border_edges,
          params.feature_edges,
          params.corner_vertices,
          params.preserve_boundary })
    : detail::BorderChains();
  chains.set_end_margin(detail::kChainEndMargin *
    std::sqrt(surface_area(surface) /
      static_cast<double>(
        params.initial_seeds.empty() ? params.n_samples : params.initial_seeds.size())));
  if (!chains.empty())
  {
    run.chains = &chains;
  }
  const auto t0 = detail::Clock::now();
  run.seeds = params.initial_seeds.empty()
    ? sample_surface(surface, params.n_samples, params.density, params.random_seed)
    : params.initial_seeds;
  run.result.time_sampling = detail::seconds_since(t0);

  optimize(run);
  triangulate(run);
  if (params.repair_topology)
  {
    repair_topology(run);
  }
  finish(run, surface);
  run.result.time_total = detail::seconds_since(t_start);
  return std::move(run.result);
}

} // namespace kcvt
