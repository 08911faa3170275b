// Creases given as 3D polylines (a second filter input, kcvt remesh --features FILE) turned
// into edges of the surface (DESIGN §23.7).
#include "kcvt/errors.h"
#include "kcvt/features.h"
#include "kcvt/topology.h"

#include "util/vec3_cloud.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <string>
#include <utility>

namespace kcvt
{

namespace
{

// Vertex adjacency (CSR) of the mesh's edges.
struct Adjacency
{
  std::vector<std::uint32_t> first, next;
};

Adjacency adjacency(const TriangleMesh& mesh)
{
  std::vector<MeshEdge> e;
  for (const Triangle& t : mesh.triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (t[k] != t[(k + 1) % 3])
      {
        e.push_back({ t[k], t[(k + 1) % 3] });
        e.push_back({ t[(k + 1) % 3], t[k] });
      }
    }
  }
  std::sort(e.begin(), e.end());
  e.erase(std::unique(e.begin(), e.end()), e.end());
  Adjacency a;
  a.first.assign(mesh.n_vertices() + 1, 0);
  for (const MeshEdge& x : e)
  {
    ++a.first[x[0] + 1];
    a.next.push_back(x[1]);
  }
  for (std::size_t v = 0; v < mesh.n_vertices(); ++v)
  {
    a.first[v + 1] += a.first[v];
  }
  return a;
}

// The vertices of the shortest edge path from a to b (both included), empty when none.
std::vector<std::uint32_t> shortest_path(const TriangleMesh& mesh,
  const Adjacency& adj,
  std::uint32_t a,
  std::uint32_t b)
{
  // Dijkstra from a, stopped at b; the touched vertices are reset for the next call, so a
  // path costs what it explores, not the mesh's size.
  static thread_local std::vector<double> dist;
  static thread_local std::vector<std::uint32_t> prev;
  dist.resize(mesh.n_vertices(), std::numeric_limits<double>::infinity());
  prev.resize(mesh.n_vertices(), kNone);
  std::vector<std::uint32_t> touched{ a };
  using Item = std::pair<double, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  dist[a] = 0;
  q.push({ 0.0, a });
  while (!q.empty())
  {
    const auto [d, v] = q.top();
    q.pop();
    if (v == b)
    {
      break;
    }
    if (d > dist[v])
    {
      continue;
    }
    for (std::uint32_t i = adj.first[v]; i < adj.first[v + 1]; ++i)
    {
      const std::uint32_t w = adj.next[i];
      const double nd = d + distance(mesh.points[v], mesh.points[w]);
      if (nd < dist[w])
      {
        if (std::isinf(dist[w]))
        {
          touched.push_back(w);
        }
        dist[w] = nd;
        prev[w] = v;
        q.push({ nd, w });
      }
    }
  }
  std::vector<std::uint32_t> path;
  if (a == b || prev[b] != kNone)
  {
    for (std::uint32_t v = b; v != kNone; v = v == a ? kNone : prev[v])
    {
      path.push_back(v);
    }
    std::reverse(path.begin(), path.end());
  }
  for (std::uint32_t v : touched)
  {
    dist[v] = std::numeric_limits<double>::infinity();
    prev[v] = kNone;
  }
  return path;
}

} // namespace

std::vector<MeshEdge> edges_along_polylines(const TriangleMesh& mesh,
  const std::vector<std::vector<Vec3>>& polylines,
  double tolerance)
{
  require_valid_input(mesh, "feature lines");
  std::vector<MeshEdge> out;
  if (polylines.empty())
  {
    return out;
  }
  detail::Vec3Cloud cloud{ &mesh.points };
  detail::Vec3Tree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  tree.buildIndex();
  const Adjacency adj = adjacency(mesh);
  for (std::size_t l = 0; l < polylines.size(); ++l)
  {
    std::uint32_t last = kNone;
    for (std::size_t p = 0; p < polylines[l].size(); ++p)
    {
      const Vec3& x = polylines[l][p];
      if (!is_finite(x))
      {
        throw InvalidInput(
          "feature line " + std::to_string(l) + ", point " + std::to_string(p) + " is not finite");
      }
      const double q[3] = { x.x, x.y, x.z };
      std::uint32_t v = 0;
      double d2 = 0;
      tree.knnSearch(q, 1, &v, &d2);
      if (std::sqrt(d2) > tolerance)
      {
        throw InvalidInput("feature line " + std::to_string(l) + ", point " + std::to_string(p) +
          " is " + std::to_string(std::sqrt(d2)) +
          " from the surface's nearest vertex, farther than the tolerance " +
          std::to_string(tolerance));
      }
      if (last != kNone && last != v)
      {
        const std::vector<std::uint32_t> path = shortest_path(mesh, adj, last, v);
        if (path.empty())
        {
          throw InvalidInput("feature line " + std::to_string(l) + ": points " +
            std::to_string(p - 1) + " and " + std::to_string(p) +
            " are not connected on the surface");
        }
        for (std::size_t k = 0; k + 1 < path.size(); ++k)
        {
          out.push_back({ std::min(path[k], path[k + 1]), std::max(path[k], path[k + 1]) });
        }
      }
      last = v;
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

} // namespace kcvt
