#ifndef KCVT_RVD_H
#define KCVT_RVD_H
//! \file rvd.h
//! \brief Exact restricted Voronoi diagram of seeds on a triangle mesh (DESIGN §5.1-5.4).
//!
//! Each facet is clipped by the bisector half-spaces of the seeds' k nearest neighbours
//! (Sutherland-Hodgman), with geogram's security-radius test |x_j - x_i|^2 > 4.1 R^2, and the
//! facets are visited by propagation over facet adjacency and the seed graph
//! (geogram's compute_surfacic_with_seeds_priority). Border edges of the mesh bound the
//! cells, so open surfaces work. Runs are deterministic for any thread count.

#include "kcvt/mesh.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

namespace kcvt
{

//! A vertex of a restricted Voronoi polygon (the part of one cell on one facet). The tags
//! describe the polygon edge that *starts* at this vertex (DESIGN §5.2).
struct RVDVertex
{
  Vec3 point;                      //!< position
  double rho = 1.0;                //!< density, linearly interpolated over the facet
  std::uint32_t adj_seed = kNone;  //!< the outgoing edge lies on bisector(cell, adj_seed)
  std::uint32_t adj_facet = kNone; //!< outgoing edge on a facet edge: the facet across it
                                   //!< (kNone on a mesh border edge or a bisector edge)
  std::int32_t facet_edge = -1;    //!< local facet edge (0..2) of the outgoing edge, -1 if bisector
  std::int32_t on_edge = -1; //!< local facet edge this vertex lies on (-1: corner or interior)
  //! Bisectors through this vertex: none for a facet corner, one for a point on a facet
  //! edge, two for a Voronoi vertex inside the facet (then the cell and the two seeds form
  //! a restricted Delaunay triangle).
  std::uint32_t bisectors[2] = { kNone, kNone };
};

//! One restricted Voronoi polygon: cell \p seed on facet \p facet (original facet index).
struct RVDPolygon
{
  std::uint32_t seed = kNone;
  std::uint32_t facet = kNone;
  const RVDVertex* vertices = nullptr;
  int size = 0;
};

//! Called once per non-empty polygon. \p chunk identifies the deterministic facet chunk
//! (0..n_chunks()-1); calls of one chunk are sequential and in a fixed order, calls of
//! different chunks may run concurrently, so write to per-chunk storage only.
using RVDPolygonVisitor = std::function<void(std::size_t chunk, const RVDPolygon& polygon)>;

//! Integrals of the CVT energy over each restricted cell (DESIGN §5.4).
struct RVDIntegrals
{
  std::vector<double> mass;        //!< m_i = integral of rho over cell i
  std::vector<Vec3> moment;        //!< M_i = integral of rho*y over cell i
  std::vector<Vec3> gradient;      //!< dF/dx_i = 2 (m_i x_i - M_i)
  std::vector<double> cell_energy; //!< F_i = integral of rho |y - x_i|^2 over cell i
  double energy = 0.0;             //!< F = sum of F_i
  double total_mass = 0.0;         //!< sum of m_i
  //! |grad F| (Euclidean norm over all 3n coordinates).
  double gradient_norm() const;
};

//! Restricted Voronoi diagram of a set of seeds on a fixed triangle mesh.
//! The constructor precomputes the facet order (Morton), adjacency and chunks; set_seeds()
//! builds the kd-tree and the k-nearest-neighbour lists; integrate() and
//! for_each_polygon() then run the clipping. The mesh must outlive this object.
//! Calls on one object must not overlap (they share scratch memory).
class RestrictedVoronoiDiagram
{
public:
  //! \pre mesh valid (require_valid_input), density empty (uniform, rho = 1) or one finite
  //! value > 0 per mesh vertex. Throws InvalidInput otherwise.
  explicit RestrictedVoronoiDiagram(const TriangleMesh& mesh, std::vector<double> density = {});
  ~RestrictedVoronoiDiagram();
  RestrictedVoronoiDiagram(const RestrictedVoronoiDiagram&) = delete;
  RestrictedVoronoiDiagram& operator=(const RestrictedVoronoiDiagram&) = delete;

  //! Sets the seeds: rebuilds the kd-tree and the lists of the \p k nearest neighbours
  //! (0 = neighbor_count(); at most n - 1, at least 1). The cells are exact for any k
  //! (the security radius enlarges the neighbourhood where needed); k only trades kNN
  //! time against enlargements.
  //! \pre at least one seed, all finite.
  void set_seeds(const std::vector<Vec3>& seeds, int threads = 0, int k = 0);
  //! Default k of set_seeds(): geogram's 20 unless changed. \pre k >= 1.
  void set_neighbor_count(int k);
  int neighbor_count() const;
  const std::vector<Vec3>& seeds() const;

  //! Mass, moment, energy and gradient of every cell. With \p check_security_radius false
  //! only the cached k neighbours clip the cells (fine for Lloyd, as geogram does); with
  //! true the cells are exact.
  void integrate(RVDIntegrals& out, bool check_security_radius = true, int threads = 0) const;
  RVDIntegrals integrate(bool check_security_radius = true, int threads = 0) const;

  //! Visits every restricted Voronoi polygon (exact cells, security radius checked).
  void for_each_polygon(const RVDPolygonVisitor& visitor, int threads = 0) const;

  //! Number of facet chunks (depends on the mesh only, not on the thread count).
  std::size_t n_chunks() const;
  //! Index of the seed nearest to \p p (smallest index among exact duplicates).
  std::uint32_t nearest_seed(const Vec3& p) const;
  const TriangleMesh& mesh() const;
  //! The facet across local edge \p edge (0..2) of \p facet (original indices), kNone on a
  //! border or non-manifold edge: the adjacency the cells are clipped with.
  std::uint32_t facet_across(std::uint32_t facet, int edge) const;
  //! Per-vertex density used (all ones when uniform).
  const std::vector<double>& density() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace kcvt

#endif
