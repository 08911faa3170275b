// Evaluation of a remesh as in the paper's Table 1 (DESIGN §9.1): topology, triangle quality,
// and the sampled distances of surface_distance.cpp.
#include "kcvt/metrics.h"

#include "cvt/border_chains.h"
#include "kcvt/errors.h"
#include "kcvt/features.h"
#include "kcvt/parallel.h"
#include "metrics/surface_distance.h"
#include "util/constants.h"
#include "util/edge_key.h"
#include "util/timing.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kcvt
{

namespace
{
// Progress fractions of evaluate_remesh()'s stages: topology from 0, quality from
// kQualityProgress, the distances from kDistanceProgress, split at kSplitProgress between
// the two directions (or all of it to S -> W), then the feature distance from
// kFeatureProgress.
constexpr double kQualityProgress = 0.05;
constexpr double kDistanceProgress = 0.1;
constexpr double kSplitProgress = 0.55;
constexpr double kFeatureProgress = 0.95;
// Faces per parallel chunk of the quality pass.
constexpr std::size_t kQualityGrain = 4096;

// The distance from S's sharp edges to W (metrics.h), with the linear sample density of
// the surface sampling: sqrt(T / A), A the area of S.
void measure_features(const TriangleMesh& result,
  const TriangleMesh& reference,
  double target,
  const MetricsParams& params,
  RemeshMetrics& m)
{
  const FeatureSet features = detect_features(reference, { params.feature_angle_deg });
  m.n_feature_edges = features.sharp_edges.size();
  const double area = surface_area(reference);
  const double linear_density = area > 0 ? std::sqrt(target / area) : 0.0;
  m.feature_distance = detail::sampled_edge_distance(reference,
    features.sharp_edges,
    result,
    linear_density,
    params.threads,
    params.progress,
    kFeatureProgress,
    1.0,
    "feature distance");
}
// A vertex of W this close to S's border (times the diagonal) is on it.
constexpr double kOnBorder = 1e-6;

// The border vertices of W against S's border (metrics.h), in absolute units.
void measure_border(const TriangleMesh& result, const TriangleMesh& reference, RemeshMetrics& m)
{
  std::vector<std::uint8_t> on_border(result.n_vertices(), 0);
  detail::for_each_edge_count(result.triangles,
    [&](std::uint64_t e, std::size_t faces)
    {
      if (faces == 1)
      {
        on_border[detail::edge_key_first(e)] = on_border[detail::edge_key_second(e)] = 1;
      }
    });
  const detail::BorderChains border(reference, detail::ChainInput{});
  const double tol = kOnBorder * m.reference_diagonal;
  for (std::size_t v = 0; v < on_border.size(); ++v)
  {
    if (!on_border[v])
    {
      continue;
    }
    const detail::ChainPosition p = border.closest(result.points[v]);
    const double d = p.valid() ? distance(result.points[v], border.point(p)) : 0.0;
    m.border_distance_max = std::max(m.border_distance_max, d);
    m.n_border_vertices_off += !p.valid() || d > tol ? 1 : 0;
  }
}
// Which of the angles atan2(y[i], x[i]) (y[i] >= 0: in [0, pi]) is the smallest, where
// that is certain, else -1. sin(t_j - t_i) = (x_i y_j - x_j y_i) / (r_i r_j) (r: the norm of
// (x, y)), and t_j - t_i lies in (-pi, pi) unless the angles are 0 and pi: t_i < t_j when
// the numerator is positive. Asked to be above 1e-9 r_i r_j (its rounding is below
// 1e-15 r_i r_j), the gap t_j - t_i is above 1e-9, a million times atan2's error (an ulp
// or two of pi): atan2(y[i], x[i]) is then below the others' atan2 as computed, and it is
// the value std::min of the three returns. Non-finite, huge or tiny input: -1.
int smallest_angle(const double y[3], const double x[3])
{
  constexpr double kGap2 = 1e-18, kTiny = 1e-100, kHuge = 1e100;
  double r2[3];
  for (int i = 0; i < 3; ++i)
  {
    r2[i] = x[i] * x[i] + y[i] * y[i];
    if (!(r2[i] >= kTiny && r2[i] <= kHuge))
    {
      return -1; // also NaN
    }
  }
  const auto below = [&](int i, int j)
  {
    const double d = x[i] * y[j] - x[j] * y[i];
    return d > 0 && d * d > kGap2 * r2[i] * r2[j];
  };
  for (int i = 0; i < 3; ++i)
  {
    if (below(i, (i + 1) % 3) && below(i, (i + 2) % 3))
    {
      return i;
    }
  }
  return -1;
}

} // namespace

double triangle_quality(const Vec3& a, const Vec3& b, const Vec3& c)
{
  const double la = distance(b, c), lb = distance(c, a), lc = distance(a, b);
  const double longest = std::max({ la, lb, lc });
  const double area = 0.5 * norm(cross(b - a, c - a));
  if (!(longest > 0) || !(area > 0) || !std::isfinite(area))
  {
    return 0;
  }
  // Inradius = area / semi-perimeter.
  const double inradius = area / (0.5 * (la + lb + lc));
  return std::min(1.0, 6.0 / std::sqrt(3.0) * inradius / longest);
}

double triangle_min_angle_deg(const Vec3& a, const Vec3& b, const Vec3& c)
{
  const Vec3 ab = b - a, bc = c - b, ca = a - c;
  if (!(squared_norm(ab) > 0) || !(squared_norm(bc) > 0) || !(squared_norm(ca) > 0))
  {
    return 0;
  }
  // The three angles, atan2(y[i], x[i]) (atan2 stays accurate near 0 and pi).
  const Vec3 u[3] = { ab, bc, ca }, v[3] = { -ca, -ab, -bc };
  double y[3], x[3];
  for (int i = 0; i < 3; ++i)
  {
    y[i] = norm(cross(u[i], v[i]));
    x[i] = dot(u[i], v[i]);
  }
  // The smallest one certain without its atan2: one atan2 instead of three (the same bits).
  const int k = smallest_angle(y, x);
  const double m = k >= 0
    ? std::atan2(y[k], x[k])
    : std::min({ std::atan2(y[0], x[0]), std::atan2(y[1], x[1]), std::atan2(y[2], x[2]) });
  return std::isfinite(m) ? m * detail::kDegreesPerRadian : 0.0;
}

BoundingBox referenced_bounding_box(const TriangleMesh& mesh)
{
  BoundingBox box;
  for (const Triangle& t : mesh.triangles)
  {
    for (std::uint32_t v : t)
    {
      if (v < mesh.n_vertices())
      {
        box.extend(mesh.points[v]);
      }
    }
  }
  return box;
}

RemeshMetrics evaluate_remesh(const TriangleMesh& result,
  const TriangleMesh& reference,
  const MetricsParams& params)
{
  const auto start = detail::Clock::now();
  require_valid_input(result, "evaluate_remesh: result mesh");
  require_valid_input(reference, "evaluate_remesh: reference mesh");
  if (!(params.samples_per_face > 0) || !std::isfinite(params.samples_per_face))
  {
    throw InvalidInput("evaluate_remesh: samples_per_face must be positive and finite");
  }
  if (!(params.feature_angle_deg >= 0 && params.feature_angle_deg <= 180))
  {
    throw InvalidInput("evaluate_remesh: feature_angle_deg must be in [0, 180]");
  }
  const ProgressCallback& progress = params.progress;
  RemeshMetrics m;

  report_progress(progress, 0.0, "topology");
  m.result_topology = analyse_topology(result);
  m.reference_topology = analyse_topology(reference);
  m.homeomorphic = homeomorphic(m.result_topology, m.reference_topology);

  // Quality of W: each face writes its own slot, then an ordered serial reduction.
  report_progress(progress, kQualityProgress, "quality");
  const std::size_t nf = result.n_faces();
  m.face_quality.resize(nf);
  m.face_min_angle_deg.resize(nf);
  parallel_for(
    nf,
    params.threads,
    [&](std::size_t f)
    {
      const Vec3 &a = result.corner(f, 0), &b = result.corner(f, 1), &c = result.corner(f, 2);
      m.face_quality[f] = triangle_quality(a, b, c);
      m.face_min_angle_deg[f] = triangle_min_angle_deg(a, b, c);
    },
    kQualityGrain);
  double q_sum = 0, theta_sum = 0;
  m.q_min = std::numeric_limits<double>::max();
  m.theta_min_deg = std::numeric_limits<double>::max();
  for (std::size_t f = 0; f < nf; ++f)
  {
    m.q_min = std::min(m.q_min, m.face_quality[f]);
    m.theta_min_deg = std::min(m.theta_min_deg, m.face_min_angle_deg[f]);
    q_sum += m.face_quality[f];
    theta_sum += m.face_min_angle_deg[f];
  }
  m.q_ave = q_sum / static_cast<double>(nf);
  m.theta_min_ave_deg = theta_sum / static_cast<double>(nf);

  // Distances, with the same budget in both directions.
  m.reference_diagonal = referenced_bounding_box(reference).diagonal();
  const double target =
    params.samples_per_face * static_cast<double>(std::max(reference.n_faces(), nf));
  const double split = params.both_directions ? kSplitProgress : kFeatureProgress;
  m.reference_to_result = detail::sampled_distance(reference,
    result,
    target,
    params.threads,
    progress,
    kDistanceProgress,
    split,
    "distance S->W",
    &m.reference_vertex_distance);
  if (params.both_directions)
  {
    m.result_to_reference = detail::sampled_distance(result,
      reference,
      target,
      params.threads,
      progress,
      split,
      kFeatureProgress,
      "distance W->S",
      &m.result_vertex_distance);
  }
  measure_features(result, reference, target, params, m);
  measure_border(result, reference, m);
  if (m.reference_diagonal > 0)
  {
    m.border_distance_max /= m.reference_diagonal;
    for (DistanceStats* s : { &m.reference_to_result, &m.result_to_reference, &m.feature_distance })
    {
      s->mean /= m.reference_diagonal;
      s->rms /= m.reference_diagonal;
      s->max /= m.reference_diagonal;
    }
    for (std::vector<double>* v : { &m.reference_vertex_distance, &m.result_vertex_distance })
    {
      for (double& d : *v)
      {
        d /= m.reference_diagonal;
      }
    }
  }
  m.seconds = detail::seconds_since(start);
  return m;
}

} // namespace kcvt
