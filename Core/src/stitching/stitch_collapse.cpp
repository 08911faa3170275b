// Stitcher, needle collapses over the stitched surface (beyond the paper, DESIGN §8.9), after the
// relaxation and before the flips.
//
// A needle (a triangle, stitch or piece, with an angle below needle_angle_deg whose shortest
// edge is under needle_edge_ratio times its next one) loses its shortest edge when neither end
// is on a border or non-manifold edge, the link condition holds (the two ends share exactly
// the two opposite vertices: the collapse keeps the surface a manifold of the same topology,
// V - E + F drops by 1 - 3 + 2 = 0), no face around turns over and the worst Q around gets
// better. The kept vertex goes to whichever of the two ends or their midpoint gives the best
// fan. A face is changed at most once per sweep; the vertices left unused are removed at the
// end.
//
// With at_border (the dual's clean-up, DESIGN §20.8) needles at the border go too: an edge
// with one end on the border keeps that end where it is; a border edge (one face, a, b, c)
// whose ends share no neighbour but c, and whose ends are not both joined to c by border
// edges (a border loop of three), merges into one of its ends. That is the link condition
// of the surface closed off by a vertex joined to every border vertex, so the topology is
// kept; and the border vertices stay where they were (on S's border).
#include "stitching/stitch_detail.h"

#include "kcvt/metrics.h"
#include "util/constants.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <set>

namespace kcvt::stitch_detail
{

namespace
{

//! Below this Q a triangle's normal is rounding noise (DESIGN §20.8.2).
constexpr double kDegenerateQ = 1e-6;

Vec3 unit_normal(const Vec3& a, const Vec3& b, const Vec3& c)
{
  return normalized(cross(b - a, c - a));
}

double face_quality(const Assembly& out, const Triangle& u)
{
  return triangle_quality(out.points[u[0]], out.points[u[1]], out.points[u[2]]);
}

//! One sweep of collapses over the faces of the assembly as they are at its start.
class CollapseSweep
{
public:
  CollapseSweep(Assembly& out, const StitchParams& params, bool at_border, bool caps);
  //! Collapses the short edge of face f if it is a needle and passes the tests.
  bool try_collapse(std::uint32_t f);
  //! Drops the faces the sweep removed.
  void compact_faces();

private:
  std::set<std::uint32_t> neighbours(std::uint32_t v) const;
  bool needle_edge(const Triangle& t, std::uint32_t& a, std::uint32_t& b) const;
  bool link_condition(std::uint32_t a, std::uint32_t b, std::vector<std::uint32_t>& shared) const;
  bool border_link_condition(std::uint32_t a,
    std::uint32_t b,
    std::vector<std::uint32_t>& shared) const;
  //! A cap (an angle above kCapAngleDeg) along S's feature lines, in the dual's clean-up:
  //! three line vertices whose obtuse one is not a corner (the line passes through all three
  //! and one side of it has the chord of the outer two, which no flip can undo when the
  //! chord's other face is across the crease), or a free vertex next to an edge along a line
  //! (which no flip may remove). Its obtuse vertex merges into the nearer of the others
  //! (\p a, \p b).
  bool cap_on_a_line(const Triangle& t, std::uint32_t& a, std::uint32_t& b) const
  {
    constexpr double kCapAngleDeg = 160;
    if (!caps_ || out_.locked.empty())
    {
      return false;
    }
    for (int k = 0; k < 3; ++k)
    {
      const std::uint32_t m = t[k], u = t[(k + 1) % 3], w = t[(k + 2) % 3];
      // Three line vertices, or a free one next to an edge along a line (a seed near it).
      const bool on_line = out_.is_locked(m) && out_.is_locked(u) && out_.is_locked(w);
      if (out_.is_corner(m) || !(on_line || (!out_.is_locked(m) && out_.is_line_edge(u, w))))
      {
        continue;
      }
      const Vec3 du = out_.points[u] - out_.points[m], dw = out_.points[w] - out_.points[m];
      const double c = dot(du, dw) / (norm(du) * norm(dw));
      if (c < std::cos(kCapAngleDeg / detail::kDegreesPerRadian))
      {
        a = m;
        b = norm(du) <= norm(dw) ? u : w;
        return true;
      }
    }
    return false;
  }
  //! Where the merged vertex of (a, b) may go when an end is on a feature line: a corner
  //! stays; else a vertex on a line; else either end.
  std::vector<Vec3> locked_candidates(std::uint32_t a, std::uint32_t b) const
  {
    for (const bool corners : { true, false })
    {
      const bool ka = corners ? out_.is_corner(a) : out_.is_locked(a);
      const bool kb = corners ? out_.is_corner(b) : out_.is_locked(b);
      if (ka != kb)
      {
        return { out_.points[ka ? a : b] };
      }
    }
    return { out_.points[a], out_.points[b] };
  }
  bool is_border_edge(std::uint32_t a, std::uint32_t b) const
  {
    return border_edges_.count({ std::min(a, b), std::max(a, b) }) > 0;
  }
  int best_position(std::uint32_t a,
    std::uint32_t b,
    const std::set<std::uint32_t>& fan,
    const std::vector<std::uint32_t>& shared,
    const std::vector<Vec3>& candidates) const;

