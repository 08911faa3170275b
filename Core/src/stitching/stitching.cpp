// Stitcher: the public entry points. stitch_pieces() checks its input and runs the phases
// of DESIGN §8 in order on one StitchState (each phase in the file that stitch_detail.h
// names); the phases of the relaxation (§8.8), clean-up (§8.9), surface fit (§8.10) and
// validation (§8.7) are here.
#include "stitching/stitch_detail.h"
#include "util/edge_key.h"
#include "util/timing.h"

#include "kcvt/errors.h"
#include "kcvt/metrics.h"
#include "kcvt/piecewise_cvt.h"

#include <algorithm>
#include <string>

namespace kcvt
{

namespace
{

using namespace stitch_detail;

//! Throws InvalidInput unless the input meets the checked preconditions of stitch_pieces();
//! returns the index into \p pieces of every label of S (-1 for a label with no piece).
std::vector<int> check_input(const TriangleMesh& surface,
  const std::vector<int>& face_label,
  const std::vector<PieceInput>& pieces)
{
  require_valid_input(surface, "stitch_pieces: surface");
  if (face_label.size() != surface.n_faces())
  {
    throw InvalidInput("stitch_pieces: face_label.size() != number of faces of the surface");
  }
  int n_labels = 0;
  for (int l : face_label)
  {
    if (l < 0)
    {
      throw InvalidInput("stitch_pieces: negative face label");
    }
    n_labels = std::max(n_labels, l + 1);
  }
  std::vector<int> piece_of_label(n_labels, -1);
  for (std::size_t i = 0; i < pieces.size(); ++i)
  {
    const int l = pieces[i].label;
    if (l < 0 || l >= n_labels || piece_of_label[l] >= 0)
    {
      throw InvalidInput(
        "stitch_pieces: piece label out of range or repeated: " + std::to_string(l));
    }
    piece_of_label[l] = static_cast<int>(i);
    for (const Vec3& p : pieces[i].mesh.points)
    {
      if (!is_finite(p))
      {
        throw InvalidInput("stitch_pieces: non-finite point in piece " + std::to_string(l));
      }
    }
    for (const Triangle& t : pieces[i].mesh.triangles)
    {
      for (auto c : t)
      {
        if (c >= pieces[i].mesh.n_vertices())
        {
          throw InvalidInput("stitch_pieces: index out of range in piece " + std::to_string(l));
        }
      }
    }
  }
  return piece_of_label;
}

//! Runs \p phase and sets \p seconds to its wall-clock time.
template <class Phase>
void timed(double& seconds, Phase&& phase)
{
  const auto t0 = detail::Clock::now();
  phase();
  seconds = detail::seconds_since(t0);
}

//! Smallest Q and smallest angle (degrees) over the stitch faces (1 and 60 when none).
void stitch_quality(const Assembly& A, double& q, double& theta_deg)
{
  q = 1;
  theta_deg = 60;
  for (std::size_t f = 0; f < A.triangles.size(); ++f)
  {
    if (A.face_kind[f] != StitchFaceKind::Piece)
    {
      const Triangle& t = A.triangles[f];
      q = std::min(q, triangle_quality(A.points[t[0]], A.points[t[1]], A.points[t[2]]));
      theta_deg =
        std::min(theta_deg, triangle_min_angle_deg(A.points[t[0]], A.points[t[1]], A.points[t[2]]));
    }
  }
}

//! Relaxation, then needle collapses and flips, then the relaxation again if they changed
//! anything.
void relax_and_clean_up(StitchState& s)
{
  const StitchParams& P = s.params;
  if (P.relax_iterations > 0)
  {
    report_progress(P.progress, 0.8, "stitch: relaxation");
    relax_stitch_vertices(s.assembly, s.surface, P.relax_iterations);
  }
  if (P.flip_edges)
  {
    s.result.n_collapses = collapse_needles(s.assembly, P);
    s.result.n_flips = flip_stitch_edges(s.assembly, P);
    if (s.result.n_flips + s.result.n_collapses > 0 && P.relax_iterations > 0)
    {
      relax_stitch_vertices(s.assembly, s.surface, P.relax_iterations);
    }
  }
}

//! fit_to_surface() of the whole result, then flips again: the fit can turn a triangle at a
//! crease into a cap.
void fit_result(StitchState& s)
{
  const StitchParams& P = s.params;
  Assembly& A = s.assembly;
  if (!P.fit_to_surface || A.triangles.empty())
  {
    return;
  }
  report_progress(P.progress, 0.9, "stitch: surface fit");
  TriangleMesh fitted{ std::move(A.points), A.triangles };
  SurfaceFitParams fp;
  fp.threads = P.threads;
  s.result.fit = fit_to_surface(fitted, s.surface, fp);
  A.points = std::move(fitted.points);
  if (P.flip_edges)
  {
    s.result.n_flips += flip_stitch_edges(A, P);
  }
}

//! Moves the assembly into the result and validates it.
void finish(StitchState& s)
{
  StitchResult& R = s.result;
  Assembly& A = s.assembly;
  R.mesh.points = std::move(A.points);
  R.mesh.triangles = std::move(A.triangles);
  R.face_label = std::move(A.face_label);
  R.face_kind = std::move(A.face_kind);
  R.vertex_piece = std::move(A.vertex_piece);
  validate_stitch(R, s.surface, s.boundaries.n_broken_walks);
}

} // namespace

namespace stitch_detail
{

void validate_stitch(StitchResult& R, const TriangleMesh& surface, std::size_t n_broken_walks)
{
  StitchValidation& V = R.validation;
  V.topology = analyse_topology(R.mesh);
  V.surface_topology = analyse_topology(surface);
  V.homeomorphic = homeomorphic(V.topology, V.surface_topology);
  V.euler_characteristic = V.topology.euler_characteristic;
  V.surface_euler_characteristic = V.surface_topology.euler_characteristic;
  {
    // Valences 1, 2, 3 and "4 or more" (index 0 unused).
    constexpr std::size_t kMaxValence = 4;
    V.edge_valence.assign(kMaxValence + 1, 0);
    detail::for_each_edge_count(R.mesh.triangles,
      [&](std::uint64_t, std::size_t faces)
      { ++V.edge_valence[std::min<std::size_t>(faces, kMaxValence)]; });
  }
  if (V.topology.n_boundary_loops > V.surface_topology.n_boundary_loops)
  {
    R.n_open_holes = V.topology.n_boundary_loops - V.surface_topology.n_boundary_loops;
  }
  auto msg = [&](bool bad, const std::string& s)
  {
    if (bad)
    {
      V.messages.push_back(s);
    }
  };
  msg(V.topology.n_nonmanifold_edges > 0,
    std::to_string(V.topology.n_nonmanifold_edges) + " non-manifold edges");
  msg(V.topology.n_nonmanifold_vertices > 0,
    std::to_string(V.topology.n_nonmanifold_vertices) + " non-manifold vertices");
  msg(!V.topology.consistently_oriented, "not consistently oriented");
  msg(R.n_open_holes > 0, std::to_string(R.n_open_holes) + " gaps left open");
  msg(V.topology.n_components != V.surface_topology.n_components,
    std::to_string(V.topology.n_components) + " components, S has " +
      std::to_string(V.surface_topology.n_components));
  msg(V.euler_characteristic != V.surface_euler_characteristic,
    "Euler characteristic " + std::to_string(V.euler_characteristic) + ", S has " +
      std::to_string(V.surface_euler_characteristic));
  msg(
    R.n_unmatched_chains > 0, std::to_string(R.n_unmatched_chains) + " unmatched boundary chains");
  msg(R.n_inconsistent_loops > 0,
    std::to_string(R.n_inconsistent_loops) + " loops with inconsistent connectors");
  msg(R.n_nonmanifold_piece_edges > 0,
    std::to_string(R.n_nonmanifold_piece_edges) + " non-manifold edges in the pieces");
  msg(R.n_prefilled_holes > 0,
    std::to_string(R.n_prefilled_holes) + " spurious holes of the pieces filled");
  msg(R.n_reoriented_piece_faces > 0,
    std::to_string(R.n_reoriented_piece_faces) + " piece faces reoriented");
  msg(n_broken_walks > 0, std::to_string(n_broken_walks) + " broken boundary walks in the pieces");
}

} // namespace stitch_detail

StitchResult stitch_pieces(const TriangleMesh& surface,
  const std::vector<int>& face_label,
  const std::vector<PieceInput>& pieces,
  const StitchParams& params)
{
  const auto t_start = detail::Clock::now();
  StitchState s{ surface, face_label, pieces, params, check_input(surface, face_label, pieces) };
  StitchResult& R = s.result;
  report_progress(params.progress, 0.0, "stitch: boundaries");
  merge_degenerate_pieces(s);
  assemble_pieces(s);
  find_boundaries(s);
  check_pieces(s);
  prefill_spurious_holes(s);
  find_junction_wedges(s);
  R.seconds_boundary = detail::seconds_since(t_start);
  timed(R.seconds_connectors, [&] { build_connectors(s); });
  timed(R.seconds_zip,
    [&]
    {
      cut_loops_into_chains(s);
      zip_arcs(s);
    });
  timed(R.seconds_fill, [&] { fill_remaining_gaps(s); });
  stitch_quality(s.assembly, R.stitch_q_min_before_relax, R.stitch_theta_min_before_relax_deg);
  timed(R.seconds_relax, [&] { relax_and_clean_up(s); });
  timed(R.seconds_fit, [&] { fit_result(s); });
  stitch_quality(s.assembly, R.stitch_q_min, R.stitch_theta_min_deg);
  timed(R.seconds_validation, [&] { finish(s); });
  R.seconds = detail::seconds_since(t_start);
  report_progress(params.progress, 1.0, "stitch: done");
  return std::move(s.result);
}

StitchResult stitch_pieces(const TriangleMesh& surface,
  const PiecewiseCVTResult& remeshed,
  const StitchParams& params)
{
  std::vector<int> label(surface.n_faces(), -1);
  std::vector<PieceInput> pieces;
  for (const PieceResult& p : remeshed.pieces)
  {
    for (std::uint32_t f : p.piece.face_to_parent)
    {
      if (f >= label.size())
      {
        throw InvalidInput("stitch_pieces: piece face index out of range");
      }
      label[f] = p.label;
    }
    pieces.push_back({ p.label, p.cvt.mesh });
  }
  return stitch_pieces(surface, label, pieces, params);
}

} // namespace kcvt
