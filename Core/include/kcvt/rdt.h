#ifndef KCVT_RDT_H
#define KCVT_RDT_H
//! \file rdt.h
//! \brief Restricted Delaunay triangulation of the seeds and topological-ball diagnostics
//! of the restricted Voronoi cells (DESIGN §7).

#include "kcvt/mesh.h"
#include "kcvt/rvd.h"

#include <cstdint>
#include <vector>

namespace kcvt
{

//! Options of compute_rdt().
struct RDTParams
{
  //! Output vertices are the seeds projected to the closest point of the surface (CCVT
  //! flavour) instead of the seeds themselves. Default false.
  bool project_to_surface = false;
  //! Worker threads (0 = all). The result does not depend on it.
  int threads = 0;
};

//! Topology of one restricted Voronoi cell. A cell is a topological disk when it is
//! connected with Euler characteristic 1 (the topological ball property, TBP, on a surface).
struct CellTopology
{
  std::uint32_t components = 0; //!< connected components (facet pieces linked across edges)
  int euler_characteristic = 0; //!< V - E + F of the cell (its pieces glued along facet edges)
  //! Boundary loops (cycles of bisector and mesh-border edges), counted as 2 - chi per
  //! component: exact when every component has genus 0; a handle inside a cell counts as
  //! two more loops (the cell is reported as a violation either way).
  std::uint32_t boundary_loops = 0;
  double area = 0.0; //!< area of the cell
  bool is_disk() const { return components == 1 && euler_characteristic == 1; }
};

//! Result of compute_rdt().
struct RDTResult
{
  //! The raw restricted Delaunay triangulation: one vertex per seed (in seed order, also
  //! for seeds without triangles), one triangle per distinct triple (i,j,k) found at a
  //! Voronoi vertex, oriented by the normal of the facet carrying the Voronoi vertex. No
  //! repair at all, so its errors are the RDT's own (DESIGN §0.7). On an open surface the
  //! Voronoi vertices on the mesh border yield no triangle, so the output is open too.
  TriangleMesh mesh;
  //! The Voronoi vertex (a point of the surface) each triangle of mesh stands for.
  std::vector<Vec3> triangle_voronoi_vertex;
  std::size_t n_voronoi_vertices = 0; //!< Voronoi vertices inside facets (triangles found)
  //! Triples found at more than one Voronoi vertex (the extra copies, left out of mesh).
  std::size_t n_duplicate_triangles = 0;
  std::size_t n_violating_cells = 0;       //!< non-empty cells that are not disks
  std::size_t n_multi_component_cells = 0; //!< cells with more than one component
  std::size_t n_empty_cells = 0;           //!< seeds whose cell misses the surface
  //! RDT edges with more than two triangles (a Voronoi edge crossing the surface in
  //! several arcs, the third TBP condition).
  std::size_t n_nonmanifold_edges = 0;
  std::vector<CellTopology> cells; //!< per seed
  //! Area centroid of every component of every cell except that cell's largest component
  //! (components without area give none): where Yan et al. (2009) insert new seeds to
  //! restore the TBP.
  std::vector<Vec3> extra_component_centroids;
  //! For every connected cell that is not a disk (annulus, handle): the centroid of its
  //! piece farthest from its seed, where a new seed cuts it.
  std::vector<Vec3> non_disk_split_points;
  //! Position of every extra Voronoi vertex of a duplicated triple: there the Voronoi edge
  //! of the two other seeds crosses the surface again, so a new seed there separates them.
  std::vector<Vec3> duplicate_voronoi_vertices;
  //! The Voronoi vertex of every triangle beyond the first two on an RDT edge with more
  //! than two triangles (each triangle once).
  std::vector<Vec3> nonmanifold_edge_points;
};

//! RDT and TBP diagnostics of the current seeds of \p rvd (exact cells).
//! \pre rvd.set_seeds() was called (InvalidInput otherwise).
RDTResult compute_rdt(const RestrictedVoronoiDiagram& rvd, const RDTParams& params = {});

//! Closest point of \p surface to every point (CGAL AABB tree). \pre surface valid.
std::vector<Vec3> project_to_surface(const TriangleMesh& surface,
  const std::vector<Vec3>& points,
  int threads = 0);

} // namespace kcvt

#endif
