#include "kcvt/rvd.h"

#include "cvt/rvd_impl.h"
#include "kcvt/errors.h"
#include "kcvt/parallel.h"
#include "kcvt/topology.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace kcvt
{

double RVDIntegrals::gradient_norm() const
{
  double s = 0;
  for (const Vec3& g : gradient)
  {
    s += squared_norm(g);
  }
  return std::sqrt(s);
}

using detail::ClipPolygon;
using detail::ClipResult;
using detail::Entry;
using detail::Scratch;

// inline: the hot path must not go through the PLT of the shared library (an out-of-line
// member with external linkage is interposable under -fPIC and is never inlined).
inline const ClipPolygon* RestrictedVoronoiDiagram::Impl::clip_cell(std::uint32_t i,
  bool check_sr,
  Scratch& S) const
{
  const Vec3 xi = seeds[i];
  ClipPolygon* cur = &S.buf[0];
  ClipPolygon* other = &S.buf[1];
  cur->n = S.facet.n;
  for (int v = 0; v < S.facet.n; ++v)
  {
    cur->v[v] = S.facet.v[v];
    cur->v[v].point -= xi;
  }
  double r2 = detail::max_squared_radius(*cur);
  // Clips the cell by the bisector of seed j (at squared distance d2); false when the cell
  // is gone (clipped away, or j is a duplicate of i with a lower index, which owns it).
  auto clip_by = [&](std::uint32_t j, double d2)
  {
    if (d2 == 0)
    {
      return j > i;
    }
    const ClipResult r = detail::clip_by_bisector(*cur, *other, seeds[j] - xi, j, S.s);
    if (r == ClipResult::clipped)
    {
      std::swap(cur, other);
      r2 = detail::max_squared_radius(*cur);
    }
    return r != ClipResult::empty;
  };
  const std::size_t base = static_cast<std::size_t>(i) * k;
  const std::uint32_t cnt = nbr_n[i];
  bool done = false;
  for (std::uint32_t t = 0; t < cnt; ++t)
  {
    const double d2 = nbr_d2[base + t];
    if (d2 > detail::kSecurityRadiusFactor * r2)
    {
      done = true;
      break;
    }
    const std::uint32_t j = nbr[base + t];
    if (!clip_by(j, d2))
    {
      return nullptr;
    }
  }
  if (!done && check_sr && cnt + 1 < seeds.size())
  {
    // Security radius not reached with the cached neighbours: every seed that can still
    // clip lies within sqrt(4.1) R of x_i (geogram enlarges k; one radius query is exact).
    const double q[3] = { xi.x, xi.y, xi.z };
    const double last = cnt > 0 ? nbr_d2[base + cnt - 1] : 0.0;
    S.radius_hits.clear();
    tree->radiusSearch(q,
      detail::kSecurityRadiusFactor * r2,
      S.radius_hits,
      nanoflann::SearchParams(32, 0, true)); // (checks: ignored, eps = 0, sorted)
    for (const auto& h : S.radius_hits)
    {
      const std::uint32_t j = h.first;
      const double d2 = h.second;
      if (j == i || d2 < last)
      {
        continue;
      }
      if (d2 == last &&
        std::find(nbr.begin() + base, nbr.begin() + base + cnt, j) != nbr.begin() + base + cnt)
      {
        continue;
      }
      if (d2 > detail::kSecurityRadiusFactor * r2)
      {
        break;
      }
      if (!clip_by(j, d2))
      {
        return nullptr;
      }
    }
  }
  return cur;
}

// compute_surfacic_with_seeds_priority restricted to the facets [b, e) of one chunk:
// facets propagate their seeds to their neighbours, and within a facet the seeds propagate
// over the bisector edges (DESIGN §5.3).
template <class Action>
void RestrictedVoronoiDiagram::Impl::traverse_chunk(std::size_t b,
  std::size_t e,
  bool check_sr,
  Scratch& S,
  Action& act) const
{
  for (std::size_t f0 = b; f0 < e; ++f0)
  {
    if (S.facet_mark[f0 - b])
    {
      continue;
    }
    S.facet_mark[f0 - b] = 1;
    S.facet_stack.clear();
    S.facet_stack.emplace_back(static_cast<std::uint32_t>(f0), kNone);
    while (!S.facet_stack.empty())
    {
      const std::uint32_t f = S.facet_stack.back().first;
      std::uint32_t s0 = S.facet_stack.back().second;
      S.facet_stack.pop_back();
      if (s0 == kNone)
      {
        s0 = nearest(centroid[f]);
      }
      // The facet as a polygon: corner k starts edge k.
      S.facet.n = 3;
      for (int c = 0; c < 3; ++c)
      {
        RVDVertex& v = S.facet.v[c];
        v.point = corner[3 * f + c];
        v.rho = corner_rho[3 * f + c];
        v.adj_seed = kNone;
        v.adj_facet = adj_orig[3 * f + c];
        v.facet_edge = c;
        v.on_edge = -1;
        v.bisectors[0] = v.bisectors[1] = kNone;
      }
      const std::uint64_t gen = ++S.seed_gen;
      S.seed_stamp[s0] = gen;
      S.seed_stack.clear();
      S.seed_stack.push_back(s0);
      bool restarted = false;
      bool any = false;
      while (!S.seed_stack.empty())
      {
        const std::uint32_t i = S.seed_stack.back();
        S.seed_stack.pop_back();
        const ClipPolygon* P = clip_cell(i, check_sr, S);
        if (P == nullptr)
        {
          if (!any && !restarted && S.seed_stack.empty())
          {
            // The inherited seed misses this facet (a degenerate touch): restart from the
            // seeds nearest to the centroid and to the corners, whose cells contain those
            // points (several, in case a point sits exactly on a bisector).
            restarted = true;
            const Vec3 probes[4] = {
              centroid[f], corner[3 * f], corner[3 * f + 1], corner[3 * f + 2]
            };
            for (const Vec3& q : probes)
            {
              const std::uint32_t s1 = nearest(q);
              if (S.seed_stamp[s1] != gen)
              {
                S.seed_stamp[s1] = gen;
                S.seed_stack.push_back(s1);
              }
            }
          }
          continue;
        }
        any = true;
        act(i, f, *P);
        for (int v = 0; v < P->n; ++v)
        {
          const RVDVertex& pv = P->v[v];
          if (pv.adj_seed != kNone)
          {
            if (S.seed_stamp[pv.adj_seed] != gen)
            {
              S.seed_stamp[pv.adj_seed] = gen;
              S.seed_stack.push_back(pv.adj_seed);
            }
          }
          else if (pv.facet_edge >= 0)
          {
            const std::uint32_t g = adj_int[3 * f + pv.facet_edge];
            if (g != kNone && g >= b && g < e && !S.facet_mark[g - b])
            {
              S.facet_mark[g - b] = 1;
              S.facet_stack.emplace_back(g, i);
            }
          }
        }
      }
    }
  }
}

void RestrictedVoronoiDiagram::integrate(RVDIntegrals& out, bool check_sr, int threads) const
{
  const Impl& I = *impl_;
  if (!I.tree)
  {
    throw InvalidInput("restricted Voronoi diagram: set_seeds() was not called");
  }
  const std::size_t n = I.seeds.size();
  const std::size_t nc = n_chunks();
  std::vector<std::vector<Entry>> per_chunk(nc);
  parallel_chunks(I.nf,
    I.grain,
    threads,
    [&](std::size_t c, std::size_t b, std::size_t e)
    {
      Scratch& S = I.scratch.local();
      S.prepare(n, I.grain);
      const std::uint64_t sg = ++S.slot_gen;
      std::vector<Entry>& entries = per_chunk[c];
      auto act = [&](std::uint32_t i, std::uint32_t, const ClipPolygon& P)
      {
        if (S.slot_stamp[i] != sg)
        {
          S.slot_stamp[i] = sg;
          S.slot[i] = static_cast<std::uint32_t>(entries.size());
          entries.push_back(Entry{ i, 0.0, Vec3{}, 0.0 });
        }
        Entry& en = entries[S.slot[i]];
        detail::integrate_polygon(P, en.mass, en.mloc, en.energy);
      };
      I.traverse_chunk(b, e, check_sr, S, act);
    });
  // Deterministic reduction in chunk order.
  out.mass.assign(n, 0.0);
  out.moment.assign(n, Vec3{});
  out.gradient.assign(n, Vec3{});
  out.cell_energy.assign(n, 0.0);
  std::vector<Vec3> mloc(n);
  for (const auto& entries : per_chunk)
  {
    for (const Entry& en : entries)
    {
      out.mass[en.seed] += en.mass;
      mloc[en.seed] += en.mloc;
      out.cell_energy[en.seed] += en.energy;
    }
  }
  out.energy = 0;
  out.total_mass = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    out.moment[i] = out.mass[i] * I.seeds[i] + mloc[i];
    out.gradient[i] = -2.0 * mloc[i]; // 2 (m_i x_i - M_i)
    out.energy += out.cell_energy[i];
    out.total_mass += out.mass[i];
  }
}

