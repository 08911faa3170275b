// The source of each point and face of a remesh on its input, for carrying the input's
// data over (DESIGN §18).
#include "kcvt/attribute_transfer.h"

#include "kcvt/errors.h"
#include "kcvt/parallel.h"
#include "kcvt/topology.h"
#include "mesh/triangle_distance_tree.h"

#include <algorithm>
#include <cmath>

namespace kcvt
{
namespace
{
using detail::CgalPoint;
using detail::to_cgal;
using detail::Tree;

constexpr std::size_t kGrain = 256;

//! Barycentric coordinates of q (a point of triangle a b c) clamped to >= 0 and summing to
//! 1. A degenerate triangle (sin of its angle at a below 1e-10) gives its nearest corner.
std::array<double, 3> barycentric(const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c)
{
  const Vec3 e0 = b - a, e1 = c - a, e2 = q - a;
  const double d00 = dot(e0, e0), d01 = dot(e0, e1), d11 = dot(e1, e1);
  const double d20 = dot(e2, e0), d21 = dot(e2, e1);
  const double denom = d00 * d11 - d01 * d01;
  std::array<double, 3> w{ 0, 0, 0 };
  if (!(denom > 1e-20 * d00 * d11))
  {
    const double d[3] = { squared_distance(q, a), squared_distance(q, b), squared_distance(q, c) };
    w[d[1] < d[0] ? (d[2] < d[1] ? 2 : 1) : (d[2] < d[0] ? 2 : 0)] = 1;
    return w;
  }
  w[1] = std::max(0.0, (d11 * d20 - d01 * d21) / denom);
  w[2] = std::max(0.0, (d00 * d21 - d01 * d20) / denom);
  w[0] = std::max(0.0, 1.0 - w[1] - w[2]);
  const double sum = w[0] + w[1] + w[2];
  for (double& x : w)
  {
    x /= sum;
  }
  return w;
}

Vec3 from_cgal(const CgalPoint& p)
{
  return { p.x(), p.y(), p.z() };
}

void require_valid_target(const TriangleMesh& target)
{
  for (const Triangle& t : target.triangles)
  {
    for (std::uint32_t v : t)
    {
      if (v >= target.n_vertices())
      {
        throw InvalidInput("attribute transfer: a target triangle refers to a missing point");
      }
    }
  }
}

} // namespace

int AttributeTransfer::nearest_corner(std::size_t i) const
{
  const std::array<double, 3>& w = point_weights[i];
  return w[1] > w[0] ? (w[2] > w[1] ? 2 : 1) : (w[2] > w[0] ? 2 : 0);
}

AttributeTransfer transfer_attributes(const TriangleMesh& source,
  const TriangleMesh& target,
  int threads)
{
  require_valid_input(source, "attribute transfer (source)");
  require_valid_target(target);
  const std::vector<detail::CgalTriangle> triangles = detail::cgal_triangles(source);
  // Built completely here (tree and its kd-tree of hints): the queries only read it.
  Tree tree(triangles.begin(), triangles.end());
  tree.build();
  tree.accelerate_distance_queries();
  const auto closest = [&](const Vec3& p)
  {
    const auto hit = tree.closest_point_and_primitive(to_cgal(p));
    return std::make_pair(
      from_cgal(hit.first), static_cast<std::uint32_t>(hit.second - triangles.begin()));
  };

  AttributeTransfer t;
  t.point_face.resize(target.n_vertices());
  t.point_weights.resize(target.n_vertices());
  t.face_face.resize(target.n_faces());
  // Each query writes its own slot: the result does not depend on the thread count.
  parallel_for(
    target.n_vertices(),
    threads,
    [&](std::size_t i)
    {
      const auto [q, f] = closest(target.points[i]);
      t.point_face[i] = f;
      t.point_weights[i] =
        barycentric(q, source.corner(f, 0), source.corner(f, 1), source.corner(f, 2));
    },
    kGrain);
  parallel_for(
    target.n_faces(),
    threads,
    [&](std::size_t f)
    {
      const Vec3 centroid = (target.corner(f, 0) + target.corner(f, 1) + target.corner(f, 2)) / 3.0;
      t.face_face[f] = closest(centroid).second;
    },
    kGrain);
  return t;
}

std::vector<double> interpolate_point_values(const AttributeTransfer& transfer,
  const TriangleMesh& source,
  const std::vector<double>& values,
  int components,
  bool nearest)
{
  const auto nc = static_cast<std::size_t>(std::max(components, 1));
  if (components < 1 || values.size() != nc * source.n_vertices())
  {
    throw InvalidInput("attribute transfer: expected one value per component and source point");
  }
  std::vector<double> out(nc * transfer.point_face.size(), 0.0);
  for (std::size_t i = 0; i < transfer.point_face.size(); ++i)
  {
    const Triangle& tri = source.triangles[transfer.point_face[i]];
    if (nearest)
    {
      const std::uint32_t v = tri[transfer.nearest_corner(i)];
      std::copy_n(values.begin() + nc * v, nc, out.begin() + nc * i);
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      const double w = transfer.point_weights[i][k];
      for (std::size_t c = 0; c < nc; ++c)
      {
        out[nc * i + c] += w * values[nc * tri[k] + c];
      }
    }
  }
  return out;
}

} // namespace kcvt
