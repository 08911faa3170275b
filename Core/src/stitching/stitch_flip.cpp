// Stitcher, edge flips over the stitched surface (beyond the paper, DESIGN §8.9), after the
// relaxation and again after the surface fit.
//
// An interior edge of a triangle with Q below flip_candidate_quality (a stitch triangle or a
// piece face) is flipped when the two new triangles have a better worst quality Q than the
// two old ones, the new edge does not exist yet (the mesh stays manifold; V, E and F, hence
// the topology, do not change), the new triangles keep the orientation and they fold no more
// than flip_max_fold_deg or than the old pair did. Strips are triangulated chain by chain
// (optimal for their own cost, eq. 6), so the best diagonal of a quad that straddles a strip
// and its neighbour is often the other one. Sequential sweeps in edge order: deterministic.
#include "stitching/stitch_detail.h"
#include "stitching/surface_normals.h"
#include "util/constants.h"
#include "util/edge_key.h"

#include "kcvt/metrics.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace kcvt::stitch_detail
{

namespace
{

using detail::directed_edge_key;

double worst_quality(const Vec3& a,
  const Vec3& b,
  const Vec3& c,
  const Vec3& d,
  const Vec3& e,
  const Vec3& f)
{
  return std::min(triangle_quality(a, b, c), triangle_quality(d, e, f));
}

Vec3 unit_normal(const Vec3& a, const Vec3& b, const Vec3& c)
{
  return normalized(cross(b - a, c - a));
}

//! Directed edge -> its face; kNone when two faces run the same way (a non-manifold or
//! inconsistently oriented edge: never flipped).
using DirectedFaces = std::unordered_map<std::uint64_t, std::uint32_t>;

DirectedFaces directed_faces(const Assembly& out)
{
  DirectedFaces directed;
  directed.reserve(4 * out.triangles.size());
  for (std::uint32_t f = 0; f < out.triangles.size(); ++f)
  {
    const Triangle& t = out.triangles[f];
    for (int k = 0; k < 3; ++k)
    {
      const auto [it, fresh] = directed.emplace(directed_edge_key(t[k], t[(k + 1) % 3]), f);
      if (!fresh)
      {
        it->second = kNone;
      }
    }
  }
  return directed;
}

//! The vertex of face \p f that is neither a nor b.
std::uint32_t opposite_vertex(const Assembly& out,
  std::uint32_t f,
  std::uint32_t a,
  std::uint32_t b)
{
  for (std::uint32_t v : out.triangles[f])
  {
    if (v != a && v != b)
    {
      return v;
    }
  }
  return kNone;
}

//! The flips of one assembly, with the edges still to try.
class Flipper
{
public:
  Flipper(Assembly& out, const StitchParams& params, const SurfaceNormals* normals)
    : out_(out)
    , params_(params)
    , normals_(normals)
    , cos_limit_(std::cos(params.flip_max_fold_deg * detail::kPi / 180.0))
    , directed_(directed_faces(out))
  {
    for (std::uint32_t f = 0; f < out_.triangles.size(); ++f)
    {
      add_edges(f);
    }
  }

  //! One sweep over the candidate edges (sorted, once each); returns the flips done.
  std::size_t sweep()
  {
    std::sort(candidates_.begin(), candidates_.end());
    candidates_.erase(std::unique(candidates_.begin(), candidates_.end()), candidates_.end());
    const std::vector<std::uint64_t> todo = std::move(candidates_);
    candidates_.clear();
    std::size_t flips = 0;
    for (const std::uint64_t e : todo)
    {
      flips += try_flip(detail::edge_key_first(e), detail::edge_key_second(e)) ? 1 : 0;
    }
    return flips;
  }
  bool done() const { return candidates_.empty(); }

private:
  double quality(std::uint32_t f) const
  {
    const Triangle& t = out_.triangles[f];
    return triangle_quality(out_.points[t[0]], out_.points[t[1]], out_.points[t[2]]);
  }
  //! Whether the triangle (a, b, c) faces away from S (its normal against S's normal at the
  //! point of S nearest its centroid); never without S.
  bool inverted(const Vec3& a, const Vec3& b, const Vec3& c) const
  {
    return normals_ && dot(unit_normal(a, b, c), normals_->at((a + b + c) / 3.0)) < 0;
  }
  //! Whether the triangle (a, b, c) agrees with S: its normal within 60 degrees of S's.
  bool agrees(const Vec3& a, const Vec3& b, const Vec3& c) const
  {
    return dot(unit_normal(a, b, c), normals_->at((a + b + c) / 3.0)) > kMinNormalCos;
  }
  bool inverted(std::uint32_t f) const
  {
    const Triangle& t = out_.triangles[f];
    return inverted(out_.points[t[0]], out_.points[t[1]], out_.points[t[2]]);
  }
  //! The edges of f become candidates when f is worse than flip_candidate_quality (better
  //! pairs gain little) or faces away from S.
  void add_edges(std::uint32_t f)
  {
    if (quality(f) < params_.flip_candidate_quality || inverted(f))
    {
      const Triangle& t = out_.triangles[f];
      for (int k = 0; k < 3; ++k)
      {
        candidates_.push_back(detail::edge_key(t[k], t[(k + 1) % 3]));
      }
    }
  }
  bool try_flip(std::uint32_t a, std::uint32_t b);
  bool flip(std::uint32_t a,
    std::uint32_t b,
    std::uint32_t cv,
    std::uint32_t dv,
    std::uint32_t f0,
    std::uint32_t f1);

  Assembly& out_;
  const StitchParams& params_;
  const SurfaceNormals* normals_; //!< S's normals, or null: the pair's mean normal is the reference
  const double cos_limit_; //!< the new pair may fold by this much (or as much as the old did)
  DirectedFaces directed_;
  std::vector<std::uint64_t> candidates_;
};

//! Flips edge {a, b} if it passes the tests of the file comment.
bool Flipper::try_flip(std::uint32_t a, std::uint32_t b)
{
  const auto i0 = directed_.find(directed_edge_key(a, b)),
             i1 = directed_.find(directed_edge_key(b, a));
  if (i0 == directed_.end() || i1 == directed_.end() || i0->second == kNone || i1->second == kNone)
  {
    return false; // a border edge, or one that is not a clean two-face edge
  }
  if (out_.is_line_edge(a, b))
  {
    return false; // along a feature line of S (DESIGN §23.4)
  }
  const std::uint32_t f0 = i0->second, f1 = i1->second;
  // f0 = (a, b, c), f1 = (b, a, d) up to rotation.
  const std::uint32_t cv = opposite_vertex(out_, f0, a, b), dv = opposite_vertex(out_, f1, a, b);
  if (cv == kNone || dv == kNone || cv == dv || directed_.count(directed_edge_key(cv, dv)) ||
    directed_.count(directed_edge_key(dv, cv)))
  {
    return false;
  }
  const Vec3 &pa = out_.points[a], &pb = out_.points[b], &pc = out_.points[cv],
             &pd = out_.points[dv];
  const double old_q = worst_quality(pa, pb, pc, pb, pa, pd);
  const double new_q = worst_quality(pa, pd, pc, pd, pb, pc);
  const Vec3 n0 = unit_normal(pa, pb, pc), n1 = unit_normal(pb, pa, pd);
  const Vec3 m0 = unit_normal(pa, pd, pc), m1 = unit_normal(pd, pb, pc);
  // No fold sharper than the old pair's or than flip_max_fold_deg.
  if (!(dot(m0, m1) >= std::min(dot(n0, n1), cos_limit_)))
  {

    return false;
  }
  if (normals_)
  {
    // Against S: the new pair must agree with S; it must be better, or undo a triangle
    // that faces away from S (a pair folded onto itself, whose quality may look fine).
    const bool unfolds = inverted(pa, pb, pc) || inverted(pb, pa, pd);
    return (new_q > old_q + kMinQualityGain || unfolds) && agrees(pa, pd, pc) &&
      agrees(pd, pb, pc) && flip(a, b, cv, dv, f0, f1);
  }
  // No turnover against the pair's own mean normal.
  const Vec3 mean = normalized(n0 + n1);
  return new_q > old_q + kMinQualityGain && dot(m0, mean) > kMinNormalCos &&
    dot(m1, mean) > kMinNormalCos && flip(a, b, cv, dv, f0, f1);
}

//! Replaces f0 = (a, b, c), f1 = (b, a, d) by (a, d, c), (d, b, c).
bool Flipper::flip(std::uint32_t a,
  std::uint32_t b,
  std::uint32_t cv,
  std::uint32_t dv,
  std::uint32_t f0,
  std::uint32_t f1)
{
  const StitchFaceKind kind =
    out_.face_kind[f0] != StitchFaceKind::Piece ? out_.face_kind[f0] : out_.face_kind[f1];
  out_.triangles[f0] = { a, dv, cv };
  out_.triangles[f1] = { dv, b, cv };
  out_.face_kind[f0] = out_.face_kind[f1] = kind;
  // f0 now runs a->d, d->c, c->a; f1 runs d->b, b->c, c->d.
  directed_.erase(directed_edge_key(a, b));
  directed_.erase(directed_edge_key(b, a));
  directed_[directed_edge_key(a, dv)] = f0;
  directed_[directed_edge_key(dv, cv)] = f0;
  directed_[directed_edge_key(b, cv)] = f1;
  directed_[directed_edge_key(cv, dv)] = f1;
  add_edges(f0);
  add_edges(f1);
  return true;
}

} // namespace

std::size_t flip_stitch_edges(Assembly& out,
  const StitchParams& params,
  const SurfaceNormals* normals)
{
  Flipper flipper(out, params, normals);
  std::size_t n_flips = 0;
  for (int sweep = 0; sweep < params.flip_max_sweeps && !flipper.done(); ++sweep)
  {
    const std::size_t flips = flipper.sweep();
    n_flips += flips;
    if (flips == 0)
    {
      break;
    }
  }
  return n_flips;
}

} // namespace kcvt::stitch_detail
