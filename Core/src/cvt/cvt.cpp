#include "kcvt/cvt.h"

#include "kcvt/errors.h"
#include "kcvt/sampling.h"
#include "kcvt/topology.h"

#include <Eigen/Core>
#include <LBFGS.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <string>

namespace kcvt
{

namespace
{

double seconds_since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void record(CVTHistory* h, double f, double g, int stage)
{
  if (h)
  {
    h->energy.push_back(f);
    h->gradient_norm.push_back(g);
    h->stage.push_back(stage);
  }
}

// The CVT energy as a function of z = D x, D = diag(sqrt(2 m_i^0)) fixed per run
// (DESIGN §6): the Hessian of F is close to diag(2 m_i), so in z it is close to the
// identity, which makes the first step 1/|g| and the BFGS initial scaling sensible under
// density contrast. Keeps the best (f, z) seen: a failed line search leaves z at its last
// trial point.
class Objective
{
public:
  Objective(RestrictedVoronoiDiagram& rvd,
    const Eigen::VectorXd& scale,
    int threads,
    CVTHistory* history)
    : rvd_(rvd)
    , history_(history)
    , scale_(scale)
    , threads_(threads)
    , seeds_(static_cast<std::size_t>(scale.size() / 3))
  {
  }

  double operator()(const Eigen::VectorXd& z, Eigen::VectorXd& g)
  {
    for (std::size_t i = 0; i < seeds_.size(); ++i)
    {
      for (int d = 0; d < 3; ++d)
      {
        seeds_[i][d] = z[3 * i + d] / scale_[3 * i + d];
      }
    }
    rvd_.set_seeds(seeds_, threads_);
    rvd_.integrate(I_, true, threads_);
    if (history_)
    {
      ++history_->n_evaluations;
    }
    g.resize(z.size());
    for (std::size_t i = 0; i < seeds_.size(); ++i)
    {
      for (int d = 0; d < 3; ++d)
      {
        g[3 * i + d] = I_.gradient[i][d] / scale_[3 * i + d];
      }
    }
    last_gnorm_ = I_.gradient_norm();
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
  RVDIntegrals I;
  for (int it = 0; it < iterations; ++it)
  {
    report_progress(progress, double(it) / iterations, "cvt: Lloyd");
    rvd.set_seeds(seeds, threads);
    rvd.integrate(I, false, threads);
    record(history, I.energy, I.gradient_norm(), 0);
    if (history)
    {
      ++history->n_evaluations;
    }
    for (std::size_t i = 0; i < seeds.size(); ++i)
    {
      if (I.mass[i] > 0)
      {
        seeds[i] = I.moment[i] / I.mass[i];
      }
    }
  }
}

std::size_t lbfgs_iterations(RestrictedVoronoiDiagram& rvd,
  std::vector<Vec3>& seeds,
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
  const Eigen::Index N = static_cast<Eigen::Index>(3 * seeds.size());
  // Fixed diagonal scaling from the masses at the start.
  rvd.set_seeds(seeds, threads);
  const RVDIntegrals I0 = rvd.integrate(true, threads);
  const double mean_mass = I0.total_mass / static_cast<double>(seeds.size());
  Eigen::VectorXd scale(N), z(N), g(N), zp, gp, d(N);
  for (std::size_t i = 0; i < seeds.size(); ++i)
  {
    const double m = I0.mass[i] > 1e-6 * mean_mass ? I0.mass[i] : mean_mass;
    for (int c = 0; c < 3; ++c)
    {
      scale[3 * i + c] = std::sqrt(2.0 * m);
      z[3 * i + c] = seeds[i][c] * scale[3 * i + c];
    }
  }
  if (history)
  {
    ++history->n_evaluations;
  }
  Objective obj(rvd, scale, threads, history);

  LBFGSpp::LBFGSParam<double> p;
  p.m = memory;
  p.max_iterations = iterations;
  p.epsilon = 1e-10;
  p.epsilon_rel = 0;
  p.past = 0;
  p.delta = 0;
  p.linesearch =
    LBFGSpp::LBFGS_LINESEARCH_BACKTRACKING_WOLFE; // the default Armijo can break s'y > 0
  p.max_linesearch = 20;
  p.ftol = 1e-4;
  p.wolfe = 0.9;
  p.min_step = 1e-20;
  p.max_step = 1e20;
  p.check_param();

  // LBFGSSolver::minimize's loop, written out with the same LBFGS++ pieces (BFGSMat,
  // LineSearchBacktracking) so that every iteration can be recorded and aborted, and a
  // failed line search restarts from the best point with a fresh memory instead of ending.
  LBFGSpp::BFGSMat<double> bfgs;
  bfgs.reset(static_cast<int>(N), memory);
  // The first point was just evaluated (for the scaling): hand it to the objective.
  for (std::size_t i = 0; i < seeds.size(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      g[3 * i + c] = I0.gradient[i][c] / scale[3 * i + c];
    }
  }
  double fx = I0.energy;
  obj.set_start(z, fx, g, I0.gradient_norm());
  std::size_t failures = 0;
  bool fresh = true;
  for (int k = 0; k < iterations; ++k)
  {
    report_progress(progress, double(k) / iterations, "cvt: L-BFGS");
    if (g.norm() <= p.epsilon)
    {
      break;
    }
    // In z the Hessian is close to the identity, so the unit step along -g is the Lloyd
    // step; LBFGS++'s own first step 1/|g| would overshoot by orders of magnitude.
    double step = 1.0;
    if (fresh)
    {
      d = -g;
    }
    else
    {
      bfgs.apply_Hv(g, -1.0, d);
    }
    zp = z;
    gp = g;
    try
    {
      LBFGSpp::LineSearchBacktracking<double>::LineSearch(obj, fx, z, g, step, d, zp, p);
    }
    catch (const std::exception&)
    {
      // Line-search failure: z is the last trial point. Restore the best point seen.
      ++failures;
      z = obj.best_z();
      g = obj.best_g();
      fx = obj.best_f();
      record(history, fx, obj.best_gnorm(), 1);
      if (fresh)
      {
        break; // even steepest descent failed: converged to rounding
      }
      bfgs.reset(static_cast<int>(N), memory);
      fresh = true;
      continue;
    }
    record(history, fx, obj.last_gnorm(), 1);
    bfgs.add_correction(z - zp, g - gp);
    fresh = false;
  }
  const Eigen::VectorXd& zb = obj.best_z();
  for (std::size_t i = 0; i < seeds.size(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      seeds[i][c] = zb[3 * i + c] / scale[3 * i + c];
    }
  }
  return failures;
}

CVTResult run_cvt(const TriangleMesh& surface, const CVTParams& params)
{
  const auto t_start = std::chrono::steady_clock::now();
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
  // Validates the density too.
  RestrictedVoronoiDiagram rvd(surface, params.density);
  rvd.set_neighbor_count(params.n_neighbors);

  CVTResult R;
  auto t0 = std::chrono::steady_clock::now();
  std::vector<Vec3> seeds = params.initial_seeds.empty()
    ? sample_surface(surface, params.n_samples, params.density, params.random_seed)
    : params.initial_seeds;
  R.time_sampling = seconds_since(t0);

  auto optimize = [&]()
  {
    R.history = CVTHistory{};
    auto t = std::chrono::steady_clock::now();
    lloyd_iterations(
      rvd, seeds, params.lloyd_iterations, params.threads, &R.history, params.progress);
    R.time_lloyd += seconds_since(t);
    t = std::chrono::steady_clock::now();
    R.n_lbfgs_line_search_failures += lbfgs_iterations(rvd,
      seeds,
      params.lbfgs_iterations,
      params.lbfgs_memory,
      params.threads,
      &R.history,
      params.progress);
    R.time_lbfgs += seconds_since(t);
  };
  RDTResult rdt;
  auto triangulate = [&]()
  {
    report_progress(params.progress, 1.0, "cvt: restricted Delaunay triangulation");
    auto t = std::chrono::steady_clock::now();
    rvd.set_seeds(seeds, params.threads);
    if (params.lbfgs_iterations == 0)
    { // otherwise the last L-BFGS entry already is the final point
      const RVDIntegrals I = rvd.integrate(true, params.threads);
      record(&R.history, I.energy, I.gradient_norm(), 2);
      ++R.history.n_evaluations;
    }
    rdt = compute_rdt(rvd, RDTParams{ false, params.threads });
    R.time_rdt += seconds_since(t);
  };

  optimize();
  triangulate();
  if (params.repair_topology)
  {
    for (int round = 0; round < params.max_repair_rounds; ++round)
    {
      // Split multi-component and other non-disk cells first; when every cell is a disk
      // but some Voronoi edge still crosses the surface twice (duplicated triples),
      // separate those seeds.
      std::vector<Vec3> add = rdt.extra_component_centroids;
      add.insert(add.end(), rdt.non_disk_split_points.begin(), rdt.non_disk_split_points.end());
      if (add.empty())
      {
        add = rdt.duplicate_voronoi_vertices;
        add.insert(
          add.end(), rdt.nonmanifold_edge_points.begin(), rdt.nonmanifold_edge_points.end());
      }
      if (add.empty())
      {
        break;
      }
      seeds.insert(seeds.end(), add.begin(), add.end());
      R.n_seeds_added += add.size();
      ++R.n_repair_rounds;
      optimize();
      triangulate();
    }
  }

  R.seeds = seeds;
  R.mesh = std::move(rdt.mesh);
  if (params.project_to_surface)
  {
    const auto t = std::chrono::steady_clock::now();
    R.mesh.points = project_to_surface(surface, seeds, params.threads);
    R.time_rdt += seconds_since(t);
  }
  R.n_tbp_violations = rdt.n_violating_cells;
  R.n_multi_component_cells = rdt.n_multi_component_cells;
  R.n_empty_cells = rdt.n_empty_cells;
  R.n_duplicate_triangles = rdt.n_duplicate_triangles;
  R.n_nonmanifold_edges = rdt.n_nonmanifold_edges;
  R.cells = std::move(rdt.cells);
  R.time_total = seconds_since(t_start);
  return R;
}

} // namespace kcvt
