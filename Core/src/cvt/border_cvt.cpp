// The seeds of border cells on S's border (DESIGN §22): the 1D CVT's count per chain, the
// choice of the seeds that go there, and Lloyd steps that keep them on it.
#include "cvt/border_cvt.h"

#include "kcvt/density.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace kcvt::detail
{

namespace
{

// A stretch of a cell's border along a chain, seen in one RVD polygon.
struct ContactRecord
{
  std::uint32_t seed;
  double length;
  double d2; // squared distance of its point nearest the seed
  ChainPosition foot;
};

// The record of the polygon edge p0 -> p1 on local edge k of facet f, when that edge is
// on a chain.
bool contact_of(const BorderChains& chains,
  const TriangleMesh& m,
  std::uint32_t f,
  int k,
  const Vec3& p0,
  const Vec3& p1,
  const Vec3& seed,
  ContactRecord& out)
{
  const Vec3& a = m.corner(f, k);
  const Vec3 d = m.corner(f, (k + 1) % 3) - a;
  const double l2 = dot(d, d);
  if (!(l2 > 0))
  {
    return false;
  }
  const double t0 = dot(p0 - a, d) / l2, t1 = dot(p1 - a, d) / l2;
  const Vec3 e = p1 - p0;
  const double e2 = dot(e, e);
  const double u = e2 > 0 ? std::clamp(dot(seed - p0, e) / e2, 0.0, 1.0) : 0.0;
  out.foot = chains.on_facet_edge(f, k, t0 + u * (t1 - t0));
  if (!out.foot.valid())
  {
    return false;
  }
  out.length = std::sqrt(e2);
  out.d2 = squared_distance(seed, p0 + u * e);
  return true;
}

// The fewest seeds chain c takes: three on a closed loop (a smaller one would lose it), one
// on a corner and on an open border chain, none on an open feature line (a cell that
// crosses it is put on it by snap_border_cells()).
std::size_t least_seeds(const BorderChains& chains, std::uint32_t c)
{
  if (chains.kind(c) == BorderChains::Kind::Corner)
  {
    return 1;
  }
  if (chains.closed(c))
  {
    return 3;
  }
  return chains.kind(c) == BorderChains::Kind::Border ? 1 : 0;
}

// Chain c's seed count n_c (select_border_seeds()): a corner holds one; a feature line's
// corner ends are seeds already, each taking half a spacing of its length.
std::vector<std::size_t> chain_counts(const RestrictedVoronoiDiagram& rvd,
  const BorderChains& chains,
  std::size_t n_seeds)
{
  const TriangleMesh& m = rvd.mesh();
  const std::vector<double>& rho = rvd.density();
  const double h0 = cvt_unit_spacing(m, rho, n_seeds);
  std::vector<std::size_t> n(chains.n_chains(), 0);
  std::size_t total = 0;
  for (std::uint32_t c = 0; c < chains.n_chains(); ++c)
  {
    const std::vector<std::uint32_t>& v = chains.vertices(c);
    double w = 0;
    for (std::size_t k = 0; k + 1 < v.size(); ++k)
    {
      w += distance(m.points[v[k]], m.points[v[k + 1]]) *
        (std::pow(rho[v[k]], 0.25) + std::pow(rho[v[k + 1]], 0.25)) / 2;
    }
    const double count = (h0 > 0 ? w / h0 : 0.0) - 0.5 * chains.corner_ends(c);
    n[c] = chains.kind(c) == BorderChains::Kind::Corner
      ? 1
      : std::max(
          least_seeds(chains, c), static_cast<std::size_t>(std::lround(std::max(count, 0.0))));
    total += n[c];
  }
  // A few seeds on a long border: keep some inside.
  if (n_seeds > 1 && total > n_seeds - 1)
  {
    for (std::uint32_t c = 0; c < chains.n_chains(); ++c)
    {
      n[c] = std::max(least_seeds(chains, c), n[c] * (n_seeds - 1) / total);
    }
  }
  return n;
}

// Two border seeds at one place would share a cell: a later one that nearly coincides with
// an earlier one of its chain moves half way to the next.
void separate_coincident(const BorderChains& chains,
  double min_gap,
  std::vector<Vec3>& seeds,
  std::vector<ChainPosition>& on_border)
{
  for (std::uint32_t c = 0; c < chains.n_chains(); ++c)
  {
    std::vector<std::pair<double, std::size_t>> order;
    for (std::size_t i = 0; i < seeds.size(); ++i)
    {
      if (on_border[i].chain == c)
      {
        order.push_back({ on_border[i].s, i });
      }
    }
    std::sort(order.begin(), order.end());
    const double L = chains.length(c);
    for (std::size_t k = 1; k < order.size(); ++k)
    {
      if (order[k].first - order[k - 1].first < min_gap)
      {
        const double next = k + 1 < order.size() ? order[k + 1].first
          : chains.closed(c)                     ? order[0].first + L
                                                 : L;
        ChainPosition& p = on_border[order[k].second];
        p = chains.moved(p, 0.5 * (next - p.s));
        order[k].first = p.s;
        seeds[order[k].second] = chains.point(p);
      }
    }
    const std::size_t n = order.size();
    if (chains.closed(c) && n > 2 && order[0].first + L - order[n - 1].first < min_gap)
    { // across the loop's start: the last one moves half way back to the one before
      ChainPosition& p = on_border[order[n - 1].second];
      p = chains.moved(p, -0.5 * (p.s - order[n - 2].first));
      seeds[order[n - 1].second] = chains.point(p);
    }
  }
}

// Adds \p n seeds on chain c, each in the widest gap between its border seeds (for an open
// chain the stretches to its ends count as gaps), at the gap's middle.
void fill_gaps(const BorderChains& chains,
  std::uint32_t c,
  std::size_t n,
  std::vector<Vec3>& seeds,
  std::vector<ChainPosition>& on_border)
{
  const double L = chains.length(c);
  for (std::size_t added = 0; added < n; ++added)
  {
    std::vector<double> s;
    for (const ChainPosition& p : on_border)
    {
      if (p.chain == c)
      {
        s.push_back(p.s);
      }
    }
    std::sort(s.begin(), s.end());
    double at = 0.5 * L, widest = -1;
    const auto gap = [&](double width, double middle)
    {
      if (width > widest)
      {
        widest = width;
        at = middle;
      }
    };
    if (s.empty())
    {
      gap(L, 0.5 * L);
    }
    for (std::size_t k = 0; k + 1 < s.size(); ++k)
    {
      gap(s[k + 1] - s[k], 0.5 * (s[k] + s[k + 1]));
    }
    if (!s.empty() && chains.closed(c))
    {
      gap(s.front() + L - s.back(), 0.5 * (s.back() + s.front() + L));
    }
    else if (!s.empty())
    { // a stretch to an end is half a gap: its seed would sit at its middle
      gap(2 * s.front(), 0.5 * s.front());
      gap(2 * (L - s.back()), 0.5 * (s.back() + L));
    }
    const ChainPosition p = chains.moved({ c, 0.0 }, at);
    on_border.push_back(p);
    seeds.push_back(chains.point(p));
  }
}

// Removes, for each seed added at the end (from first_added on), the free seed nearest to it.
void remove_nearest_free(std::size_t first_added,
  std::vector<Vec3>& seeds,
  std::vector<ChainPosition>& on_border)
{
  std::vector<std::uint8_t> removed(first_added, 0);
  for (std::size_t a = first_added; a < seeds.size(); ++a)
  {
    std::size_t best = kNone;
    double best_d2 = 0;
    for (std::size_t i = 0; i < first_added; ++i)
    {
      const double d2 = squared_distance(seeds[i], seeds[a]);
      if (!removed[i] && !on_border[i].valid() && (best == kNone || d2 < best_d2))
      {
        best = i;
        best_d2 = d2;
      }
    }
    if (best != kNone)
    {
      removed[best] = 1;
    }
  }
  std::size_t w = 0;
  for (std::size_t i = 0; i < seeds.size(); ++i)
  {
    if (i >= first_added || !removed[i])
    {
      seeds[w] = seeds[i];
      on_border[w] = on_border[i];
      ++w;
    }
  }
  seeds.resize(w);
  on_border.resize(w);
}

void put_on_border(const BorderChains& chains,
  std::size_t i,
  const ChainPosition& p,
  std::vector<Vec3>& seeds,
  std::vector<ChainPosition>& on_border)
{
  on_border[i] = p;
  seeds[i] = chains.point(p);
}

double mean_spacing(const RestrictedVoronoiDiagram& rvd, std::size_t n_seeds)
{
  return std::sqrt(
    surface_area(rvd.mesh()) / static_cast<double>(std::max<std::size_t>(n_seeds, 1)));
}

} // namespace

BorderContacts border_contacts(const RestrictedVoronoiDiagram& rvd,
  const BorderChains& chains,
  int threads)
{
  const TriangleMesh& m = rvd.mesh();
  const std::vector<Vec3>& seeds = rvd.seeds();
  std::vector<std::vector<ContactRecord>> chunks(rvd.n_chunks());
  rvd.for_each_polygon(
    [&](std::size_t chunk, const RVDPolygon& P)
    {
      for (int k = 0; k < P.size; ++k)
      {
        const RVDVertex& v = P.vertices[k];
        ContactRecord r;
        r.seed = P.seed;
        // A polygon edge on a facet edge of a chain: S's border, or a feature line (then
        // the cells on both sides see it).
        if (v.facet_edge >= 0 && v.adj_seed == kNone &&
          contact_of(chains,
            m,
            P.facet,
            v.facet_edge,
            v.point,
            P.vertices[(k + 1) % P.size].point,
            seeds[P.seed],
            r))
        {
          chunks[chunk].push_back(r);
        }
      }
    },
    threads);
  BorderContacts out;
  out.length.assign(seeds.size(), 0.0);
  out.foot.assign(seeds.size(), ChainPosition{});
  std::vector<double> best(seeds.size(), 0.0);
  for (const std::vector<ContactRecord>& chunk : chunks) // in chunk order: deterministic
  {
    for (const ContactRecord& r : chunk)
    {
      out.length[r.seed] += r.length;
      if (!out.foot[r.seed].valid() || r.d2 < best[r.seed])
      {
        out.foot[r.seed] = r.foot;
        best[r.seed] = r.d2;
      }
    }
  }
  return out;
}

std::vector<ChainPosition> locate_seeds(const BorderChains& chains, const std::vector<Vec3>& seeds)
{
  std::vector<ChainPosition> at(seeds.size());
  const double tol = kOnBorderTolerance * chains.diagonal();
  for (std::size_t i = 0; i < seeds.size() && !chains.empty(); ++i)
  {
    at[i] = chains.locate(seeds[i], tol);
  }
  return at;
}

std::size_t select_border_seeds(const RestrictedVoronoiDiagram& rvd,
  const BorderChains& chains,
  std::vector<Vec3>& seeds,
  std::vector<ChainPosition>& on_border,
  int threads)
{
  const std::vector<std::size_t> want = chain_counts(rvd, chains, seeds.size());
  const BorderContacts contacts = border_contacts(rvd, chains, threads);
  std::vector<std::size_t> have(chains.n_chains(), 0);
  for (const ChainPosition& p : on_border)
  {
    if (p.valid())
    {
      ++have[p.chain];
    }
  }
  // Candidates per chain, the longest arcs first (then the lowest index).
  std::vector<std::size_t> order(seeds.size());
  std::iota(order.begin(), order.end(), std::size_t{ 0 });
  std::stable_sort(order.begin(),
    order.end(),
    [&](std::size_t a, std::size_t b) { return contacts.length[a] > contacts.length[b]; });
  std::size_t n = 0;
  for (std::size_t i : order)
  {
    const ChainPosition& foot = contacts.foot[i];
    if (on_border[i].valid() || !foot.valid() || have[foot.chain] >= want[foot.chain])
    {
      continue;
    }
    put_on_border(chains, i, foot, seeds, on_border);
    ++have[foot.chain];
    ++n;
  }
  const std::size_t first_added = seeds.size();
  for (std::uint32_t c = 0; c < chains.n_chains(); ++c)
  {
    if (have[c] < want[c])
    {
      fill_gaps(chains, c, want[c] - have[c], seeds, on_border);
      n += want[c] - have[c];
    }
  }
  remove_nearest_free(first_added, seeds, on_border);
  separate_coincident(chains, 0.05 * mean_spacing(rvd, seeds.size()), seeds, on_border);
  return n;
}

std::size_t snap_border_cells(const RestrictedVoronoiDiagram& rvd,
  const BorderChains& chains,
  std::vector<Vec3>& seeds,
  std::vector<ChainPosition>& on_border,
  int threads)
{
  const BorderContacts contacts = border_contacts(rvd, chains, threads);
  std::size_t n = 0;
  for (std::size_t i = 0; i < seeds.size(); ++i)
  {
    if (!on_border[i].valid() && contacts.foot[i].valid() && contacts.length[i] > 0)
    {
      put_on_border(chains, i, contacts.foot[i], seeds, on_border);
      ++n;
    }
  }
  if (n > 0)
  {
    separate_coincident(chains, 0.05 * mean_spacing(rvd, seeds.size()), seeds, on_border);
  }
  return n;
}

void constrained_lloyd(RestrictedVoronoiDiagram& rvd,
  const BorderChains* chains,
  std::vector<Vec3>& seeds,
  std::vector<ChainPosition>& on_border,
  int iterations,
  bool exact,
  int threads,
  CVTHistory* history,
  const ProgressCallback& progress)
{
  RVDIntegrals I;
  for (int it = 0; it < iterations; ++it)
  {
    report_progress(progress, double(it) / iterations, "cvt: Lloyd");
    rvd.set_seeds(seeds, threads);
    rvd.integrate(I, exact, threads);
    if (history)
    {
      history->energy.push_back(I.energy);
      history->gradient_norm.push_back(I.gradient_norm());
      history->stage.push_back(0);
      ++history->n_evaluations;
    }
    for (std::size_t i = 0; i < seeds.size(); ++i)
    {
      if (!(I.mass[i] > 0))
      {
        continue;
      }
      const Vec3 c = I.moment[i] / I.mass[i];
      if (chains && on_border[i].valid())
      {
        const double window = 2.0 * distance(c, seeds[i]);
        put_on_border(*chains, i, chains->closest_near(on_border[i], c, window), seeds, on_border);
      }
      else
      {
        seeds[i] = c;
      }
    }
  }
}

} // namespace kcvt::detail
