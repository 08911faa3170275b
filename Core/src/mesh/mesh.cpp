#include "kcvt/mesh.h"

#include "util/edge_key.h"

#include <algorithm>

namespace kcvt
{

void BoundingBox::extend(const Vec3& p)
{
  min = { std::min(min.x, p.x), std::min(min.y, p.y), std::min(min.z, p.z) };
  max = { std::max(max.x, p.x), std::max(max.y, p.y), std::max(max.z, p.z) };
}

double BoundingBox::diagonal() const
{
  return empty() ? 0.0 : distance(min, max);
}

BoundingBox bounding_box(const TriangleMesh& mesh)
{
  BoundingBox box;
  for (const Vec3& p : mesh.points)
  {
    box.extend(p);
  }
  return box;
}

double face_area(const TriangleMesh& mesh, std::size_t f)
{
  const Vec3& a = mesh.corner(f, 0);
  return 0.5 * norm(cross(mesh.corner(f, 1) - a, mesh.corner(f, 2) - a));
}

Vec3 face_normal(const TriangleMesh& mesh, std::size_t f)
{
  const Vec3& a = mesh.corner(f, 0);
  return normalized(cross(mesh.corner(f, 1) - a, mesh.corner(f, 2) - a));
}

double surface_area(const TriangleMesh& mesh)
{
  double a = 0;
  for (std::size_t f = 0; f < mesh.n_faces(); ++f)
  {
    a += face_area(mesh, f);
  }
  return a;
}

double mean_edge_length(const TriangleMesh& mesh)
{
  if (mesh.triangles.empty())
  {
    return 0.0;
  }
  double sum = 0;
  for (std::size_t f = 0; f < mesh.n_faces(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      sum += distance(mesh.corner(f, k), mesh.corner(f, (k + 1) % 3));
    }
  }
  return sum / (3.0 * static_cast<double>(mesh.n_faces()));
}

std::vector<Vec3> vertex_normals(const TriangleMesh& mesh)
{
  std::vector<Vec3> n(mesh.n_vertices());
  for (std::size_t f = 0; f < mesh.n_faces(); ++f)
  {
    const Vec3& a = mesh.corner(f, 0);
    // |cross| = 2 * area: the sum is area weighted.
    const Vec3 w = cross(mesh.corner(f, 1) - a, mesh.corner(f, 2) - a);
    for (int k = 0; k < 3; ++k)
    {
      n[mesh.triangles[f][k]] += w;
    }
  }
  for (Vec3& v : n)
  {
    v = normalized(v);
  }
  return n;
}

FaceAdjacency compute_face_adjacency(const TriangleMesh& mesh)
{
  // Sort half-edges by undirected key: linear memory, no hashing, deterministic.
  const std::size_t nh = 3 * mesh.n_faces();
  std::vector<std::pair<std::uint64_t, std::uint32_t>> half(nh);
  for (std::size_t f = 0; f < mesh.n_faces(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      half[3 * f + k] = { detail::edge_key(mesh.triangles[f][k], mesh.triangles[f][(k + 1) % 3]),
        static_cast<std::uint32_t>(3 * f + k) };
    }
  }
  detail::sort_by_low_vertex(
    half,
    detail::corner_bound(mesh.triangles),
    [](const std::pair<std::uint64_t, std::uint32_t>& h)
    { return detail::edge_key_first(h.first); },
    [](const std::pair<std::uint64_t, std::uint32_t>& a,
      const std::pair<std::uint64_t, std::uint32_t>& b) { return a < b; });
  FaceAdjacency adj;
  adj.adjacent.assign(nh, kNone);
  for (std::size_t i = 0; i < nh;)
  {
    std::size_t j = i + 1;
    while (j < nh && half[j].first == half[i].first)
    {
      ++j;
    }
    if (j - i == 2)
    {
      const std::uint32_t h0 = half[i].second, h1 = half[i + 1].second;
      adj.adjacent[h0] = h1 / 3;
      adj.adjacent[h1] = h0 / 3;
    }
    i = j;
  }
  return adj;
}

VertexFaces compute_vertex_faces(const TriangleMesh& mesh)
{
  VertexFaces vf;
  vf.offsets.assign(mesh.n_vertices() + 1, 0);
  for (const Triangle& t : mesh.triangles)
  {
    for (std::uint32_t v : t)
    {
      ++vf.offsets[v + 1];
    }
  }
  for (std::size_t v = 0; v < mesh.n_vertices(); ++v)
  {
    vf.offsets[v + 1] += vf.offsets[v];
  }
  vf.faces.resize(vf.offsets.back());
  std::vector<std::uint32_t> fill(vf.offsets.begin(), vf.offsets.end() - 1);
  for (std::size_t f = 0; f < mesh.n_faces(); ++f)
  {
    for (std::uint32_t v : mesh.triangles[f])
    {
      vf.faces[fill[v]++] = static_cast<std::uint32_t>(f);
    }
  }
  return vf;
}

VertexNeighbors compute_vertex_neighbors(const TriangleMesh& mesh)
{
  std::vector<std::vector<std::uint32_t>> rows(mesh.n_vertices());
  for (const Triangle& t : mesh.triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      rows[t[k]].push_back(t[(k + 1) % 3]);
      rows[t[k]].push_back(t[(k + 2) % 3]);
    }
  }
  VertexNeighbors vn;
  vn.offsets.assign(mesh.n_vertices() + 1, 0);
  for (std::size_t v = 0; v < rows.size(); ++v)
  {
    auto& r = rows[v];
    std::sort(r.begin(), r.end());
    r.erase(std::unique(r.begin(), r.end()), r.end());
    r.erase(std::remove(r.begin(), r.end(), static_cast<std::uint32_t>(v)), r.end());
    vn.offsets[v + 1] = vn.offsets[v] + static_cast<std::uint32_t>(r.size());
  }
  vn.neighbors.reserve(vn.offsets.back());
  for (const auto& r : rows)
  {
    vn.neighbors.insert(vn.neighbors.end(), r.begin(), r.end());
  }
  return vn;
}

} // namespace kcvt
