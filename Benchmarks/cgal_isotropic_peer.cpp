// cgal_isotropic_peer IN.off N OUT.off [--protect-sharp ANGLE]: the CGAL peer of Table 1
// (Benchmarks/table1/) and of the feature benchmark (Benchmarks/features/).
//
// CGAL 5.5 Polygon_mesh_processing::isotropic_remeshing on a Surface_mesh, 5 iterations,
// nothing protected (no feature edges, no constrained vertices), the library's defaults
// otherwise (1 tangential relaxation step per iteration, projection onto the input).
// With --protect-sharp ANGLE, the edges PMP::detect_sharp_edges finds at ANGLE degrees
// (the angle between the two face normals above ANGLE, as kcvt/features.h; border edges
// are constrained by CGAL anyway) are passed as edge_is_constrained_map: they may be split
// and collapsed along their polylines (protect_constraints stays false: protecting them
// would forbid collapsing edges shorter than the target, and CGAL refuses constraints
// longer than 4/3 of it), never flipped, and their vertices are not moved by the
// smoothing (relax_constraints stays false: with it true, the 1D relaxation along the
// polylines left fandisk's creases 9x farther, FeatureDistance_mean 1.67e-3 against
// 0.18e-3 at N = 1000).
// isotropic_remeshing takes a target edge length, not a vertex count, so the length is
// tuned by a few full runs until the output has N vertices within 2%:
//   1. start from the length of an equilateral mesh with N vertices and the input's area,
//      L0 = sqrt(2 A / (sqrt(3) N))  (F = 2V triangles of area sqrt(3)/4 L^2);
//   2. the second run assumes V ~ L^-2 (the count of a uniform mesh of the same area);
//   3. later runs are secant steps on log V(log L), falling back to bisection on log L
//      inside the bracket when the secant leaves it (V is not exactly monotone in L).
// The best run (smallest |V - N|) is written. Prints the chosen length, the vertex count,
// the number of runs, the time of the final run and the total time; the last stdout line
// is one JSON object with the same values (for Benchmarks/table1/run_table1.py).
//
// The peer is a plain executable (not Google Benchmark): it produces meshes, which
// `kcvt eval IN OUT` then measures like any other remesh.
#include "kcvt/mesh.h"
#include "kcvt/mesh_io.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Surface_mesh.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

constexpr int kIterations = 5;
constexpr int kMaxRuns = 10;
constexpr double kTolerance = 0.02;

Mesh to_surface_mesh(const kcvt::TriangleMesh& in)
{
  Mesh m;
  std::vector<Mesh::Vertex_index> v;
  v.reserve(in.n_vertices());
  for (const kcvt::Vec3& p : in.points)
    v.push_back(m.add_vertex(Kernel::Point_3(p.x, p.y, p.z)));
  for (std::size_t f = 0; f < in.n_faces(); ++f)
  {
    const kcvt::Triangle& t = in.triangles[f];
    if (m.add_face(v[t[0]], v[t[1]], v[t[2]]) == Mesh::null_face())
      throw std::runtime_error("face " + std::to_string(f) +
        " cannot be added to a Surface_mesh (the input is not an "
        "oriented manifold)");
  }
  return m;
}

kcvt::TriangleMesh to_triangle_mesh(Mesh m)
{
  m.collect_garbage();
  kcvt::TriangleMesh out;
  out.points.reserve(m.number_of_vertices());
  for (Mesh::Vertex_index v : m.vertices())
  {
    const Kernel::Point_3& p = m.point(v);
    out.points.push_back(kcvt::Vec3{ p.x(), p.y(), p.z() });
  }
  out.triangles.reserve(m.number_of_faces());
  for (Mesh::Face_index f : m.faces())
  {
    kcvt::Triangle t{};
    int k = 0;
    for (Mesh::Vertex_index v : CGAL::vertices_around_face(m.halfedge(f), m))
    {
      if (k < 3)
        t[k] = static_cast<std::uint32_t>(v.idx());
      ++k;
    }
    if (k != 3)
      throw std::runtime_error("isotropic_remeshing produced a non-triangle face");
    out.triangles.push_back(t);
  }
  return out;
}

struct Run
{
  double length = 0;
  std::size_t vertices = 0;
  std::size_t protected_edges = 0; // sharp edges of the input given as constraints
  double seconds = 0;
  Mesh mesh;
};

// protect_angle < 0: nothing protected.
Run remesh(const Mesh& input, double length, double protect_angle)
{
  Run r;
  r.length = length;
  r.mesh = input;
  const auto t0 = std::chrono::steady_clock::now();
  if (protect_angle < 0)
  {
    PMP::isotropic_remeshing(
      faces(r.mesh), length, r.mesh, CGAL::parameters::number_of_iterations(kIterations));
  }
  else
  {
    auto constrained = r.mesh.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
    PMP::detect_sharp_edges(r.mesh, protect_angle, constrained);
    for (Mesh::Edge_index e : r.mesh.edges())
      r.protected_edges += (constrained[e] && !r.mesh.is_border(e)) ? 1 : 0;
    PMP::isotropic_remeshing(faces(r.mesh),
      length,
      r.mesh,
      CGAL::parameters::number_of_iterations(kIterations).edge_is_constrained_map(constrained));
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.vertices = r.mesh.number_of_vertices();
  return r;
}

double relative_miss(const Run& r, double n)
{
  return std::fabs(static_cast<double>(r.vertices) - n) / n;
}

} // namespace

