#include "kcvt/surface_fit.h"

#include "kcvt/errors.h"
#include "kcvt/metrics.h"
#include "kcvt/parallel.h"
#include "kcvt/topology.h"
#include "mesh/triangle_distance_tree.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace kcvt
{
namespace
{

using detail::CgalPoint;
using detail::K;
using detail::to_cgal;

// vertex_normals() gives unit normals, or zero ones (isolated or cancelling faces): a
// squared norm above this tells them apart.
constexpr double kMinSquaredNormal = 0.5;
// A face whose corner normals sum to less than this (they cancel) gets no target.
constexpr double kMinDirectionNorm = 1e-12;
// The fit may lower the worst Q and the smallest angle of the remesh by this fraction, no
// more (a uniform offset of a curved remesh changes every triangle's shape a little; a
// squashed triangle next to a crease loses a quarter of its Q).
constexpr double kShapeSlack = 0.05;
// Weight of lambda_v^2 for a free vertex without a target: keeps it at rest and the
// normal equations positive definite.
constexpr double kRegularisation = 1e-6;

// Signed distance s with |s| <= reach from p along the unit direction d to the nearest
// crossing of the reference surface, or nothing. The query is the segment
// [p - reach d, p + reach d], so only the boxes near p are visited.
std::optional<double> offset_to_surface(const detail::Tree& tree,
  const Vec3& p,
  const Vec3& d,
  double reach)
{
  const K::Segment_3 query(to_cgal(p - d * reach), to_cgal(p + d * reach));
  std::vector<detail::Tree::Intersection_and_primitive_id<K::Segment_3>::Type> hits;
  tree.all_intersections(query, std::back_inserter(hits));
  std::optional<double> best;
  const auto consider = [&](const CgalPoint& q)
  {
    const double s = (q.x() - p.x) * d.x + (q.y() - p.y) * d.y + (q.z() - p.z) * d.z;
    if (std::abs(s) <= reach && (!best || std::abs(s) < std::abs(*best)))
    {
      best = s;
    }
  };
  for (const auto& hit : hits)
  {
    if (const CgalPoint* q = boost::get<CgalPoint>(&hit.first))
    {
      consider(*q);
    }
    else if (const K::Segment_3* seg = boost::get<K::Segment_3>(&hit.first))
    {
      // The query lies in the triangle's plane: p is (nearly) on the surface already.
      consider(detail::closest_on_segment(to_cgal(p), seg->source(), seg->target()));
    }
  }
  return best;
}

// Vertices on a border or non-manifold edge (FaceAdjacency marks both kNone).
std::vector<char> border_vertices(const TriangleMesh& m)
{
  const FaceAdjacency adj = compute_face_adjacency(m);
  std::vector<char> border(m.n_vertices(), 0);
  for (std::size_t f = 0; f < m.n_faces(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (adj.across(f, k) == kNone)
      {
        border[m.triangles[f][k]] = 1;
        border[m.triangles[f][(k + 1) % 3]] = 1;
      }
    }
  }
  return border;
}

// Mean length of the edges of the faces around every vertex (each face edge counted once
// per incident face, as the faces see them).
std::vector<double> local_edge_length(const TriangleMesh& m)
{
  std::vector<double> sum(m.n_vertices(), 0.0);
  std::vector<int> count(m.n_vertices(), 0);
  for (std::size_t f = 0; f < m.n_faces(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      const std::uint32_t a = m.triangles[f][k], b = m.triangles[f][(k + 1) % 3];
      const double l = norm(m.points[b] - m.points[a]);
      sum[a] += l;
      sum[b] += l;
      count[a] += 1;
      count[b] += 1;
    }
  }
  for (std::size_t v = 0; v < sum.size(); ++v)
  {
    sum[v] = count[v] > 0 ? sum[v] / count[v] : 0.0;
  }
  return sum;
}

struct Targets
{
  std::vector<std::optional<double>> vertex; // t_v along N_v
  std::vector<std::optional<double>> face;   // t_f along D_f
  std::vector<Vec3> face_direction;          // D_f
};

Targets find_targets(const TriangleMesh& m,
  const std::vector<Vec3>& normal,
  const std::vector<double>& reach,
  const detail::Tree& tree,
  int threads)
{
  Targets T;
  T.vertex.resize(m.n_vertices());
  T.face.resize(m.n_faces());
  T.face_direction.resize(m.n_faces());
  parallel_for(m.n_vertices(),
    threads,
    [&](std::size_t v)
    {
      if (reach[v] > 0 && dot(normal[v], normal[v]) > kMinSquaredNormal)
      {
        T.vertex[v] = offset_to_surface(tree, m.points[v], normal[v], reach[v]);
      }
    });
  parallel_for(m.n_faces(),
    threads,
    [&](std::size_t f)
    {
      const Triangle& t = m.triangles[f];
      const Vec3 d = normal[t[0]] + normal[t[1]] + normal[t[2]];
      const double len = norm(d);
      const double r = (reach[t[0]] + reach[t[1]] + reach[t[2]]) / 3.0;
      if (len > kMinDirectionNorm && r > 0)
      {
        T.face_direction[f] = d / len;
        const Vec3 c = (m.points[t[0]] + m.points[t[1]] + m.points[t[2]]) / 3.0;
        T.face[f] = offset_to_surface(tree, c, T.face_direction[f], r);
      }
    });
  return T;
}

// Solves the normal equations of the least-squares problem in the header for the free
// vertices (the fixed ones keep lambda = 0). Eigen's sparse Cholesky: the matrix is SPD
// (a unit or kRegularisation diagonal term per free vertex) with the sparsity of the
// one-ring.
std::vector<double> solve_offsets(const TriangleMesh& m,
  const std::vector<Vec3>& normal,
  const Targets& T,
  const std::vector<char>& fixed)
{
  const std::size_t n = m.n_vertices();
  std::vector<int> index(n, -1);
  int n_free = 0;
  for (std::size_t v = 0; v < n; ++v)
  {
    if (!fixed[v])
    {
      index[v] = n_free++;
    }
  }
  std::vector<double> lambda(n, 0.0);
  if (n_free == 0)
  {
    return lambda;
  }
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(n_free + 9 * m.n_faces());
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n_free);
  for (std::size_t v = 0; v < n; ++v)
  {
    if (index[v] < 0)
    {
      continue;
    }
    const bool target = T.vertex[v].has_value();
    entries.emplace_back(index[v], index[v], target ? 1.0 : kRegularisation);
    if (target)
    {
      rhs[index[v]] += *T.vertex[v];
    }
  }
  for (std::size_t f = 0; f < m.n_faces(); ++f)
  {
    if (!T.face[f])
    {
      continue;
    }
    const Triangle& t = m.triangles[f];
    for (int a = 0; a < 3; ++a)
    {
      const int ia = index[t[a]];
      if (ia < 0)
      {
        continue;
      }
      rhs[ia] += *T.face[f] * dot(normal[t[a]], T.face_direction[f]) / 3.0;
      for (int b = 0; b < 3; ++b)
      {
        const int ib = index[t[b]];
        if (ib >= 0)
        {
          entries.emplace_back(ia, ib, dot(normal[t[a]], normal[t[b]]) / 9.0);
        }
      }
    }
  }
  Eigen::SparseMatrix<double> A(n_free, n_free);
  A.setFromTriplets(entries.begin(), entries.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
  if (solver.info() != Eigen::Success)
  {
    return lambda; // cannot happen for an SPD matrix; leave the mesh as it is
  }
  const Eigen::VectorXd x = solver.solve(rhs);
  for (std::size_t v = 0; v < n; ++v)
  {
    if (index[v] >= 0 && std::isfinite(x[index[v]]))
    {
      lambda[v] = x[index[v]];
    }
  }
  return lambda;
}

// The worst Q and the smallest angle of the triangles of m.
std::pair<double, double> worst_shape(const TriangleMesh& m)
{
  std::pair<double, double> w{ std::numeric_limits<double>::infinity(),
    std::numeric_limits<double>::infinity() };
  for (const Triangle& t : m.triangles)
  {
    const Vec3 &a = m.points[t[0]], &b = m.points[t[1]], &c = m.points[t[2]];
    w.first = std::min(w.first, triangle_quality(a, b, c));
    w.second = std::min(w.second, triangle_min_angle_deg(a, b, c));
  }
  return w;
}

// Puts back every vertex of a face whose normal turned by more than 90 degrees, or whose Q
// or smallest angle fell below \p floor (the worst of the mesh before the move, less
// kShapeSlack), until no face is (at most a few rounds: reverted vertices only undo moves,
// and the mesh as it was has neither). So the fit lowers Q_min and theta_min by at most
// kShapeSlack.
std::size_t revert_bad_faces(TriangleMesh& m,
  const std::vector<Vec3>& before,
  const std::vector<Vec3>& old_normal,
  const std::pair<double, double>& floor)
{
  const auto bad = [&](std::size_t f)
  {
    if (!(dot(face_normal(m, f), old_normal[f]) > 0) && dot(old_normal[f], old_normal[f]) > 0)
    {
      return true;
    }
    const Triangle& t = m.triangles[f];
    const Vec3 &a = m.points[t[0]], &b = m.points[t[1]], &c = m.points[t[2]];
    return triangle_quality(a, b, c) < floor.first ||
      triangle_min_angle_deg(a, b, c) < floor.second;
  };
  std::vector<char> reverted(m.n_vertices(), 0);
  std::size_t n_reverted = 0;
  for (bool changed = true; changed;)
  {
    changed = false;
    for (std::size_t f = 0; f < m.n_faces(); ++f)
    {
      if (!bad(f))
      {
        continue;
      }
      for (int k = 0; k < 3; ++k)
      {
        const std::uint32_t v = m.triangles[f][k];
        if (!reverted[v] && !(m.points[v] == before[v]))
        {
          m.points[v] = before[v];
          reverted[v] = 1;
          ++n_reverted;
          changed = true;
        }
      }
    }
  }
  return n_reverted;
}

} // namespace

SurfaceFitReport fit_to_surface(TriangleMesh& remesh,
  const TriangleMesh& reference,
  const SurfaceFitParams& params)
{
  require_valid_input(remesh, "surface fit (remesh)");
  require_valid_input(reference, "surface fit (reference)");
  if (!(params.max_offset > 0) || params.iterations < 1)
  {
    throw InvalidInput("surface fit: max_offset must be > 0 and iterations >= 1");
  }
  const std::vector<detail::CgalTriangle> tris = detail::cgal_triangles(reference);
  const detail::Tree tree(tris.begin(), tris.end());

  if (!params.fixed_vertices.empty() && params.fixed_vertices.size() != remesh.n_vertices())
  {
    throw InvalidInput("surface fit: fixed_vertices has " +
      std::to_string(params.fixed_vertices.size()) + " flags for " +
      std::to_string(remesh.n_vertices()) + " vertices");
  }
  std::vector<char> fixed =
    params.fix_border ? border_vertices(remesh) : std::vector<char>(remesh.n_vertices(), 0);
  for (std::size_t v = 0; v < params.fixed_vertices.size(); ++v)
  {
    fixed[v] = static_cast<char>(fixed[v] || params.fixed_vertices[v]);
  }
  const std::vector<Vec3> start = remesh.points;
  std::vector<Vec3> old_normal(remesh.n_faces());
  for (std::size_t f = 0; f < remesh.n_faces(); ++f)
  {
    old_normal[f] = face_normal(remesh, f);
  }
  SurfaceFitReport report;
  for (int it = 0; it < params.iterations; ++it)
  {
    const std::vector<Vec3> normal = vertex_normals(remesh);
    std::vector<double> reach = local_edge_length(remesh);
    for (double& r : reach)
    {
      r *= params.max_offset;
    }
    const Targets T = find_targets(remesh, normal, reach, tree, params.threads);
    const std::vector<double> lambda = solve_offsets(remesh, normal, T, fixed);
    const std::vector<Vec3> before = remesh.points;
    std::pair<double, double> floor = worst_shape(remesh);
    floor.first *= 1.0 - kShapeSlack;
    floor.second *= 1.0 - kShapeSlack;
    for (std::size_t v = 0; v < remesh.n_vertices(); ++v)
    {
      const double l = std::clamp(lambda[v], -reach[v], reach[v]);
      if (l != 0.0)
      {
        remesh.points[v] = remesh.points[v] + normal[v] * l;
      }
    }
    report.n_reverted += revert_bad_faces(remesh, before, old_normal, floor);
  }
  for (std::size_t v = 0; v < remesh.n_vertices(); ++v)
  {
    const double d = norm(remesh.points[v] - start[v]);
    if (d > 0)
    {
      ++report.n_moved;
      report.max_displacement = std::max(report.max_displacement, d);
    }
  }
  return report;
}

} // namespace kcvt
