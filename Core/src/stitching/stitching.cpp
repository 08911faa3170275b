// Stitcher, part 3: the driver. Degenerate pieces, connectors at junctions, chains along
// arcs, strips and cyclic zippers, fallback fill, relaxation and validation (DESIGN §8).
#include "stitching/stitch_detail.h"
#include "util/union_find.h"

#include "kcvt/errors.h"
#include "kcvt/metrics.h"
#include "kcvt/piecewise_cvt.h"
#include "kcvt/submesh.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <unordered_set>

namespace kcvt
{

namespace
{

//! The faces of the \p keep largest (by area) vertex-connected components of \p w: a piece
//! whose remesh has more components than the piece itself has stray bits (a thin strip or a
//! corner the seeds could not cover); they are dropped and their gap is stitched over.
TriangleMesh keep_largest_components(const TriangleMesh& w, std::size_t keep, std::size_t& dropped)
{
  detail::UnionFind uf(w.n_vertices());
  for (const Triangle& t : w.triangles)
  {
    uf.unite(t[0], t[1]);
    uf.unite(t[1], t[2]);
  }
  std::map<std::uint32_t, double> area;
  for (std::size_t f = 0; f < w.n_faces(); ++f)
  {
    area[uf.find(w.triangles[f][0])] += face_area(w, f);
  }
  if (area.size() <= keep)
  {
    return w;
  }
  std::vector<std::pair<double, std::uint32_t>> order;
  for (const auto& [root, a] : area)
  {
    order.push_back({ -a, root });
  }
  std::sort(order.begin(), order.end());
  std::set<std::uint32_t> kept;
  for (std::size_t i = 0; i < keep; ++i)
  {
    kept.insert(order[i].second);
  }
  TriangleMesh out;
  out.points = w.points;
  for (std::size_t f = 0; f < w.n_faces(); ++f)
  {
    if (kept.count(uf.find(w.triangles[f][0])))
    {
      out.triangles.push_back(w.triangles[f]);
    }
  }
  dropped += area.size() - keep;
  return out;
}

using namespace stitch_detail;
using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0)
{
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::uint64_t ukey(std::uint32_t u, std::uint32_t v)
{
  return (static_cast<std::uint64_t>(std::min(u, v)) << 32) | std::max(u, v);
}

//! The k entries of \p cands nearest to \p x (stable by distance, then id).
std::vector<std::uint32_t> nearest(const std::vector<Vec3>& p,
  const std::vector<std::uint32_t>& cands,
  const Vec3& x,
  std::size_t k)
{
  std::vector<std::pair<double, std::uint32_t>> d;
  d.reserve(cands.size());
  for (std::uint32_t v : cands)
  {
    d.emplace_back(distance(p[v], x), v);
  }
  k = std::min(k, d.size());
  std::partial_sort(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(k), d.end());
  std::vector<std::uint32_t> r;
  for (std::size_t i = 0; i < k; ++i)
  {
    r.push_back(d[i].second);
  }
  return r;
}

//! Up to \p len vertices of v's loop starting at v, forward or backward.
std::vector<std::uint32_t> walk(const Boundaries& b, std::uint32_t v, std::size_t len, bool forward)
{
  const auto& loop = b.loops[b.loop_of[v]];
  const std::size_t n = loop.size();
  std::size_t i = b.pos_in_loop[v];
  std::vector<std::uint32_t> r;
  for (std::size_t k = 0; k < std::min(len, n); ++k)
  {
    r.push_back(loop[i]);
    i = forward ? (i + 1) % n : (i + n - 1) % n;
  }
  return r;
}

struct Mark
{
  std::uint32_t pos = 0, arc_in = kNone, arc_out = kNone;
};

//! Merges labels of empty/degenerate pieces into the neighbour with the longest shared
//! boundary; returns the new per-face labels.
std::vector<std::uint32_t> merge_degenerate(const TriangleMesh& s,
  const FaceAdjacency& adj,
  std::vector<std::uint32_t> labels,
  std::vector<std::uint8_t> degenerate)
{
  for (int round = 0; round < 64; ++round)
  {
    std::map<std::pair<std::uint32_t, std::uint32_t>, double> shared;
    for (std::size_t f = 0; f < s.n_faces(); ++f)
    {
      for (int k = 0; k < 3; ++k)
      {
        const std::uint32_t g = adj.adjacent[3 * f + k];
        if (g != kNone && labels[g] != labels[f])
        {
          shared[{ labels[f], labels[g] }] += distance(s.corner(f, k), s.corner(f, (k + 1) % 3));
        }
      }
    }
    std::vector<std::uint32_t> target(degenerate.size(), kNone);
    std::vector<double> best(degenerate.size(), -1);
    for (const auto& [pr, len] : shared)
    {
      if (degenerate[pr.first] && !degenerate[pr.second] && len > best[pr.first])
      {
        best[pr.first] = len;
        target[pr.first] = pr.second;
      }
    }
    bool changed = false, left = false;
    for (auto& l : labels)
    {
      if (degenerate[l])
      {
        if (target[l] != kNone)
        {
          l = target[l];
          changed = true;
        }
        else
        {
          left = true;
        }
      }
    }
    if (!left || !changed)
    {
      break;
    }
  }
  return labels;
}

} // namespace

StitchResult stitch_pieces(const TriangleMesh& surface,
  const std::vector<int>& face_label,
  const std::vector<PieceInput>& pieces,
  const StitchParams& params)
{
  const auto t_start = Clock::now();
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
  const StitchParams& P = params;
  StitchResult R;
  report_progress(P.progress, 0.0, "stitch: boundaries");

  // Degenerate pieces (no piece, or a remesh covering too little of M_i's area) are dropped and
  // their region merged into a neighbour: the neighbours' strips then bridge the gap.
  const FaceAdjacency adj = compute_face_adjacency(surface);
  std::vector<double> area_m(n_labels, 0), area_w(n_labels, 0);
  for (std::size_t f = 0; f < surface.n_faces(); ++f)
  {
    area_m[face_label[f]] += face_area(surface, f);
  }
  std::vector<std::uint8_t> degenerate(n_labels, 0);
  for (int l = 0; l < n_labels; ++l)
  {
    if (area_m[l] <= 0)
    {
      continue;
    }
    if (piece_of_label[l] >= 0)
    {
      area_w[l] = surface_area(pieces[piece_of_label[l]].mesh);
    }
    if (area_w[l] < P.degenerate_area_ratio * area_m[l])
    {
      degenerate[l] = 1;
      ++R.n_empty_pieces;
      R.validation.messages.push_back("piece " + std::to_string(l) + " degenerate (remesh area " +
        std::to_string(area_w[l]) + " of " + std::to_string(area_m[l]) +
        "), merged into a neighbour");
    }
  }
  std::vector<std::uint32_t> labels(face_label.begin(), face_label.end());
  if (R.n_empty_pieces > 0)
  {
    labels = merge_degenerate(surface, adj, labels, degenerate);
  }
  const SegmentBoundaries sb = compute_segment_boundaries(surface, adj, labels);

  // Topology of each (merged) piece M_i, once: its remesh keeps at most M_i's number of
  // components, and the piece checks below compare loops and components.
  std::vector<TopologyReport> m_topology(n_labels);
  {
    const std::vector<int> merged(labels.begin(), labels.end());
    const std::vector<SubMesh> ms = split_by_label(surface, merged, n_labels);
    for (int l = 0; l < n_labels; ++l)
    {
      if (ms[l].mesh.n_faces() > 0)
      {
        m_topology[l] = analyse_topology(ms[l].mesh);
      }
    }
  }
  Assembly A;
  for (int l = 0; l < n_labels; ++l)
  {
    if (piece_of_label[l] >= 0 && !degenerate[l])
    {
      std::size_t dropped = 0;
      const TriangleMesh w = keep_largest_components(pieces[piece_of_label[l]].mesh,
        std::max<std::size_t>(1, m_topology[l].n_components),
        dropped);
      if (dropped > 0)
      {
        R.validation.messages.push_back("piece " + std::to_string(l) + ": " +
          std::to_string(dropped) + " stray component(s) of its remesh dropped (M_i has " +
          std::to_string(m_topology[l].n_components) + ")");
      }
      R.n_bowties_split += append_piece(
        A, w, l, P.split_bowties, R.n_nonmanifold_piece_edges, R.n_reoriented_piece_faces);
    }
  }
  Boundaries B = boundary_loops(A);
  label_boundary(B, A, surface, sb);
  {
    std::vector<std::size_t> w_loops(n_labels, 0);
    for (int l : B.loop_piece)
    {
      ++w_loops[l];
    }
    for (int l = 0; l < n_labels; ++l)
    {
      PieceCheck c;
      c.label = l;
      c.degenerate = degenerate[l] != 0;
      if (!c.degenerate && m_topology[l].n_faces > 0)
      {
        const TopologyReport& tm = m_topology[l];
        c.m_loops = tm.n_boundary_loops;
        c.m_components = tm.n_components;
        c.w_loops = w_loops[l];
        if (piece_of_label[l] >= 0)
        {
          c.w_components = analyse_topology(pieces[piece_of_label[l]].mesh).n_components;
        }
        if (c.w_loops != c.m_loops || c.w_components != c.m_components)
        {
          ++R.n_piece_mismatches;
          R.validation.messages.push_back("piece " + std::to_string(l) + ": remesh has " +
            std::to_string(c.w_loops) + " loops / " + std::to_string(c.w_components) +
            " components, M_i has " + std::to_string(c.m_loops) + " / " +
            std::to_string(c.m_components));
        }
      }
      R.piece_checks.push_back(c);
    }
    // A remesh with more loops than M_i has spurious holes (TBP violations): fill its
    // smallest extra loops (at most 12 vertices each) before matching, so that they
    // neither attract connectors nor split the loop along a closed arc.
    std::unordered_set<std::uint64_t> edges;
    for (const Triangle& t : A.triangles)
    {
      for (int k = 0; k < 3; ++k)
      {
        edges.insert(ukey(t[k], t[(k + 1) % 3]));
      }
    }
    auto exists = [&](std::uint32_t u, std::uint32_t v) { return edges.count(ukey(u, v)) > 0; };
    bool filled = false;
    for (const PieceCheck& c : R.piece_checks)
    {
      if (c.degenerate || c.w_loops <= c.m_loops)
      {
        continue;
      }
      std::vector<std::pair<std::size_t, std::size_t>> by_size;
      for (std::size_t li = 0; li < B.loops.size(); ++li)
      {
        if (B.loop_piece[li] == c.label)
        {
          by_size.emplace_back(B.loops[li].size(), li);
        }
      }
      std::sort(by_size.begin(), by_size.end());
      for (std::size_t k = 0; k < c.w_loops - c.m_loops && by_size[k].first <= 12; ++k)
      {
        const auto& loop = B.loops[by_size[k].second];
        const std::vector<std::uint32_t> rev(loop.rbegin(), loop.rend());
        for (const Triangle& t : triangulate_polygon(A.points, rev, P.gamma, exists))
        {
          for (int e = 0; e < 3; ++e)
          {
            edges.insert(ukey(t[e], t[(e + 1) % 3]));
          }
          A.triangles.push_back(t);
          A.face_label.push_back(c.label);
          A.face_kind.push_back(StitchFaceKind::Fallback);
          filled = true;
        }
        ++R.n_prefilled_holes;
      }
    }
    if (filled)
    {
      B = boundary_loops(A);
      label_boundary(B, A, surface, sb);
    }
  }
  const std::vector<JunctionWedges> jws = junction_wedges(surface, adj, labels, sb);
  R.seconds_boundary = since(t_start);

  // Connectors.
  const auto t_conn = Clock::now();
  report_progress(P.progress, 0.2, "stitch: connectors");
  std::set<std::uint64_t> border_edges;
  std::vector<std::vector<Mark>> marks(B.loops.size());
  auto side_of = [&](std::uint32_t arc, int label)
  { return sb.arcs[arc].region_a == label ? 0 : 1; };
  auto is_real = [&](std::uint32_t arc)
  { return arc != kNone && sb.arcs[arc].region_b != kOutside; };
  std::vector<std::vector<std::uint32_t>> loop_arcs(B.loops.size());
  for (std::size_t li = 0; li < B.loops.size(); ++li)
  {
    for (std::uint32_t v : B.loops[li])
    {
      loop_arcs[li].push_back(B.arc_of[v]);
    }
    std::sort(loop_arcs[li].begin(), loop_arcs[li].end());
    loop_arcs[li].erase(
      std::unique(loop_arcs[li].begin(), loop_arcs[li].end()), loop_arcs[li].end());
  }
  auto loop_has_arc = [&](std::uint32_t li, std::uint32_t arc)
  { return std::binary_search(loop_arcs[li].begin(), loop_arcs[li].end(), arc); };
  for (std::size_t ji = 0; ji < jws.size(); ++ji)
  {
    std::vector<Wedge> ws;
    std::vector<std::vector<std::uint32_t>> cands;
    for (const Wedge& w : jws[ji].wedges)
    {
      std::vector<std::uint32_t> c;
      for (std::uint32_t arc : { w.arc_cw, w.arc_ccw })
      {
        if (arc == kNone)
        {
          continue;
        }
        const auto& av = B.arc_vertices[2 * arc + side_of(arc, w.label)];
        for (std::uint32_t v : av)
        {
          if (A.vertex_piece[v] == w.label)
          {
            c.push_back(v);
          }
        }
      }
      std::sort(c.begin(), c.end());
      c.erase(std::unique(c.begin(), c.end()), c.end());
      // Prefer loops that run along both arcs of the wedge (the loop turning around J):
      // a tiny spurious loop near J would cut the main loop inconsistently.
      if (w.arc_cw != kNone && w.arc_ccw != kNone && w.arc_cw != w.arc_ccw)
      {
        std::vector<std::uint32_t> both;
        for (std::uint32_t v : c)
        {
          if (loop_has_arc(B.loop_of[v], w.arc_cw) && loop_has_arc(B.loop_of[v], w.arc_ccw))
          {
            both.push_back(v);
          }
        }
        if (!both.empty())
        {
          c = std::move(both);
        }
      }
      if (!c.empty())
      {
        ws.push_back(w);
        cands.push_back(std::move(c));
      }
    }
    const std::size_t n = ws.size();
    if (n < 2 || (n == 2 && !jws[ji].on_border))
    {
      continue;
    }
    const bool border = jws[ji].on_border;
    const Vec3 J = sb.junctions[ji].position;
    std::size_t n_alpha = static_cast<std::size_t>(std::max(1, P.n_alpha));
    while (n > 2 &&
      std::pow(static_cast<double>(n_alpha), static_cast<double>(n - 1)) * P.n_first > 4096 &&
      n_alpha > 1)
    {
      --n_alpha;
    }
    double best = std::numeric_limits<double>::infinity();
    std::vector<std::uint32_t> best_poly;
    for (std::uint32_t p0 :
      nearest(A.points, cands[0], J, static_cast<std::size_t>(std::max(1, P.n_first))))
    {
      std::vector<std::vector<std::uint32_t>> near(n);
      near[0] = { p0 };
      for (std::size_t k = 1; k < n; ++k)
      {
        near[k] = nearest(A.points, cands[k], A.points[p0], n_alpha);
      }
      std::vector<std::size_t> idx(n, 0);
      while (true)
      {
        std::vector<std::uint32_t> poly(n);
        for (std::size_t k = 0; k < n; ++k)
        {
          poly[k] = near[k][idx[k]];
        }
        std::vector<std::uint32_t> sorted = poly;
        std::sort(sorted.begin(), sorted.end());
        if (std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end())
        {
          double c = 0;
          for (const Triangle& t : triangulate_polygon_min_cost(A.points, poly, P.gamma))
          {
            c += tri_cost(A.points[t[0]], A.points[t[1]], A.points[t[2]], P.gamma);
          }
          const std::size_t n_pairs = border ? n - 1 : n;
          for (std::size_t k = 0; k < n_pairs && c < best; ++k)
          {
            const std::size_t k1 = (k + 1) % n;
            if (ws[k].arc_ccw != ws[k1].arc_cw || !is_real(ws[k].arc_ccw))
            {
              continue;
            }
            const std::size_t len = static_cast<std::size_t>(P.n_beta) + 1;
            c += greedy_lookahead(A.points,
              walk(B, poly[k], len, false),
              walk(B, poly[k1], len, true),
              P.n_beta,
              P.gamma);
          }
          if (c < best)
          {
            best = c;
            best_poly = poly;
          }
        }
        std::size_t k = 1;
        while (k < n && ++idx[k] == near[k].size())
        {
          idx[k] = 0;
          ++k;
        }
        if (k >= n)
        {
          break;
        }
      }
    }
    if (best_poly.empty())
    {
      continue;
    }
    ++R.n_connectors;
    for (std::size_t k = 0; k < n; ++k)
    {
      const std::uint32_t v = best_poly[k];
      marks[B.loop_of[v]].push_back({ B.pos_in_loop[v], ws[k].arc_ccw, ws[k].arc_cw });
    }
    for (const Triangle& t : triangulate_polygon_min_cost(A.points, best_poly, P.gamma))
    {
      A.triangles.push_back(t);
      A.face_label.push_back(ws[0].label);
      A.face_kind.push_back(StitchFaceKind::Connector);
    }
    if (border)
    {
      border_edges.insert(ukey(best_poly[n - 1], best_poly[0]));
    }
  }
  R.seconds_connectors = since(t_conn);

  // Chains: each loop cut at its connector vertices.
  const auto t_zip = Clock::now();
  report_progress(P.progress, 0.4, "stitch: zippers");
  std::vector<std::string>& V0 = R.validation.messages;
  std::vector<std::vector<std::vector<std::uint32_t>>> chains(2 * sb.arcs.size()),
    cyclic(2 * sb.arcs.size());
  auto mark_border = [&](const std::vector<std::uint32_t>& ch, bool closed)
  {
    for (std::size_t i = 0; i + 1 < ch.size(); ++i)
    {
      border_edges.insert(ukey(ch[i], ch[i + 1]));
    }
    if (closed && ch.size() > 1)
    {
      border_edges.insert(ukey(ch.back(), ch.front()));
    }
  };
  for (std::size_t li = 0; li < B.loops.size(); ++li)
  {
    const auto& loop = B.loops[li];
    const int label = B.loop_piece[li];
    const std::size_t n = loop.size();
    auto& mk = marks[li];
    if (mk.empty())
    {
      std::map<std::uint32_t, std::size_t> votes;
      for (std::uint32_t v : loop)
      {
        ++votes[B.arc_of[v]];
      }
      std::uint32_t arc = kNone;
      std::size_t most = 0;
      for (const auto& [a, c] : votes)
      {
        if (c > most)
        {
          most = c;
          arc = a;
        }
      }
      if (arc == kNone)
      {
        ++R.n_unmatched_chains;
      }
      else if (!is_real(arc))
      {
        mark_border(loop, true);
      }
      else if (sb.arcs[arc].closed)
      {
        cyclic[2 * arc + side_of(arc, label)].push_back(loop);
      }
      else
      {
        ++R.n_unmatched_chains;
        V0.push_back("piece " + std::to_string(label) + ": loop of " + std::to_string(n) +
          " vertices along arc " + std::to_string(arc) + " (" +
          std::to_string(sb.arcs[arc].region_a) + "|" + std::to_string(sb.arcs[arc].region_b) +
          ") has no connector");
      }
      continue;
    }
    std::sort(mk.begin(), mk.end(), [](const Mark& a, const Mark& b) { return a.pos < b.pos; });
    for (std::size_t i = 0; i + 1 < mk.size(); ++i)
    {
      // Same vertex at two junctions: order them so that the empty chain between them is
      // consistent.
      if (mk[i].pos == mk[i + 1].pos && mk[i].arc_out != mk[i + 1].arc_in &&
        mk[i + 1].arc_out == mk[i].arc_in)
      {
        std::swap(mk[i], mk[i + 1]);
      }
    }
    bool consistent = true;
    for (std::size_t i = 0; i < mk.size(); ++i)
    {
      const Mark& a = mk[i];
      const Mark& b = mk[(i + 1) % mk.size()];
      std::vector<std::uint32_t> ch;
      std::size_t len = (b.pos + n - a.pos) % n;
      if (mk.size() == 1)
      {
        len = n;
      }
      for (std::size_t k = 0; k <= len; ++k)
      {
        ch.push_back(loop[(a.pos + k) % n]);
      }
      if (a.arc_out != b.arc_in || a.arc_out == kNone)
      {
        if (consistent)
        {
          V0.push_back("piece " + std::to_string(label) + ": loop of " + std::to_string(n) +
            " vertices, connector order contradicts the arcs (" + std::to_string(a.arc_out) +
            " then " + std::to_string(b.arc_in) + ")");
        }
        consistent = false;
        continue;
      }
      if (!is_real(a.arc_out))
      {
        mark_border(ch, false);
      }
      else
      {
        chains[2 * a.arc_out + side_of(a.arc_out, label)].push_back(std::move(ch));
      }
    }
    if (!consistent)
    {
      ++R.n_inconsistent_loops;
    }
  }
  for (std::size_t ai = 0; ai < sb.arcs.size(); ++ai)
  {
    if (!is_real(static_cast<std::uint32_t>(ai)))
    {
      continue;
    }
    const int la = sb.arcs[ai].region_a, lb = sb.arcs[ai].region_b;
    std::vector<Triangle> tris;
    if (sb.arcs[ai].closed)
    {
      const auto &ca = cyclic[2 * ai], &cb = cyclic[2 * ai + 1];
      if (ca.size() != 1 || cb.size() != 1)
      {
        R.n_unmatched_chains += ca.size() + cb.size();
        V0.push_back("closed arc " + std::to_string(ai) + " (" + std::to_string(la) + "|" +
          std::to_string(lb) + "): " + std::to_string(ca.size()) + " / " +
          std::to_string(cb.size()) + " loops");
        continue;
      }
      cyclic_zip(A.points, ca[0], cb[0], P, &tris);
      ++R.n_cyclic_strips;
    }
    else
    {
      const auto &ca = chains[2 * ai], &cb = chains[2 * ai + 1];
      if (ca.size() != 1 || cb.size() != 1)
      {
        R.n_unmatched_chains += ca.size() + cb.size();
        V0.push_back("arc " + std::to_string(ai) + " (" + std::to_string(la) + "|" +
          std::to_string(lb) + "): " + std::to_string(ca.size()) + " / " +
          std::to_string(cb.size()) + " chains");
        continue;
      }
      std::vector<std::uint32_t> rb(cb[0].rbegin(), cb[0].rend());
      zip_strip(A.points, ca[0], rb, P.gamma, P.zip, &tris);
      ++R.n_strips;
    }
    for (const Triangle& t : tris)
    {
      A.triangles.push_back(t);
      A.face_label.push_back(A.vertex_piece[t[2]] == la ? lb : la);
      A.face_kind.push_back(StitchFaceKind::Strip);
    }
  }
  R.seconds_zip = since(t_zip);

  // Fallback: fill every remaining gap that is not on the border of S.
  const auto t_fill = Clock::now();
  if (P.fill_remaining_holes)
  {
    report_progress(P.progress, 0.6, "stitch: fallback fill");
    fill_remaining_gaps(A, border_edges, P, R);
  }
  R.seconds_fill = since(t_fill);

  auto stitch_quality = [&](double& q, double& th)
  {
    q = 1;
    th = 60;
    for (std::size_t f = 0; f < A.triangles.size(); ++f)
    {
      if (A.face_kind[f] != StitchFaceKind::Piece)
      {
        const Triangle& t = A.triangles[f];
        q = std::min(q, triangle_quality(A.points[t[0]], A.points[t[1]], A.points[t[2]]));
        th = std::min(th, triangle_min_angle_deg(A.points[t[0]], A.points[t[1]], A.points[t[2]]));
      }
    }
  };
  stitch_quality(R.stitch_q_min_before_relax, R.stitch_theta_min_before_relax_deg);
  const auto t_relax = Clock::now();
  if (P.relax_iterations > 0)
  {
    report_progress(P.progress, 0.8, "stitch: relaxation");
    relax_stitch_vertices(A, surface, P.relax_iterations);
  }
  if (P.flip_edges)
  {
    R.n_collapses = collapse_needles(A, 5);
    R.n_flips = flip_stitch_edges(A, 10);
    if (R.n_flips + R.n_collapses > 0 && P.relax_iterations > 0)
    {
      relax_stitch_vertices(A, surface, P.relax_iterations);
    }
  }
  R.seconds_relax = since(t_relax);
  const auto t_fit = Clock::now();
  if (P.fit_to_surface && !A.triangles.empty())
  {
    report_progress(P.progress, 0.9, "stitch: surface fit");
    TriangleMesh fitted{ std::move(A.points), A.triangles };
    SurfaceFitParams fp;
    fp.threads = P.threads;
    R.fit = fit_to_surface(fitted, surface, fp);
    A.points = std::move(fitted.points);
    if (P.flip_edges)
    {
      R.n_flips += flip_stitch_edges(A, 10); // the fit can turn a triangle at a crease into a cap
    }
  }
  R.seconds_fit = since(t_fit);
  stitch_quality(R.stitch_q_min, R.stitch_theta_min_deg);

  // Validation.
  const auto t_val = Clock::now();
  R.mesh.points = std::move(A.points);
  R.mesh.triangles = std::move(A.triangles);
  R.face_label = std::move(A.face_label);
  R.face_kind = std::move(A.face_kind);
  R.vertex_piece = std::move(A.vertex_piece);
  validate_stitch(R, surface, B.n_broken_walks);
  R.seconds_validation = since(t_val);
  R.seconds = since(t_start);
  report_progress(P.progress, 1.0, "stitch: done");
  return R;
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