  Assembly& out_;
  const StitchParams& params_;
  std::vector<std::vector<std::uint32_t>> vfaces_; //!< faces around every vertex
  std::vector<std::uint8_t> border_;               //!< on a border or non-manifold edge
  std::vector<std::uint8_t> nonmanifold_;          //!< on an edge of 3+ faces
  std::set<std::pair<std::uint32_t, std::uint32_t>> border_edges_; //!< one face
  const bool at_border_;
  const bool caps_;                             //!< caps along the lines go too (cap_on_a_line())
  std::vector<std::uint8_t> touched_, removed_; //!< per face
};

CollapseSweep::CollapseSweep(Assembly& out, const StitchParams& params, bool at_border, bool caps)
  : out_(out)
  , params_(params)
  , vfaces_(out.points.size())
  , border_(out.points.size(), 0)
  , nonmanifold_(out.points.size(), 0)
  , at_border_(at_border)
  , caps_(caps)
  , touched_(out.triangles.size(), 0)
  , removed_(out.triangles.size(), 0)
{
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edge_count;
  for (std::uint32_t f = 0; f < out_.triangles.size(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      const std::uint32_t a = out_.triangles[f][k], b = out_.triangles[f][(k + 1) % 3];
      vfaces_[a].push_back(f);
      ++edge_count[{ std::min(a, b), std::max(a, b) }];
    }
  }
  for (const auto& [e, c] : edge_count)
  {
    if (c != 2)
    {
      border_[e.first] = border_[e.second] = 1; // border or non-manifold: never collapsed
    }
    if (c > 2)
    {
      nonmanifold_[e.first] = nonmanifold_[e.second] = 1;
    }
    if (c == 1)
    {
      border_edges_.insert(e);
    }
  }
}

std::set<std::uint32_t> CollapseSweep::neighbours(std::uint32_t v) const
{
  std::set<std::uint32_t> n;
  for (std::uint32_t f : vfaces_[v])
  {
    for (std::uint32_t w : out_.triangles[f])
    {
      if (w != v)
      {
        n.insert(w);
      }
    }
  }
  return n;
}

//! The shortest edge (a, b) of t if t is a needle whose edge may collapse.
bool CollapseSweep::needle_edge(const Triangle& t, std::uint32_t& a, std::uint32_t& b) const
{
  const Vec3 &p0 = out_.points[t[0]], &p1 = out_.points[t[1]], &p2 = out_.points[t[2]];
  if (cap_on_a_line(t, a, b))
  {
    return !nonmanifold_[a] && !nonmanifold_[b];
  }
  if (!(triangle_min_angle_deg(p0, p1, p2) < params_.needle_angle_deg))
  {
    return false;
  }
  double len[3];
  for (int k = 0; k < 3; ++k)
  {
    len[k] = distance(out_.points[t[k]], out_.points[t[(k + 1) % 3]]);
  }
  const int k = static_cast<int>(std::min_element(len, len + 3) - len);
  const double next = std::min(len[(k + 1) % 3], len[(k + 2) % 3]);
  if (!(len[k] < params_.needle_edge_ratio * next))
  {
    return false;
  }
  a = t[k];
  b = t[(k + 1) % 3];
  return at_border_ ? !nonmanifold_[a] && !nonmanifold_[b] : !border_[a] && !border_[b];
}

//! Border edge (a, b) has one face (\p shared), the common neighbours of a and b are its
//! third vertex c only, and a, c and b are not a border loop of three.
bool CollapseSweep::border_link_condition(std::uint32_t a,
  std::uint32_t b,
  std::vector<std::uint32_t>& shared) const
{
  std::uint32_t c = kNone;
  for (std::uint32_t g : vfaces_[a])
  {
    const Triangle& u = out_.triangles[g];
    if (u[0] == b || u[1] == b || u[2] == b)
    {
      shared.push_back(g);
      for (std::uint32_t w : u)
      {
        c = w != a && w != b ? w : c;
      }
    }
  }
  if (shared.size() != 1 || c == kNone || (is_border_edge(a, c) && is_border_edge(b, c)))
  {
    return false;
  }
  const std::set<std::uint32_t> na = neighbours(a), nb = neighbours(b);
  std::vector<std::uint32_t> common;
  std::set_intersection(na.begin(), na.end(), nb.begin(), nb.end(), std::back_inserter(common));
  return common == std::vector<std::uint32_t>{ c };
}

//! Edge (a, b) has exactly two faces (\p shared), and the common neighbours of a and b are
//! exactly their two opposite vertices.
bool CollapseSweep::link_condition(std::uint32_t a,
  std::uint32_t b,
  std::vector<std::uint32_t>& shared) const
{
  std::vector<std::uint32_t> opposite;
  for (std::uint32_t g : vfaces_[a])
  {
    const Triangle& u = out_.triangles[g];
    if (u[0] == b || u[1] == b || u[2] == b)
    {
      shared.push_back(g);
      for (std::uint32_t w : u)
      {
        if (w != a && w != b)
        {
          opposite.push_back(w);
        }
      }
    }
  }
  if (shared.size() != 2 || opposite[0] == opposite[1])
  {
    return false;
  }
  const std::set<std::uint32_t> na = neighbours(a), nb = neighbours(b);
  std::vector<std::uint32_t> common;
  std::set_intersection(na.begin(), na.end(), nb.begin(), nb.end(), std::back_inserter(common));
  std::sort(opposite.begin(), opposite.end());
  return common == opposite;
}

//! A fan's measure for a collapse: its faces with no meaningful normal (Q below
//! kDegenerateQ: three points in a row up to rounding, e.g. consecutive vertices of a
//! straight feature line), and the worst Q of the others (2 when there are none).
struct FanMeasure
{
  int degenerate = 0;
  double worst = 2;

