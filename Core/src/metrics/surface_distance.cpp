// Metro-style deterministic sampling of a mesh and distances of the samples to another
// surface through a CGAL AABB tree (DESIGN §9.1; metrics.h documents samples and weights).
#include "metrics/surface_distance.h"

#include "kcvt/errors.h"
#include "kcvt/parallel.h"
#include "mesh/triangle_distance_tree.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace kcvt
{

namespace
{

using detail::CgalPoint;
using detail::CgalTriangle;
using detail::closest_on_triangle;
using detail::to_cgal;
using detail::Tree;

// Keeps k^2 (samples per face) and samples per edge bounded whatever the request.
constexpr double kMaxSubdivision = 4096;
// Units (vertices, edges or faces) per parallel chunk; fixed, so results do not depend on
// the thread count.
constexpr std::size_t kGrain = 64;
// Progress is reported between this many batches of chunks.
constexpr std::size_t kBatches = 16;

// Which samples a mesh gets (metrics.h): a function of the mesh and the target only.
struct SamplingPlan
{
  std::vector<std::uint32_t> vertices;             // referenced vertices
  std::vector<std::array<std::uint32_t, 2>> edges; // distinct undirected edges
  std::vector<std::uint32_t> edge_samples;         // per edge, interior samples
  std::vector<std::uint32_t> face_k;               // per face, subdivision k (k^2 samples)
  std::vector<double> face_weight;                 // per face, area / k^2

  std::size_t n_units() const { return vertices.size() + edges.size() + face_k.size(); }
};

// ceil(sqrt(x)) without the off-by-one that rounding noise gives at perfect squares.
double ceil_sqrt(double x)
{
  return std::ceil(std::sqrt(std::max(0.0, x)) * (1 - 1e-12));
}

SamplingPlan make_plan(const TriangleMesh& mesh, double target)
{
  SamplingPlan plan;
  std::vector<char> used(mesh.n_vertices(), 0);
  plan.edges.reserve(3 * mesh.n_faces());
  for (const Triangle& t : mesh.triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      used[t[k]] = 1;
      const std::uint32_t a = t[k], b = t[(k + 1) % 3];
      if (a != b)
      {
        plan.edges.push_back({ std::min(a, b), std::max(a, b) });
      }
    }
  }
  std::sort(plan.edges.begin(), plan.edges.end());
  plan.edges.erase(std::unique(plan.edges.begin(), plan.edges.end()), plan.edges.end());
  for (std::uint32_t v = 0; v < used.size(); ++v)
  {
    if (used[v])
    {
      plan.vertices.push_back(v);
    }
  }

  std::vector<double> areas(mesh.n_faces());
  double total_area = 0;
  for (std::size_t f = 0; f < mesh.n_faces(); ++f)
  {
    areas[f] = face_area(mesh, f);
    total_area += areas[f];
  }
  // Samples per unit area, and sqrt of it per unit length along edges (Metro).
  const double density = total_area > 0 ? target / total_area : 0.0;
  const double linear_density = std::sqrt(density);

  plan.edge_samples.resize(plan.edges.size());
  for (std::size_t e = 0; e < plan.edges.size(); ++e)
  {
    const double len = distance(mesh.points[plan.edges[e][0]], mesh.points[plan.edges[e][1]]);
    plan.edge_samples[e] =
      static_cast<std::uint32_t>(std::min(kMaxSubdivision, std::floor(len * linear_density)));
  }
  plan.face_k.resize(mesh.n_faces());
  plan.face_weight.resize(mesh.n_faces());
  for (std::size_t f = 0; f < mesh.n_faces(); ++f)
  {
    const double k = std::clamp(ceil_sqrt(density * areas[f]), 1.0, kMaxSubdivision);
    plan.face_k[f] = static_cast<std::uint32_t>(k);
    plan.face_weight[f] = areas[f] / (k * k);
  }
  return plan;
}

// Per-chunk sums; chunks are reduced in chunk order.
struct Accumulator
{
  double sum_wd = 0, sum_wd2 = 0, sum_w = 0; // weighted (face samples)
  double sum_d = 0, sum_d2 = 0;              // plain (all samples), used if sum_w == 0
  double max = 0;
  std::size_t n = 0, n_face = 0;

  void add(double d, double w)
  {
    ++n;
    sum_d += d;
    sum_d2 += d * d;
    max = std::max(max, d);
    if (w >= 0)
    {
      ++n_face;
      sum_w += w;
      sum_wd += w * d;
      sum_wd2 += w * d * d;
    }
  }
  void merge(const Accumulator& o)
  {
    sum_wd += o.sum_wd;
    sum_wd2 += o.sum_wd2;
    sum_w += o.sum_w;
    sum_d += o.sum_d;
    sum_d2 += o.sum_d2;
    max = std::max(max, o.max);
    n += o.n;
    n_face += o.n_face;
  }
};

// Distances to the tree. CGAL's traversal is depth-first without priority and prunes by the
// sphere through the hint, so the hint matters: we use the closest point to the new query on
// the previous sample's closest triangle (a point of the surface, as CGAL requires, and
// usually the answer itself). The hint chain lives in one chunk, so results do not depend
// on the thread count.
class DistanceQuery
{
public:
  explicit DistanceQuery(const Tree& tree)
    : tree_(tree)
  {
  }
  double operator()(const Vec3& p)
  {
    const CgalPoint q = to_cgal(p);
    if (has_hint_)
    {
      hint_.first = closest_on_triangle(q, *hint_.second);
      hint_ = tree_.closest_point_and_primitive(q, hint_);
    }
    else
    {
      hint_ = tree_.closest_point_and_primitive(q);
      has_hint_ = true;
    }
    return std::sqrt(CGAL::squared_distance(q, hint_.first));
  }

private:
  const Tree& tree_;
  Tree::Point_and_primitive_id hint_;
  bool has_hint_ = false;
};

// Samples unit u of the plan (a vertex, then edges, then faces) into acc.
// Vertex distances go to vertex_distance if non-null (one slot per unit: no race).
void sample_unit(const TriangleMesh& mesh,
  const SamplingPlan& plan,
  std::size_t u,
  DistanceQuery& query,
  Accumulator& acc,
  std::vector<double>* vertex_distance)
{
  const std::size_t nv = plan.vertices.size(), ne = plan.edges.size();
  if (u < nv)
  {
    const double d = query(mesh.points[plan.vertices[u]]);
    acc.add(d, -1);
    if (vertex_distance)
    {
      (*vertex_distance)[plan.vertices[u]] = d;
    }
    return;
  }
  if (u < nv + ne)
  {
    const std::size_t e = u - nv;
    const Vec3& a = mesh.points[plan.edges[e][0]];
    const Vec3 ab = mesh.points[plan.edges[e][1]] - a;
    const std::uint32_t n = plan.edge_samples[e];
    for (std::uint32_t i = 0; i < n; ++i)
    {
      acc.add(query(a + ab * ((i + 1.0) / (n + 1.0))), -1);
    }
    return;
  }
  // Face: k^2 similar sub-triangles in barycentric steps of 1/k; "up" triangle (i, j) has
  // corners (i,j), (i+1,j), (i,j+1), "down" triangle (i, j) has (i+1,j), (i,j+1), (i+1,j+1).
  const std::size_t f = u - nv - ne;
  const Vec3& a = mesh.corner(f, 0);
  const Vec3 ab = mesh.corner(f, 1) - a, ac = mesh.corner(f, 2) - a;
  const std::uint32_t k = plan.face_k[f];
  const double w = plan.face_weight[f], inv_k = 1.0 / k;
  for (std::uint32_t i = 0; i < k; ++i)
  {
    for (std::uint32_t j = 0; i + j < k; ++j)
    {
      acc.add(query(a + ab * ((i + 1.0 / 3) * inv_k) + ac * ((j + 1.0 / 3) * inv_k)), w);
      if (i + j + 1 < k)
      {
        acc.add(query(a + ab * ((i + 2.0 / 3) * inv_k) + ac * ((j + 2.0 / 3) * inv_k)), w);
      }
    }
  }
}

// Runs sample(u, query, acc) for the units 0..n_units in chunks of kGrain (each chunk with
// its own hint chain and accumulator), reports progress in [f0, f1] between batches of
// chunks, and reduces the chunks in chunk order: the same sums for any thread count.
template <class SampleUnit>
Accumulator accumulate_units(const Tree& tree,
  std::size_t n_units,
  int threads,
  const ProgressCallback& progress,
  double f0,
  double f1,
  const std::string& stage,
  const SampleUnit& sample)
{
  const std::size_t n_chunks = chunk_count(n_units, kGrain);
  std::vector<Accumulator> chunk_acc(n_chunks);
  const std::size_t n_batches = std::min(kBatches, n_chunks);
  for (std::size_t b = 0; b < n_batches; ++b)
  {
    const std::size_t c0 = b * n_chunks / n_batches, c1 = (b + 1) * n_chunks / n_batches;
    parallel_chunks(c1 - c0,
      1,
      threads,
      [&](std::size_t c, std::size_t, std::size_t)
      {
        const std::size_t chunk = c0 + c;
        DistanceQuery query(tree);
        Accumulator& acc = chunk_acc[chunk];
        const std::size_t end = std::min(n_units, (chunk + 1) * kGrain);
        for (std::size_t u = chunk * kGrain; u < end; ++u)
        {
          sample(u, query, acc);
        }
      });
    report_progress(progress, f0 + (f1 - f0) * (b + 1.0) / n_batches, stage);
  }
  Accumulator total;
  for (const Accumulator& a : chunk_acc)
  {
    total.merge(a);
  }
  return total;
}

DistanceStats to_stats(const Accumulator& total)
{
  DistanceStats s;
  s.n_samples = total.n;
  s.n_face_samples = total.n_face;
  s.sampled_area = total.sum_w;
  s.max = total.max;
  if (total.sum_w > 0)
  {
    s.mean = total.sum_wd / total.sum_w;
    s.rms = std::sqrt(total.sum_wd2 / total.sum_w);
  }
  else if (total.n > 0)
  {
    // Zero total weight (only degenerate faces or edges): fall back to plain averages.
    s.mean = total.sum_d / total.n;
    s.rms = std::sqrt(total.sum_d2 / total.n);
  }
  return s;
}

// The target surface's triangles and the AABB tree over them, built completely here (tree
// and its kd-tree of hints): the queries only read it.
struct TargetTree
{
  std::vector<CgalTriangle> triangles;
  Tree tree;
  explicit TargetTree(const TriangleMesh& to)
    : triangles(detail::cgal_triangles(to))
    , tree(triangles.begin(), triangles.end())
  {
    tree.build();
    tree.accelerate_distance_queries();
  }
};

} // namespace

