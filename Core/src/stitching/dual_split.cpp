// Geodesic clusters of a piece for the dual assembly (DESIGN §20): where seeds inserted into
// a piece do not make its cells disks (two sheets of the piece closer than its cells, so
// every new cell reaches across again), the piece is cut into clusters that are compact on
// the surface, and no cell can reach a sheet that is near in space but far along it.
#include "stitching/dual_partition.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>

namespace kcvt::dual_detail
{

namespace
{

std::vector<Vec3> face_centroids(const TriangleMesh& m)
{
  std::vector<Vec3> c(m.n_faces());
  for (std::size_t f = 0; f < m.n_faces(); ++f)
  {
    c[f] = (m.corner(f, 0) + m.corner(f, 1) + m.corner(f, 2)) / 3.0;
  }
  return c;
}

std::uint32_t nearest(const std::vector<Vec3>& points, const Vec3& p)
{
  std::uint32_t best = 0;
  double best_d = std::numeric_limits<double>::max();
  for (std::uint32_t i = 0; i < points.size(); ++i)
  {
    const double d = squared_distance(points[i], p);
    if (d < best_d)
    {
      best_d = d;
      best = i;
    }
  }
  return best;
}

// Multi-source Dijkstra over the faces (edge length: the distance between centroids):
// every face gets the index of its nearest centre along the surface; ties go to the lower
// face index first, so the result is deterministic.
std::vector<int> geodesic_regions(const TriangleMesh& m,
  const std::vector<Vec3>& c,
  const std::vector<std::uint32_t>& centres)
{
  const FaceAdjacency adj = compute_face_adjacency(m);
  std::vector<double> dist(m.n_faces(), std::numeric_limits<double>::max());
  std::vector<int> region(m.n_faces(), -1);
  using Item = std::pair<double, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (std::size_t k = 0; k < centres.size(); ++k)
  {
    dist[centres[k]] = 0;
    region[centres[k]] = static_cast<int>(k);
    queue.push({ 0.0, centres[k] });
  }
  while (!queue.empty())
  {
    const auto [d, f] = queue.top();
    queue.pop();
    if (d > dist[f])
    {
      continue;
    }
    for (int e = 0; e < 3; ++e)
    {
      const std::uint32_t g = adj.across(f, e);
      if (g == kNone)
      {
        continue;
      }
      const double dg = d + distance(c[f], c[g]);
      if (dg < dist[g])
      {
        dist[g] = dg;
        region[g] = region[f];
        queue.push({ dg, g });
      }
    }
  }
  for (int& r : region)
  {
    r = std::max(r, 0); // faces no centre reaches (another component of the piece)
  }
  return region;
}

} // namespace

PieceSplit split_piece(const SubMesh& piece,
  const std::vector<Vec3>& seeds,
  std::size_t seeds_per_cluster)
{
  PieceSplit s;
  const TriangleMesh& m = piece.mesh;
  const std::vector<Vec3> c = face_centroids(m);
  const std::size_t want = std::max<std::size_t>(
    2, (seeds.size() + seeds_per_cluster - 1) / std::max<std::size_t>(seeds_per_cluster, 1));
  const std::size_t k = std::min(want, m.n_faces());
  if (k < 2)
  {
    s.face_cluster.assign(m.n_faces(), 0);
    s.seed_cluster.assign(seeds.size(), 0);
    return s;
  }
  // Farthest-point centres among the face centroids, from the face nearest the first seed.
  std::vector<std::uint32_t> centres{ seeds.empty() ? 0u : nearest(c, seeds[0]) };
  std::vector<double> d2(m.n_faces(), std::numeric_limits<double>::max());
  while (centres.size() < k)
  {
    const Vec3& last = c[centres.back()];
    std::uint32_t far = 0;
    for (std::uint32_t f = 0; f < m.n_faces(); ++f)
    {
      d2[f] = std::min(d2[f], squared_distance(c[f], last));
      far = d2[f] > d2[far] ? f : far;
    }
    if (d2[far] == 0)
    {
      break;
    }
    centres.push_back(far);
  }
  s.n_clusters = static_cast<int>(centres.size());
  s.face_cluster = geodesic_regions(m, c, centres);
  for (const Vec3& x : seeds)
  {
    s.seed_cluster.push_back(s.face_cluster[nearest(c, x)]);
  }
  return s;
}

} // namespace kcvt::dual_detail