  void add(double q)
  {
    if (q < kDegenerateQ)
    {
      ++degenerate;
    }
    else
    {
      worst = std::min(worst, q);
    }
  }
  //! Fewer degenerate faces, else a worst Q higher by kMinQualityGain. Without degenerate
  //! faces on either side: the worst Q decides, as it always did.
  bool better_than(const FanMeasure& o) const
  {
    return degenerate != o.degenerate ? degenerate < o.degenerate
                                      : worst > o.worst + kMinQualityGain;
  }
};

//! Index of the candidate position of the merged vertex whose fan (the faces of \p fan but
//! the two \p shared ones) turns no face over (a degenerate face before has no normal to
//! turn) and is the best by FanMeasure, if better than the current fan; -1 when none.
int CollapseSweep::best_position(std::uint32_t a,
  std::uint32_t b,
  const std::set<std::uint32_t>& fan,
  const std::vector<std::uint32_t>& shared,
  const std::vector<Vec3>& candidates) const
{
  FanMeasure best_measure;
  std::vector<double> q_before; // per face of the fan, in its order
  q_before.reserve(fan.size());
  for (std::uint32_t g : fan)
  {
    q_before.push_back(face_quality(out_, out_.triangles[g]));
    best_measure.add(q_before.back());
  }
  int best = -1;
  for (int c = 0; c < static_cast<int>(candidates.size()); ++c)
  {
    FanMeasure measure;
    bool ok = true;
    std::size_t k = 0;
    for (std::uint32_t g : fan)
    {
      const double q_old = q_before[k++];
      if (std::find(shared.begin(), shared.end(), g) != shared.end())
      {
        continue;
      }
      Vec3 q[3];
      for (int j = 0; j < 3; ++j)
      {
        const std::uint32_t w = out_.triangles[g][j];
        q[j] = (w == a || w == b) ? candidates[c] : out_.points[w];
      }
      const Triangle& u = out_.triangles[g];
      const Vec3 before = unit_normal(out_.points[u[0]], out_.points[u[1]], out_.points[u[2]]);
      const Vec3 after = unit_normal(q[0], q[1], q[2]);
      if (q_old >= kDegenerateQ && !(dot(before, after) > kMinNormalCos))
      {
        ok = false;
        break;
      }
      measure.add(triangle_quality(q[0], q[1], q[2]));
    }
    if (ok && measure.better_than(best_measure))
    {
      best_measure = measure;
      best = c;
    }
  }
  return best;
}

bool CollapseSweep::try_collapse(std::uint32_t f)
{
  if (touched_[f])
  {
    return false;
  }
  std::uint32_t a = kNone, b = kNone;
  std::vector<std::uint32_t> shared;
  if (!needle_edge(out_.triangles[f], a, b))
  {
    return false;
  }
  // Where the kept vertex may go: either end or their midpoint inside; at the border (only
  // with at_border_) a border end stays where it is.
  std::vector<Vec3> candidates;
  // On S's feature lines (DESIGN §23.4): a vertex on a line stays where it is, and a corner
  // stays; two vertices on lines merge into either (along a line: the one that is not a
  // corner goes). Two corners stay apart unless they are at one point: seeds of two pieces
  // on one corner of S (DESIGN §20.3) are one corner twice, an edge of length 0.
  const bool la = out_.is_locked(a), lb = out_.is_locked(b);
  if (out_.is_corner(a) && out_.is_corner(b) &&
    squared_distance(out_.points[a], out_.points[b]) > 0)
  {
    return false;
  }
  if (is_border_edge(a, b))
  {
    if (!border_link_condition(a, b, shared))
    {
      return false;
    }
    candidates = locked_candidates(a, b);
  }
  else
  {
    if ((border_[a] && border_[b]) || !link_condition(a, b, shared))
    {
      return false; // an inner edge between two border vertices would pinch the surface
    }
    if (border_[a] || border_[b])
    {
      const std::uint32_t keep = border_[a] ? a : b, gone = keep == a ? b : a;
      if (out_.is_locked(gone) && !out_.is_locked(keep))
      {
        return false; // a vertex on a feature line would leave it
      }
      candidates = { out_.points[keep] };
    }
    else if (la || lb)
    {
      candidates = locked_candidates(a, b);
    }
    else
    {
      candidates = { out_.points[a], out_.points[b], (out_.points[a] + out_.points[b]) * 0.5 };
    }
  }
  std::set<std::uint32_t> fan(vfaces_[a].begin(), vfaces_[a].end());
  fan.insert(vfaces_[b].begin(), vfaces_[b].end());
  for (std::uint32_t g : fan)
  {
    if (touched_[g])
    {
      return false;
    }
  }
  const int best = best_position(a, b, fan, shared, candidates);
  if (best < 0)
  {
    return false;
  }
  out_.points[a] = candidates[best];
  if (!out_.locked.empty())
  { // a keeps the kind of the end whose place it takes, and b's edges along the lines
    out_.locked[a] = out_.points[a] == out_.points[b] ? out_.locked[b] : out_.locked[a];
    for (std::uint32_t w : neighbours(b))
    {
      if (w != a && out_.is_line_edge(b, w))
      {
        out_.line_edges.insert(detail::edge_key(a, w));
      }
    }
  }
  for (std::uint32_t g : fan)
  {
    touched_[g] = 1;
    for (std::uint32_t& w : out_.triangles[g])
    {
      w = w == b ? a : w;
    }
  }
  for (std::uint32_t g : shared)
  {
    removed_[g] = 1;
  }
  return true;
}

void CollapseSweep::compact_faces()
{
  std::size_t kept = 0;
  for (std::size_t f = 0; f < out_.triangles.size(); ++f)
  {
    if (!removed_[f])
    {
      out_.triangles[kept] = out_.triangles[f];
      out_.face_kind[kept] = out_.face_kind[f];
      out_.face_label[kept] = out_.face_label[f];
      ++kept;
    }
  }
  out_.triangles.resize(kept);
  out_.face_kind.resize(kept);
  out_.face_label.resize(kept);
}

//! Drops the vertices no face refers to (renumbering the others in order).
void drop_unreferenced_vertices(Assembly& out)
{
  std::vector<std::uint32_t> map(out.points.size(), kNone);
  for (const Triangle& t : out.triangles)
  {
    for (std::uint32_t v : t)
    {
      map[v] = 0;
    }
  }
  std::uint32_t next = 0;
  for (std::size_t v = 0; v < map.size(); ++v)
  {
    if (map[v] == 0)
    {
      map[v] = next;
      out.points[next] = out.points[v];
      out.vertex_piece[next] = out.vertex_piece[v];
      if (!out.locked.empty())
      {
        out.locked[next] = out.locked[v];
      }
      ++next;
    }
  }
  out.points.resize(next);
  out.vertex_piece.resize(next);
  if (!out.locked.empty())
  {
    out.locked.resize(next);
  }
  for (Triangle& t : out.triangles)
  {
    for (std::uint32_t& v : t)
    {
      v = map[v];
    }
  }
}

} // namespace

std::size_t collapse_needles(Assembly& out, const StitchParams& params, bool at_border, bool caps)
{
  std::size_t n_collapses = 0;
  for (int sweep = 0; sweep < params.collapse_max_sweeps; ++sweep)
  {
    CollapseSweep s(out, params, at_border, caps);
    std::size_t collapses = 0;
    for (std::uint32_t f = 0; f < out.triangles.size(); ++f)
    {
      collapses += s.try_collapse(f) ? 1 : 0;
    }
    if (collapses == 0)
    {
      break;
    }
    n_collapses += collapses;
    s.compact_faces();
  }
  if (n_collapses > 0)
  {
    drop_unreferenced_vertices(out);
  }
  return n_collapses;
}

} // namespace kcvt::stitch_detail