namespace detail
{

DistanceStats sampled_distance(const TriangleMesh& from,
  const TriangleMesh& to,
  double target_face_samples,
  int threads,
  const ProgressCallback& progress,
  double f0,
  double f1,
  const std::string& stage,
  std::vector<double>* vertex_distance)
{
  report_progress(progress, f0, stage);
  const TargetTree target(to);
  const SamplingPlan plan = make_plan(from, target_face_samples);
  if (vertex_distance)
  {
    vertex_distance->assign(from.n_vertices(), std::numeric_limits<double>::quiet_NaN());
  }
  return to_stats(accumulate_units(target.tree,
    plan.n_units(),
    threads,
    progress,
    f0,
    f1,
    stage,
    [&](std::size_t u, DistanceQuery& query, Accumulator& acc)
    { sample_unit(from, plan, u, query, acc, vertex_distance); }));
}

DistanceStats sampled_edge_distance(const TriangleMesh& from,
  const std::vector<MeshEdge>& edges,
  const TriangleMesh& to,
  double linear_density,
  int threads,
  const ProgressCallback& progress,
  double f0,
  double f1,
  const std::string& stage)
{
  report_progress(progress, f0, stage);
  if (edges.empty())
  {
    report_progress(progress, f1, stage);
    return {};
  }
  const TargetTree target(to);
  return to_stats(accumulate_units(target.tree,
    edges.size(),
    threads,
    progress,
    f0,
    f1,
    stage,
    [&](std::size_t e, DistanceQuery& query, Accumulator& acc)
    {
      const Vec3& a = from.points[edges[e][0]];
      const Vec3& b = from.points[edges[e][1]];
      const Vec3 ab = b - a;
      const double len = norm(ab);
      const double n = std::clamp(std::ceil(len * linear_density), 1.0, kMaxSubdivision);
      acc.add(query(a), -1);
      for (double i = 0; i < n; ++i)
      {
        acc.add(query(a + ab * ((i + 0.5) / n)), len / n);
      }
      acc.add(query(b), -1);
    }));
}

} // namespace detail

DistanceStats one_way_distance(const TriangleMesh& from,
  const TriangleMesh& to,
  std::size_t target_samples,
  int threads)
{
  require_valid_input(from, "one_way_distance: 'from' mesh");
  require_valid_input(to, "one_way_distance: 'to' mesh");
  return detail::sampled_distance(
    from, to, static_cast<double>(target_samples), threads, {}, 0.0, 1.0, "distance");
}

} // namespace kcvt