int main(int argc, char** argv)
{
  const bool protect = argc == 6 && std::string(argv[4]) == "--protect-sharp";
  double protect_angle = -1;
  if (argc != 4 && !protect)
  {
    std::cerr << "usage: cgal_isotropic_peer IN.off N OUT.off [--protect-sharp ANGLE]\n"
                 "CGAL isotropic_remeshing (5 iterations, nothing protected, or the edges\n"
                 "sharper than ANGLE degrees as constraints) with the target edge length\n"
                 "tuned so that OUT has about N vertices (within 2%).\n";
    return 2;
  }
  if (protect)
  {
    char* end = nullptr;
    protect_angle = std::strtod(argv[5], &end);
    if (!end || *end != '\0' || !(protect_angle > 0 && protect_angle < 180))
    {
      std::cerr << "ANGLE must be a number in (0, 180), not '" << argv[5] << "'\n";
      return 2;
    }
  }
  try
  {
    const std::string in_path = argv[1], out_path = argv[3];
    char* end = nullptr;
    const long n_long = std::strtol(argv[2], &end, 10);
    if (!end || *end != '\0' || n_long < 4)
    {
      std::cerr << "N must be an integer >= 4, not '" << argv[2] << "'\n";
      return 2;
    }
    const double n = static_cast<double>(n_long);
    const auto t_start = std::chrono::steady_clock::now();

    const kcvt::TriangleMesh tri = kcvt::read_off(in_path);
    const Mesh input = to_surface_mesh(tri);
    const double area = kcvt::surface_area(tri);

    std::vector<Run> runs;
    std::size_t best = 0;
    double length = std::sqrt(2.0 * area / (std::sqrt(3.0) * n));
    // Bracket in log L: lo gives too many vertices, hi too few.
    double lo = 0, hi = 0;
    bool have_lo = false, have_hi = false;
    for (int k = 0; k < kMaxRuns; ++k)
    {
      runs.push_back(remesh(input, length, protect_angle));
      const Run& r = runs.back();
      std::printf("run %d: target edge length %.6g -> %zu vertices (%.3f s)\n",
        k + 1,
        r.length,
        r.vertices,
        r.seconds);
      if (relative_miss(r, n) < relative_miss(runs[best], n))
        best = runs.size() - 1;
      if (relative_miss(r, n) <= kTolerance)
        break;
      const double ll = std::log(r.length);
      if (static_cast<double>(r.vertices) > n)
      {
        if (!have_lo || ll > lo)
          lo = ll;
        have_lo = true;
      }
      else
      {
        if (!have_hi || ll < hi)
          hi = ll;
        have_hi = true;
      }
      double next;
      if (runs.size() == 1)
      {
        next = ll + 0.5 * std::log(static_cast<double>(r.vertices) / n);
      }
      else
      {
        // Secant on log V = a + b log L through the last two runs.
        const Run& p = runs[runs.size() - 2];
        const double dl = ll - std::log(p.length);
        const double dv =
          std::log(static_cast<double>(r.vertices)) - std::log(static_cast<double>(p.vertices));
        const double slope = (dl != 0 && dv != 0) ? dv / dl : -2.0;
        next = ll +
          (std::log(n) - std::log(static_cast<double>(r.vertices))) / (slope < -0.2 ? slope : -2.0);
      }
      if (have_lo && have_hi && !(next > lo && next < hi))
        next = 0.5 * (lo + hi);
      length = std::exp(next);
    }
    const Run& chosen = runs[best];
    kcvt::write_off(to_triangle_mesh(chosen.mesh), out_path);
    const double total =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
    std::printf("target edge length %.6g: %zu vertices (N = %ld, %+.2f%%), %zu runs, "
                "%.3f s for the chosen run, %.3f s in all\n",
      chosen.length,
      chosen.vertices,
      n_long,
      100.0 * (static_cast<double>(chosen.vertices) - n) / n,
      runs.size(),
      chosen.seconds,
      total);
    std::printf("{\"TargetEdgeLength\": %.17g, \"Vertices\": %zu, \"Runs\": %zu, "
                "\"ProtectAngle\": %.17g, \"ProtectedEdges\": %zu, "
                "\"RemeshSeconds\": %.6f, \"TotalSeconds\": %.6f}\n",
      chosen.length,
      chosen.vertices,
      runs.size(),
      protect ? protect_angle : 0.0,
      chosen.protected_edges,
      chosen.seconds,
      total);
    return 0;
  }
  catch (const std::exception& e)
  {
    std::cerr << argv[1] << ": " << e.what() << "\n";
    return 1;
  }
}
