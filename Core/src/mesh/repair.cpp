// Repair of broken inputs with CGAL Polygon Mesh Processing (DESIGN §19).
#include "kcvt/repair.h"

#include "kcvt/errors.h"
#include "kcvt/names.h"
#include "kcvt/topology.h"
#include "util/edge_key.h"
#include "util/timing.h"
#include "util/union_find.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/stitch_borders.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <iterator>
#include <memory>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

namespace kcvt
{

namespace
{

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<K::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;
using Polygon = std::vector<std::size_t>;

//! Counts what orient_polygon_soup reports (PMPPolygonSoupOrientationVisitor). It reports a
//! non-manifold edge once per incident polygon, so the distinct edges and vertices are kept.
struct CountingVisitor : PMP::Default_orientation_visitor
{
  RepairCounts* counts;
  std::shared_ptr<std::set<std::pair<std::size_t, std::size_t>>> edges =
    std::make_shared<std::set<std::pair<std::size_t, std::size_t>>>();
  std::shared_ptr<std::set<std::size_t>> vertices = std::make_shared<std::set<std::size_t>>();
  explicit CountingVisitor(RepairCounts* c)
    : counts(c)
  {
  }
  void non_manifold_edge(std::size_t a, std::size_t b, std::size_t)
  {
    edges->emplace(std::min(a, b), std::max(a, b));
    counts->nonmanifold_edges = edges->size();
  }
  void non_manifold_vertex(std::size_t v, std::size_t)
  {
    vertices->insert(v);
    counts->nonmanifold_vertices = vertices->size();
  }
  void duplicated_vertex(std::size_t, std::size_t) { ++counts->duplicated_vertices; }
  void polygon_orientation_reversed(std::size_t) { ++counts->reversed_faces; }
};

//! Steps 1-2: the soup without faces that repeat a corner, consistently oriented, with the
//! points of non-manifold simplices duplicated.
SurfaceMesh oriented_mesh(const TriangleMesh& mesh, RepairCounts& c)
{
  std::vector<K::Point_3> points;
  points.reserve(mesh.n_vertices());
  for (const Vec3& p : mesh.points)
  {
    points.emplace_back(p.x, p.y, p.z);
  }
  std::vector<Polygon> polygons;
  polygons.reserve(mesh.n_faces());
  for (const Triangle& t : mesh.triangles)
  {
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0])
    {
      ++c.degenerate_faces;
      continue;
    }
    polygons.push_back({ t[0], t[1], t[2] });
  }
  PMP::orient_polygon_soup(points, polygons, CGAL::parameters::visitor(CountingVisitor(&c)));
  if (polygons.empty() || !PMP::is_polygon_soup_a_polygon_mesh(polygons))
  {
    throw InvalidInput("repair_mesh: no manifold mesh can be made of the faces");
  }
  SurfaceMesh sm;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, sm);
  return sm;
}

//! The CGAL mesh back as a TriangleMesh, without isolated vertices.
TriangleMesh to_triangle_mesh(SurfaceMesh& sm)
{
  sm.collect_garbage();
  TriangleMesh out;
  std::vector<std::uint32_t> index(sm.number_of_vertices(), kNone);
  for (SurfaceMesh::Face_index f : sm.faces())
  {
    Triangle t{};
    int k = 0;
    for (SurfaceMesh::Vertex_index v : vertices_around_face(sm.halfedge(f), sm))
    {
      if (index[v.idx()] == kNone)
      {
        index[v.idx()] = static_cast<std::uint32_t>(out.points.size());
        const K::Point_3& p = sm.point(v);
        out.points.push_back({ p.x(), p.y(), p.z() });
      }
      t[k++] = index[v.idx()];
    }
    out.triangles.push_back(t);
  }
  return out;
}