RVDIntegrals RestrictedVoronoiDiagram::integrate(bool check_sr, int threads) const
{
  RVDIntegrals r;
  integrate(r, check_sr, threads);
  return r;
}

void RestrictedVoronoiDiagram::for_each_polygon(const RVDPolygonVisitor& visitor, int threads) const
{
  const Impl& I = *impl_;
  if (!I.tree)
  {
    throw InvalidInput("restricted Voronoi diagram: set_seeds() was not called");
  }
  const std::size_t n = I.seeds.size();
  parallel_chunks(I.nf,
    I.grain,
    threads,
    [&](std::size_t c, std::size_t b, std::size_t e)
    {
      Scratch& S = I.scratch.local();
      S.prepare(n, I.grain);
      auto act = [&](std::uint32_t i, std::uint32_t f, const ClipPolygon& P)
      {
        const Vec3 xi = I.seeds[i];
        S.global.reserve(P.n, 0);
        for (int v = 0; v < P.n; ++v)
        {
          S.global[v] = P.v[v];
          S.global[v].point += xi;
        }
        RVDPolygon poly;
        poly.seed = i;
        poly.facet = I.original[f];
        poly.vertices = S.global.data();
        poly.size = P.n;
        visitor(c, poly);
      };
      I.traverse_chunk(b, e, true, S, act);
    });
}

} // namespace kcvt
