// Linear refinement of coarse inputs by CGAL's PMP::split_long_edges (DESIGN §19).
#include "kcvt/refine.h"

#include "kcvt/topology.h"
#include "util/timing.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace kcvt
{

namespace
{

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<K::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

std::size_t referenced_vertices(const TriangleMesh& mesh)
{
  std::vector<std::uint8_t> seen(mesh.n_vertices(), 0);
  std::size_t n = 0;
  for (const Triangle& t : mesh.triangles)
  {
    for (std::uint32_t v : t)
    {
      n += seen[v] ? 0 : 1;
      seen[v] = 1;
    }
  }
  return n;
}

} // namespace

double predicted_spacing(const TriangleMesh& mesh, std::size_t n_vertices)
{
  if (n_vertices == 0)
  {
    return 0.0;
  }
  return std::sqrt(2.0 * surface_area(mesh) / (std::sqrt(3.0) * static_cast<double>(n_vertices)));
}

TriangleMesh split_long_edges(const TriangleMesh& mesh, double max_edge_length)
{
  std::vector<K::Point_3> points;
  points.reserve(mesh.n_vertices());
  for (const Vec3& p : mesh.points)
  {
    points.emplace_back(p.x, p.y, p.z);
  }
  std::vector<std::array<std::size_t, 3>> faces;
  faces.reserve(mesh.n_faces());
  for (const Triangle& t : mesh.triangles)
  {
    faces.push_back({ t[0], t[1], t[2] });
  }
  if (!(max_edge_length > 0) || !PMP::is_polygon_soup_a_polygon_mesh(faces))
  {
    return mesh;
  }
  // The soup's points become the mesh's vertices in their order (unreferenced ones too),
  // its faces its faces; split_edge and split_face append new elements, nothing is removed.
  SurfaceMesh sm;
  PMP::polygon_soup_to_polygon_mesh(points, faces, sm);
  if (sm.number_of_vertices() != mesh.n_vertices())
  {
    return mesh;
  }
  // Rounds of longest-edge bisection: each round splits the edges longer than 3/4 of the
  // longest one (and than the threshold) once, so a right isosceles triangle is bisected
  // into two similar ones and the faces keep their shape. split_long_edges leaves the edges
  // it adds across the faces for the next round.
  const double max2 = max_edge_length * max_edge_length;
  auto squared_length = [&](SurfaceMesh::Edge_index e)
  {
    return CGAL::squared_distance(
      sm.point(sm.source(sm.halfedge(e))), sm.point(sm.target(sm.halfedge(e))));
  };
  for (int round = 0; round < 200; ++round)
  {
    double longest2 = 0;
    for (SurfaceMesh::Edge_index e : sm.edges())
    {
      longest2 = std::max(longest2, squared_length(e));
    }
    if (longest2 <= max2)
    {
      break;
    }
    const double threshold = std::sqrt(std::max(max2, 0.5625 * longest2));
    std::vector<SurfaceMesh::Edge_index> long_edges;
    for (SurfaceMesh::Edge_index e : sm.edges())
    {
      if (squared_length(e) > threshold * threshold)
      {
        long_edges.push_back(e);
      }
    }
    PMP::split_long_edges(long_edges, threshold, sm);
  }
  TriangleMesh out;
  out.points.reserve(sm.number_of_vertices());
  for (SurfaceMesh::Vertex_index v : sm.vertices())
  {
    const K::Point_3& p = sm.point(v);
    out.points.push_back({ p.x(), p.y(), p.z() });
  }
  out.triangles.reserve(sm.number_of_faces());
  for (SurfaceMesh::Face_index f : sm.faces())
  {
    Triangle t{};
    int k = 0;
    for (SurfaceMesh::Vertex_index v : vertices_around_face(sm.halfedge(f), sm))
    {
      t[k++] = static_cast<std::uint32_t>(v.idx());
    }
    out.triangles.push_back(t);
  }
  return out;
}

CoarseRefinement refine_coarse_input(const TriangleMesh& mesh, const CoarseRefineParams& params)
{
  const auto start = detail::Clock::now();
  CoarseRefinement r;
  if (!input_problems(mesh).empty())
  {
    r.mesh = mesh; // the stages name the problem
    return r;
  }
  r.n_input_vertices = referenced_vertices(mesh);
  const std::size_t needed = std::max(params.n_samples, params.min_vertices);
  if (r.n_input_vertices >= needed)
  {
    r.mesh = mesh;
    r.seconds = detail::seconds_since(start);
    return r;
  }
  r.max_edge_length = predicted_spacing(mesh, needed);
  r.mesh = split_long_edges(mesh, r.max_edge_length);
  r.refined = r.mesh.n_faces() != mesh.n_faces();
  if (!r.refined)
  {
    r.max_edge_length = 0;
  }
  r.seconds = detail::seconds_since(start);
  return r;
}

} // namespace kcvt
