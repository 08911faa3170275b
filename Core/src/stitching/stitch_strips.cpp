// Stitcher, the strips (DESIGN §8.3-8.4): every boundary loop cut into chains at its
// connector vertices, each chain filed under its arc, then the two chains of every open arc
// zipped by a strip and the two loops of every closed arc by a cyclic zipper.
#include "stitching/stitch_detail.h"
#include "util/edge_key.h"

#include <algorithm>
#include <map>
#include <string>

namespace kcvt::stitch_detail
{

namespace
{

//! Marks the edges of chain \p ch (and its closing edge if \p closed) as border of S.
void mark_border(std::set<std::uint64_t>& border_edges,
  const std::vector<std::uint32_t>& ch,
  bool closed)
{
  for (std::size_t i = 0; i + 1 < ch.size(); ++i)
  {
    border_edges.insert(detail::edge_key(ch[i], ch[i + 1]));
  }
  if (closed && ch.size() > 1)
  {
    border_edges.insert(detail::edge_key(ch.back(), ch.front()));
  }
}

//! A loop with no connector: it goes whole to the border of S or to its closed arc (the arc
//! most of its vertices are labelled with); otherwise it is unmatched.
void file_unmarked_loop(StitchState& s, std::size_t li)
{
  const SegmentBoundaries& sb = s.segments;
  const auto& loop = s.boundaries.loops[li];
  const int label = s.boundaries.loop_piece[li];
  std::map<std::uint32_t, std::size_t> votes;
  for (std::uint32_t v : loop)
  {
    ++votes[s.boundaries.arc_of[v]];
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
    ++s.result.n_unmatched_chains;
  }
  else if (!is_interior_arc(sb, arc))
  {
    mark_border(s.border_edges, loop, true);
  }
  else if (sb.arcs[arc].closed)
  {
    s.cyclic[2 * arc + arc_side(sb, arc, label)].push_back(loop);
  }
  else
  {
    ++s.result.n_unmatched_chains;
    s.result.validation.messages.push_back("piece " + std::to_string(label) + ": loop of " +
      std::to_string(loop.size()) + " vertices along arc " + std::to_string(arc) + " (" +
      std::to_string(sb.arcs[arc].region_a) + "|" + std::to_string(sb.arcs[arc].region_b) +
      ") has no connector");
  }
}

//! Sorts the marks of a loop by position; two marks on the same vertex (two junctions) are
//! ordered so that the empty chain between them is consistent.
void sort_marks(std::vector<ConnectorMark>& mk)
{
  std::sort(mk.begin(),
    mk.end(),
    [](const ConnectorMark& a, const ConnectorMark& b) { return a.pos < b.pos; });
  for (std::size_t i = 0; i + 1 < mk.size(); ++i)
  {
    if (mk[i].pos == mk[i + 1].pos && mk[i].arc_out != mk[i + 1].arc_in &&
      mk[i + 1].arc_out == mk[i].arc_in)
    {
      std::swap(mk[i], mk[i + 1]);
    }
  }
}

//! Cuts a loop with connector marks into the chains between consecutive marks, each filed
//! under the arc it runs along (or marked as border of S).
void cut_marked_loop(StitchState& s, std::size_t li)
{
  const auto& loop = s.boundaries.loops[li];
  const int label = s.boundaries.loop_piece[li];
  const std::size_t n = loop.size();
  std::vector<ConnectorMark>& mk = s.marks[li];
  sort_marks(mk);
  bool consistent = true;
  for (std::size_t i = 0; i < mk.size(); ++i)
  {
    const ConnectorMark& a = mk[i];
    const ConnectorMark& b = mk[(i + 1) % mk.size()];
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
        s.result.validation.messages.push_back("piece " + std::to_string(label) + ": loop of " +
          std::to_string(n) + " vertices, connector order contradicts the arcs (" +
          std::to_string(a.arc_out) + " then " + std::to_string(b.arc_in) + ")");
      }
      consistent = false;
      continue;
    }
    if (!is_interior_arc(s.segments, a.arc_out))
    {
      mark_border(s.border_edges, ch, false);
    }
    else
    {
      s.chains[2 * a.arc_out + arc_side(s.segments, a.arc_out, label)].push_back(std::move(ch));
    }
  }
  if (!consistent)
  {
    ++s.result.n_inconsistent_loops;
  }
}

//! The strip (or cyclic zipper) of interior arc \p ai into \p tris; false (reported) when
//! the arc does not have exactly one chain (loop) on each side.
bool zip_arc(StitchState& s, std::size_t ai, std::vector<Triangle>& tris)
{
  const Arc& arc = s.segments.arcs[ai];
  const ChainsPerArcSide& sides = arc.closed ? s.cyclic : s.chains;
  const auto &ca = sides[2 * ai], &cb = sides[2 * ai + 1];
  if (ca.size() != 1 || cb.size() != 1)
  {
    s.result.n_unmatched_chains += ca.size() + cb.size();
    s.result.validation.messages.push_back((arc.closed ? "closed arc " : "arc ") +
      std::to_string(ai) + " (" + std::to_string(arc.region_a) + "|" +
      std::to_string(arc.region_b) + "): " + std::to_string(ca.size()) + " / " +
      std::to_string(cb.size()) + (arc.closed ? " loops" : " chains"));
    return false;
  }
  if (arc.closed)
  {
    cyclic_zip(s.assembly.points, ca[0], cb[0], s.params, &tris);
    ++s.result.n_cyclic_strips;
  }
  else
  {
    std::vector<std::uint32_t> rb(cb[0].rbegin(), cb[0].rend());
    zip_strip(s.assembly.points, ca[0], rb, s.params.gamma, s.params.zip, &tris);
    ++s.result.n_strips;
  }
  return true;
}

} // namespace

void cut_loops_into_chains(StitchState& s)
{
  report_progress(s.params.progress, 0.4, "stitch: zippers");
  s.chains.assign(2 * s.segments.arcs.size(), {});
  s.cyclic.assign(2 * s.segments.arcs.size(), {});
  for (std::size_t li = 0; li < s.boundaries.loops.size(); ++li)
  {
    if (s.marks[li].empty())
    {
      file_unmarked_loop(s, li);
    }
    else
    {
      cut_marked_loop(s, li);
    }
  }
}

void zip_arcs(StitchState& s)
{
  const SegmentBoundaries& sb = s.segments;
  for (std::size_t ai = 0; ai < sb.arcs.size(); ++ai)
  {
    if (!is_interior_arc(sb, static_cast<std::uint32_t>(ai)))
    {
      continue;
    }
    std::vector<Triangle> tris;
    if (!zip_arc(s, ai, tris))
    {
      continue;
    }
    const int la = sb.arcs[ai].region_a, lb = sb.arcs[ai].region_b;
    for (const Triangle& t : tris)
    {
      s.assembly.add_face(t, s.assembly.vertex_piece[t[2]] == la ? lb : la, StitchFaceKind::Strip);
    }
  }
}

} // namespace kcvt::stitch_detail
