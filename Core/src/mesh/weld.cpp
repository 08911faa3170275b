// Merging coincident points (DESIGN §18).
#include "kcvt/weld.h"

#include "kcvt/errors.h"

#include <nanoflann.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>
#include <unordered_map>

namespace kcvt
{
namespace
{

//! The bit patterns of a point's coordinates, -0 made +0: equal keys <=> equal points.
struct Key
{
  std::uint64_t c[3];
  bool operator==(const Key& o) const { return c[0] == o.c[0] && c[1] == o.c[1] && c[2] == o.c[2]; }
};
struct KeyHash
{
  std::size_t operator()(const Key& k) const
  {
    std::uint64_t h = 1469598103934665603ull;
    for (std::uint64_t v : k.c)
    {
      h = (h ^ v) * 1099511628211ull;
      h ^= h >> 29;
    }
    return static_cast<std::size_t>(h);
  }
};
Key key_of(const Vec3& p)
{
  Key k;
  for (int i = 0; i < 3; ++i)
  {
    const double v = p[i] == 0.0 ? 0.0 : p[i];
    std::memcpy(&k.c[i], &v, sizeof v);
  }
  return k;
}

//! cluster[i] = the lowest index of the points equal to point i. A hash map rather than a
//! sort: one pass, and the first index seen is the lowest.
std::vector<std::uint32_t> exact_clusters(const std::vector<Vec3>& points)
{
  std::vector<std::uint32_t> cluster(points.size());
  std::unordered_map<Key, std::uint32_t, KeyHash> first;
  first.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    const auto id = static_cast<std::uint32_t>(i);
    cluster[i] = is_finite(points[i]) ? first.emplace(key_of(points[i]), id).first->second : id;
  }
  return cluster;
}

//! nanoflann dataset adaptor over the finite points (by their input index).
struct Cloud
{
  const std::vector<Vec3>& pts;
  const std::vector<std::uint32_t>& ids;
  std::size_t kdtree_get_point_count() const { return ids.size(); }
  double kdtree_get_pt(std::size_t i, std::size_t d) const
  {
    return pts[ids[i]][static_cast<int>(d)];
  }
  template <class B>
  bool kdtree_get_bbox(B&) const
  {
    return false;
  }
};
using KdTree = nanoflann::
  KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud, 3, std::uint32_t>;

//! Snap to the first (weld.h): in index order, an unclustered point takes every unclustered
//! point within \p radius. Serial on purpose: whether a point starts a cluster depends on
//! every earlier point, and only the cluster starters are queried.
std::vector<std::uint32_t> tolerance_clusters(const std::vector<Vec3>& points, double radius)
{
  std::vector<std::uint32_t> ids;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    if (is_finite(points[i]))
    {
      ids.push_back(static_cast<std::uint32_t>(i));
    }
  }
  const Cloud cloud{ points, ids };
  KdTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  // nanoflann reports d2 < r2: the next double keeps the points at exactly the radius.
  const double r2 = std::nextafter(radius * radius, std::numeric_limits<double>::infinity());
  std::vector<std::uint32_t> cluster(points.size(), kNone);
  std::vector<std::pair<std::uint32_t, double>> hits;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    if (cluster[i] != kNone)
    {
      continue;
    }
    cluster[i] = static_cast<std::uint32_t>(i);
    if (!is_finite(points[i]))
    {
      continue;
    }
    hits.clear();
    tree.radiusSearch(&points[i].x, r2, hits, nanoflann::SearchParams(32, 0, false));
    for (const auto& h : hits)
    {
      std::uint32_t& c = cluster[ids[h.first]];
      c = c == kNone ? static_cast<std::uint32_t>(i) : c;
    }
  }
  return cluster;
}

double finite_diagonal(const std::vector<Vec3>& points)
{
  BoundingBox box;
  for (const Vec3& p : points)
  {
    if (is_finite(p))
    {
      box.extend(p);
    }
  }
  return box.diagonal();
}

bool indices_valid(const TriangleMesh& mesh)
{
  for (const Triangle& t : mesh.triangles)
  {
    for (std::uint32_t v : t)
    {
      if (v >= mesh.n_vertices())
      {
        return false;
      }
    }
  }
  return true;
}

WeldResult unchanged(const TriangleMesh& mesh)
{
  WeldResult r;
  r.mesh = mesh;
  r.point_map.resize(mesh.n_vertices());
  std::iota(r.point_map.begin(), r.point_map.end(), 0u);
  r.representative = r.point_map;
  r.face_origin.resize(mesh.n_faces());
  std::iota(r.face_origin.begin(), r.face_origin.end(), 0u);
  return r;
}

//! The welded mesh from cluster[i] = representative of point i (<= i).
WeldResult apply_clusters(const TriangleMesh& mesh, const std::vector<std::uint32_t>& cluster)
{
  WeldResult r;
  const std::size_t n = mesh.n_vertices();
  r.point_map.assign(n, kNone);
  for (std::size_t i = 0; i < n; ++i)
  {
    if (cluster[i] == i)
    {
      r.point_map[i] = static_cast<std::uint32_t>(r.representative.size());
      r.representative.push_back(static_cast<std::uint32_t>(i));
      r.mesh.points.push_back(mesh.points[i]);
    }
    else
    {
      r.point_map[i] = r.point_map[cluster[i]];
    }
  }
  r.welded_points = n - r.representative.size();
  for (std::size_t f = 0; f < mesh.n_faces(); ++f)
  {
    const Triangle& t = mesh.triangles[f];
    const Triangle w = { r.point_map[t[0]], r.point_map[t[1]], r.point_map[t[2]] };
    if (w[0] == w[1] || w[1] == w[2] || w[2] == w[0])
    {
      ++r.dropped_faces;
      continue;
    }
    r.mesh.triangles.push_back(w);
    r.face_origin.push_back(static_cast<std::uint32_t>(f));
  }
  return r;
}

} // namespace

WeldResult weld_points(const TriangleMesh& mesh, double tolerance)
{
  if (!(tolerance >= 0) || !std::isfinite(tolerance))
  {
    throw InvalidInput("weld: the tolerance must be a finite value >= 0");
  }
  if (mesh.n_vertices() >= kNone || !indices_valid(mesh))
  {
    return unchanged(mesh);
  }
  const double radius = tolerance * finite_diagonal(mesh.points);
  const std::vector<std::uint32_t> cluster =
    radius > 0 ? tolerance_clusters(mesh.points, radius) : exact_clusters(mesh.points);
  // Nothing merged: the same points and triangles, in the same order, as the input.
  return apply_clusters(mesh, cluster);
}

} // namespace kcvt
