#include "kcvt/curvature.h"

#include "kcvt/errors.h"
#include "kcvt/parallel.h"
#include "kcvt/topology.h"
#include "util/timing.h"

#include <CGAL/Eigen_matrix.h>
#include <CGAL/Eigen_vector.h>
#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Simple_cartesian.h>
#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace kcvt
{

namespace
{

// CGAL's SvdTraits concept solved by column-pivoting Householder QR instead of CGAL's
// default Eigen_svd (JacobiSVD): the same least-squares solution for a full-rank jet
// system, about twice as fast per fit (the SVD was ~45% of the run time). Rank-deficient
// systems (degenerate neighbourhoods) get QR's basic solution instead of the minimum-norm
// one. The returned condition number is estimated from R's diagonal, |r_00| / |r_kk|.
struct QrSvdTraits
{
  using FT = double;
  using Vector = CGAL::Eigen_vector<FT>;
  using Matrix = CGAL::Eigen_matrix<FT>;
  static FT solve(const Matrix& M, Vector& B)
  {
    const Eigen::ColPivHouseholderQR<Matrix::EigenType> qr(M.eigen_object());
    B.eigen_object() = qr.solve(Vector::EigenType(B.eigen_object()));
    const auto& R = qr.matrixR();
    const Eigen::Index rank = qr.rank();
    if (rank == 0)
    {
      return std::numeric_limits<FT>::infinity();
    }
    return std::fabs(R(0, 0)) / std::fabs(R(rank - 1, rank - 1)) *
      (rank < M.eigen_object().cols() ? std::numeric_limits<FT>::infinity() : 1.0);
  }
};

using Kernel = CGAL::Simple_cartesian<double>;
using Fitter = CGAL::Monge_via_jet_fitting<Kernel, Kernel, QrSvdTraits>;

std::size_t jet_coefficients(int d)
{
  return static_cast<std::size_t>((d + 1) * (d + 2) / 2);
}

void check_params(const CurvatureParams& p)
{
  // A Monge form of degree 1 has no curvature coefficients: CGAL's principal_curvatures()
  // would read past them, so degree 1 is rejected for both.
  if (p.fitting_degree < 2 || p.fitting_degree > 4)
  {
    throw InvalidInput("estimate_curvature: fitting_degree must be in [2,4]");
  }
  if (p.monge_degree < 2 || p.monge_degree > p.fitting_degree)
  {
    throw InvalidInput("estimate_curvature: monge_degree must be in [2, fitting_degree]");
  }
  if (p.min_points < 1 || p.max_rings < 1 || p.max_rings_fallback < p.max_rings)
  {
    throw InvalidInput(
      "estimate_curvature: need min_points >= 1, max_rings >= 1, max_rings_fallback >= max_rings");
  }
}

// Per-chunk scratch: a visit stamp per vertex (so rings are collected without clearing).
struct RingCollector
{
  const VertexNeighbors& nbrs;
  std::vector<std::uint32_t> stamp;
  std::uint32_t current = 0;
  std::vector<std::uint32_t> ids;

  explicit RingCollector(const VertexNeighbors& n, std::size_t nv)
    : nbrs(n)
    , stamp(nv, 0)
  {
  }

  // Collects whole rings around v into ids (v first): rings are added while fewer than
  // min_points points and fewer than max_rings rings, or while fewer than need points
  // and fewer than max_rings_fallback rings; stops early when a ring adds nothing.
  void collect(std::uint32_t v,
    std::size_t min_points,
    int max_rings,
    std::size_t need,
    int max_rings_fallback)
  {
    ++current;
    ids.clear();
    ids.push_back(v);
    stamp[v] = current;
    std::size_t ring_begin = 0;
    for (int ring = 0;; ++ring)
    {
      const bool want_more = (ids.size() < min_points && ring < max_rings) ||
        (ids.size() < need && ring < max_rings_fallback);
      if (!want_more)
      {
        return;
      }
      const std::size_t ring_end = ids.size();
      for (std::size_t i = ring_begin; i < ring_end; ++i)
      {
        const std::uint32_t u = ids[i];
        for (std::uint32_t k = nbrs.offsets[u]; k < nbrs.offsets[u + 1]; ++k)
        {
          const std::uint32_t w = nbrs.neighbors[k];
          if (stamp[w] != current)
          {
            stamp[w] = current;
            ids.push_back(w);
          }
        }
      }
      if (ids.size() == ring_end)
      {
        return; // the component is exhausted
      }
      ring_begin = ring_end;
    }
  }
};

Vec3 to_vec(const Kernel::Vector_3& v)
{
  return { v.x(), v.y(), v.z() };
}

// Vertices per chunk of the parallel fit, and at most this many progress blocks.
constexpr std::size_t kVerticesPerChunk = 512;
constexpr std::size_t kMaxProgressBlocks = 10;

// Per vertex: 1 when a face uses it.
std::vector<std::uint8_t> referenced_vertices(const TriangleMesh& mesh)
{
  std::vector<std::uint8_t> referenced(mesh.n_vertices(), 0);
  for (const Triangle& t : mesh.triangles)
  {
    for (std::uint32_t v : t)
    {
      referenced[v] = 1;
    }
  }
  return referenced;
}

void check_enough_vertices(const std::vector<std::uint8_t>& referenced)
{
  const std::size_t n_referenced =
    static_cast<std::size_t>(std::count(referenced.begin(), referenced.end(), 1));
  if (n_referenced < jet_coefficients(2))
  {
    throw InvalidInput("estimate_curvature: the mesh has " + std::to_string(n_referenced) +
      " referenced vertices; jet fitting needs at least 6");
  }
}

// Every vertex unreferenced with zero curvature until fitted.
CurvatureResult unfitted_result(std::size_t nv)
{
  CurvatureResult res;
  res.kappa1.assign(nv, 0.0);
  res.kappa2.assign(nv, 0.0);
  res.kappa_max.assign(nv, 0.0);
  res.d1.assign(nv, Vec3{});
  res.d2.assign(nv, Vec3{});
  res.normal.assign(nv, Vec3{});
  res.status.assign(nv, FitStatus::Unreferenced);
  res.n_points.assign(nv, 0);
  return res;
}

// What the per-vertex fits read (shared by the threads) and the result they write (each
// vertex its own entries).
struct FitContext
{
  const TriangleMesh& mesh;
  const CurvatureParams& params;
  const std::vector<std::uint8_t>& referenced;
  const VertexNeighbors& nbrs;
  const std::vector<Vec3>& vnormal;
  std::size_t degree;     // fitting_degree
  std::size_t need;       // points a degree-d fit needs
  std::size_t min_points; // params.min_points
  CurvatureResult& res;
};

void mark_failed(const FitContext& c, std::uint32_t v)
{
  c.res.status[v] = FitStatus::Failed;
  c.res.normal[v] = c.vnormal[v];
}

// The jet fit of vertex v on the points of \p pts, stored with \p status.
void fit_jet(const FitContext& c,
  const std::vector<Kernel::Point_3>& pts,
  std::uint32_t v,
  std::size_t deg,
  std::size_t mdeg,
  FitStatus status)
{
  CurvatureResult& res = c.res;
  try
  {
    Fitter fitter;
    Fitter::Monge_form mf = fitter(pts.begin(), pts.end(), deg, mdeg);
    const Vec3& n = c.vnormal[v];
    if (squared_norm(n) > 0)
    {
      mf.comply_wrt_given_normal(Kernel::Vector_3(n.x, n.y, n.z));
    }
    // CGAL's Monge form is z = (k_max x^2 + k_min y^2)/2 along its normal, so a surface
    // bending away from the normal has negative CGAL curvatures. We negate to make a
    // sphere with outward normals positive; negation swaps max and min.
    const double k1 = -mf.principal_curvatures(1);
    const double k2 = -mf.principal_curvatures(0);
    const Vec3 normal = to_vec(mf.normal_direction());
    const Vec3 dir1 = to_vec(mf.minimal_principal_direction());
    if (!std::isfinite(k1) || !std::isfinite(k2) || !is_finite(normal) || !is_finite(dir1))
    {
      mark_failed(c, v);
      return;
    }
    res.kappa1[v] = k1;
    res.kappa2[v] = k2;
    res.kappa_max[v] = std::max(std::fabs(k1), std::fabs(k2));
    res.normal[v] = normalized(normal);
    res.d1[v] = normalized(dir1);
    res.d2[v] = normalized(cross(res.normal[v], res.d1[v]));
    res.status[v] = status;
  }
  catch (const CGAL::Failure_exception&)
  {
    mark_failed(c, v);
  }
}

// Vertex v: its rings, the degree they allow (d, or 2 when too few points), the fit.
void fit_vertex(const FitContext& c,
  RingCollector& rings,
  std::vector<Kernel::Point_3>& pts,
  std::uint32_t v)
{
  if (!c.referenced[v])
  {
    return;
  }
  const CurvatureParams& params = c.params;
  rings.collect(v, c.min_points, params.max_rings, c.need, params.max_rings_fallback);
  const std::size_t np = rings.ids.size();
  c.res.n_points[v] = static_cast<std::uint32_t>(np);
  std::size_t deg = c.degree, mdeg = static_cast<std::size_t>(params.monge_degree);
  FitStatus status = np >= c.min_points ? FitStatus::Ok : FitStatus::FewPoints;
  if (np < c.need)
  {
    if (np < jet_coefficients(2) || c.degree <= 2)
    {
      mark_failed(c, v);
      return;
    }
    deg = 2;
    mdeg = std::min<std::size_t>(mdeg, 2);
    status = FitStatus::LowerDegree;
  }
  pts.clear();
  for (std::uint32_t id : rings.ids)
  {
    const Vec3& p = c.mesh.points[id];
    pts.emplace_back(p.x, p.y, p.z);
  }
  fit_jet(c, pts, v, deg, mdeg, status);
}

// Blocks give the progress callback a few calls from the calling thread; the work
// inside a block is per-vertex independent, so blocks and chunks do not affect results.
void fit_all_vertices(const FitContext& c)
{
  const std::size_t nv = c.mesh.n_vertices();
  const std::size_t n_blocks =
    std::min<std::size_t>(kMaxProgressBlocks, std::max<std::size_t>(1, nv / kVerticesPerChunk));
  const std::size_t block = (nv + n_blocks - 1) / n_blocks;
  for (std::size_t b = 0; b < n_blocks; ++b)
  {
    const std::size_t begin = b * block, end = std::min(nv, begin + block);
    if (begin >= end)
    {
      break;
    }
    parallel_chunks(end - begin,
      kVerticesPerChunk,
      c.params.threads,
      [&](std::size_t, std::size_t cb, std::size_t ce)
      {
        RingCollector rings(c.nbrs, nv);
        std::vector<Kernel::Point_3> pts;
        for (std::size_t i = begin + cb; i < begin + ce; ++i)
        {
          fit_vertex(c, rings, pts, static_cast<std::uint32_t>(i));
        }
      });
    report_progress(c.params.progress, static_cast<double>(end) / nv, "curvature");
  }
}

void count_statuses(CurvatureResult& res)
{
  for (FitStatus s : res.status)
  {
    res.n_few_points += s == FitStatus::FewPoints ? 1 : 0;
    res.n_lower_degree += s == FitStatus::LowerDegree ? 1 : 0;
    res.n_failed += s == FitStatus::Failed ? 1 : 0;
    res.n_unreferenced += s == FitStatus::Unreferenced ? 1 : 0;
  }
}

} // namespace

CurvatureResult estimate_curvature(const TriangleMesh& mesh, const CurvatureParams& params)
{
  const auto t0 = detail::Clock::now();
  require_valid_input(mesh, "estimate_curvature");
  check_params(params);
  const std::vector<std::uint8_t> referenced = referenced_vertices(mesh);
  check_enough_vertices(referenced);
  report_progress(params.progress, 0.0, "curvature");

  const VertexNeighbors nbrs = compute_vertex_neighbors(mesh);
  const std::vector<Vec3> vnormal = vertex_normals(mesh);
  CurvatureResult res = unfitted_result(mesh.n_vertices());
  const FitContext context{ mesh,
    params,
    referenced,
    nbrs,
    vnormal,
    static_cast<std::size_t>(params.fitting_degree),
    jet_coefficients(params.fitting_degree),
    static_cast<std::size_t>(params.min_points),
    res };
  fit_all_vertices(context);
  count_statuses(res);
  res.seconds = detail::seconds_since(t0);
  return res;
}

} // namespace kcvt