//! Step 6: closed components (edge-connected faces, no border edge) with a negative
//! signed volume are reversed; returns how many.
std::size_t orient_closed_outward(TriangleMesh& mesh)
{
  const std::size_t nf = mesh.n_faces();
  detail::UnionFind cc(nf);
  std::unordered_map<std::uint64_t, std::pair<std::uint32_t, int>> edge_faces; // first, count
  for (std::size_t f = 0; f < nf; ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      const std::uint64_t key =
        detail::edge_key(mesh.triangles[f][k], mesh.triangles[f][(k + 1) % 3]);
      auto [it, fresh] = edge_faces.try_emplace(key, static_cast<std::uint32_t>(f), 0);
      ++it->second.second;
      if (!fresh)
      {
        cc.unite(it->second.first, static_cast<std::uint32_t>(f));
      }
    }
  }
  std::vector<double> volume(nf, 0.0);
  std::vector<std::uint8_t> open(nf, 0);
  for (const auto& [key, e] : edge_faces)
  {
    open[cc.find(e.first)] |= e.second == 1 ? 1 : 0;
  }
  for (std::size_t f = 0; f < nf; ++f)
  {
    volume[cc.find(static_cast<std::uint32_t>(f))] +=
      dot(mesh.corner(f, 0), cross(mesh.corner(f, 1), mesh.corner(f, 2))) / 6.0;
  }
  std::size_t reversed = 0;
  for (std::size_t f = 0; f < nf; ++f)
  {
    reversed += (cc.find(static_cast<std::uint32_t>(f)) == f && !open[f] && volume[f] < 0) ? 1 : 0;
  }
  for (std::size_t f = 0; f < nf; ++f)
  {
    const std::uint32_t root = cc.find(static_cast<std::uint32_t>(f));
    if (!open[root] && volume[root] < 0)
    {
      std::swap(mesh.triangles[f][1], mesh.triangles[f][2]);
    }
  }
  return reversed;
}

} // namespace

RepairResult repair_mesh(const TriangleMesh& mesh)
{
  const auto start = detail::Clock::now();
  require_valid_input(mesh, "repair_mesh");
  RepairResult r;
  RepairCounts& c = r.counts;
  SurfaceMesh sm = oriented_mesh(mesh, c);
  // Step 3: coincident borders; step 4: the pinches stitching may leave.
  c.stitched_edges = PMP::stitch_borders(sm);
  std::vector<std::vector<SurfaceMesh::Vertex_index>> pinches;
  c.duplicated_vertices += PMP::duplicate_non_manifold_vertices(
    sm, CGAL::parameters::output_iterator(std::back_inserter(pinches)));
  c.nonmanifold_vertices += pinches.size();
  // Step 5: zero-area faces (collapses and flips; the faces they take with them count).
  const std::size_t before = sm.number_of_faces();
  PMP::remove_degenerate_faces(sm);
  c.degenerate_faces += before - sm.number_of_faces();
  r.mesh = to_triangle_mesh(sm);
  c.reoriented_components = orient_closed_outward(r.mesh);
  c.seconds = detail::seconds_since(start);
  return r;
}

void add_to_report(Report& report, const RepairCounts& c)
{
  report.set(names::RepairDegenerateFaces, static_cast<double>(c.degenerate_faces));
  report.set(names::RepairNonManifoldEdges, static_cast<double>(c.nonmanifold_edges));
  report.set(names::RepairNonManifoldVertices, static_cast<double>(c.nonmanifold_vertices));
  report.set(names::RepairDuplicatedVertices, static_cast<double>(c.duplicated_vertices));
  report.set(names::RepairStitchedEdges, static_cast<double>(c.stitched_edges));
  report.set(names::RepairReversedFaces, static_cast<double>(c.reversed_faces));
  report.set(names::RepairReorientedComponents, static_cast<double>(c.reoriented_components));
  report.set(names::RepairSeconds, c.seconds);
}

void require_manifold(const TriangleMesh& mesh, const std::string& what)
{
  const TopologyReport topo = analyse_topology(mesh);
  if (!topo.is_manifold())
  {
    throw InvalidInput(what + ": the input is not manifold (" +
      std::to_string(topo.n_nonmanifold_edges) + " non-manifold edges, " +
      std::to_string(topo.n_nonmanifold_vertices) +
      " non-manifold vertices); repair it with RepairInput (kcvt --repair)");
  }
}

} // namespace kcvt
