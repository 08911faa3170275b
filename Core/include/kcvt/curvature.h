#ifndef KCVT_CURVATURE_H
#define KCVT_CURVATURE_H
//! \file curvature.h
//! \brief Principal curvatures per vertex by jet fitting over topological rings (DESIGN §2).
//!
//! Each vertex gets a degree-d polynomial height field fitted (least squares, CGAL's
//! Monge_via_jet_fitting) to itself and its topological neighbourhood: whole rings of the
//! vertex-edge graph are added until at least \c min_points points are collected, with at
//! most \c max_rings rings. Rings, never Euclidean neighbours: on a thin sheet a Euclidean
//! neighbourhood would take points of the opposite sheet.
//!
//! Sign convention: curvatures are signed with respect to the area-weighted vertex normal
//! (right-hand rule on the triangles), and a surface bending away from that normal is
//! positive. So a sphere with outward normals has kappa1 = kappa2 = +1/R, a saddle has
//! kappa1 > 0 > kappa2, and the Gaussian curvature is kappa1 * kappa2.

#include "kcvt/mesh.h"
#include "kcvt/progress.h"

#include <cstdint>
#include <vector>

namespace kcvt
{

//! Parameters of estimate_curvature().
struct CurvatureParams
{
  //! Degree of the fitted polynomial (jet), 2..4. 3 gives O(h^2) curvature error.
  int fitting_degree = 3;
  //! Degree of the Monge form, 2..fitting_degree; 2 is enough for curvatures (CGAL
  //! computes no curvature for a Monge form of degree 1).
  int monge_degree = 2;
  //! Rings are added until the neighbourhood (vertex included) has this many points.
  //! A regular (valence-6) mesh has 7 points in 1 ring, 19 in 2 and 37 in 3, so 20 takes
  //! 3 rings there: more noise averaging, more bias (torus tube 2.4% vs 1.1% with 19).
  int min_points = 20;
  //! At most this many rings for the \c min_points rule.
  int max_rings = 3;
  //! When even \c max_rings rings have fewer than the (d+1)(d+2)/2 points a degree-d fit
  //! needs (border vertices, tiny components), up to this many rings are taken before the
  //! fit falls back to degree 2 (6 points).
  int max_rings_fallback = 5;
  //! Worker threads, 0 = all. Results do not depend on it.
  int threads = 0;
  //! Progress/abort callback (stage "curvature").
  ProgressCallback progress;
};

//! How the fit of one vertex went (CurvatureResult::status).
enum class FitStatus : std::uint8_t
{
  Ok = 0,          //!< degree-d fit with at least min_points points
  FewPoints = 1,   //!< degree-d fit, but with fewer than min_points points (typical on borders)
  LowerDegree = 2, //!< too few points for degree d: fitted with degree 2 instead
  //! fewer than 6 points (a degree-2 fit needs 6), or the fit threw or gave a non-finite
  //! result: curvatures and directions zero, normal = the vertex normal
  Failed = 3,
  Unreferenced = 4 //!< the vertex belongs to no triangle: all zero
};

//! Output of estimate_curvature(): one entry per mesh point.
struct CurvatureResult
{
  std::vector<double> kappa1;    //!< larger signed principal curvature (kappa1 >= kappa2)
  std::vector<double> kappa2;    //!< smaller signed principal curvature
  std::vector<double> kappa_max; //!< max(|kappa1|, |kappa2|), the kappa of the paper
  std::vector<Vec3> d1;          //!< unit principal direction of kappa1 (zero if no fit)
  std::vector<Vec3> d2;          //!< unit principal direction of kappa2, d2 = normal x d1
  //! unit normal of the fit, oriented like the vertex normal (for a failed fit: the
  //! area-weighted vertex normal itself; zero for unreferenced vertices)
  std::vector<Vec3> normal;
  std::vector<FitStatus> status;       //!< how each fit went
  std::vector<std::uint32_t> n_points; //!< points used by each fit (vertex included)
  std::size_t n_few_points = 0;        //!< vertices with FitStatus::FewPoints
  std::size_t n_lower_degree = 0;      //!< vertices with FitStatus::LowerDegree
  std::size_t n_failed = 0;            //!< vertices with FitStatus::Failed
  std::size_t n_unreferenced = 0;      //!< vertices with FitStatus::Unreferenced
  double seconds = 0;                  //!< wall time of estimate_curvature()

  //! Gaussian curvature kappa1 * kappa2 of vertex v.
  double gaussian(std::size_t v) const { return kappa1[v] * kappa2[v]; }
  //! Mean curvature (kappa1 + kappa2) / 2 of vertex v.
  double mean(std::size_t v) const { return 0.5 * (kappa1[v] + kappa2[v]); }
};

//! Principal curvatures and directions of every vertex by jet fitting.
//! \pre the mesh passes require_valid_input (triangles, finite points, valid indices)
//! \pre at least 6 referenced vertices (a degree-2 fit needs 6 points; with fewer no
//!      vertex can be fitted at all). Smaller components of a larger mesh are not an
//!      error: their vertices get FitStatus::Failed and zero curvature.
//! \pre 2 <= monge_degree <= fitting_degree <= 4,
//!      min_points >= 1, max_rings >= 1, max_rings_fallback >= max_rings.
//! Flat regions are legitimate input and get curvature 0 (up to round-off).
//! Deterministic: each vertex is fitted independently, so any thread count gives
//! bit-identical output. Throws InvalidInput on a violated precondition, Aborted when the
//! progress callback asks to stop.
CurvatureResult estimate_curvature(const TriangleMesh& mesh, const CurvatureParams& params = {});

} // namespace kcvt

#endif
