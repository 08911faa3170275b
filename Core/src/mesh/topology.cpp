#include "kcvt/topology.h"

#include "kcvt/errors.h"
#include "mesh/half_edges.h"
#include "util/edge_key.h"
#include "util/union_find.h"

#include <algorithm>
#include <array>
#include <sstream>
#include <vector>

namespace kcvt
{

namespace
{
// The degenerate-face rule of half_edges.h: area at most this times the longest squared
// edge.
constexpr double kDegenerateAreaRatio = 1e-12;
} // namespace

namespace detail
{

bool is_degenerate_face(const TriangleMesh& mesh, std::size_t f)
{
  const Triangle& t = mesh.triangles[f];
  if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
  {
    return true;
  }
  double longest = 0;
  for (int k = 0; k < 3; ++k)
  {
    longest = std::max(longest, squared_distance(mesh.corner(f, k), mesh.corner(f, (k + 1) % 3)));
  }
  return !(face_area(mesh, f) > kDegenerateAreaRatio * longest);
}

std::vector<HalfEdge> sorted_half_edges(const TriangleMesh& mesh)
{
  std::vector<HalfEdge> half;
  half.reserve(3 * mesh.n_faces());
  for (std::size_t f = 0; f < mesh.n_faces(); ++f)
  {
    const Triangle& t = mesh.triangles[f];
    for (int k = 0; k < 3; ++k)
    {
      const std::uint32_t a = t[k], b = t[(k + 1) % 3];
      if (a == b)
      {
        continue;
      }
      half.push_back({ std::min(a, b), std::max(a, b), static_cast<std::uint32_t>(f), a < b });
    }
  }
  sort_by_low_vertex(
    half,
    corner_bound(mesh.triangles),
    [](const HalfEdge& h) { return h.lo; },
    [](const HalfEdge& a, const HalfEdge& b) { return a < b; });
  return half;
}

} // namespace detail

double TopologyReport::genus() const
{
  return (2.0 * static_cast<double>(n_components) - static_cast<double>(n_boundary_loops) -
           static_cast<double>(euler_characteristic)) /
    2.0;
}

namespace
{

using detail::corner_bound;
using detail::HalfEdge;
using detail::same_edge;
using detail::sorted_half_edges;

// Counts the referenced vertices; returns which ones are.
std::vector<std::uint8_t> count_vertices(const TriangleMesh& mesh, TopologyReport& r)
{
  const std::size_t nv = mesh.n_vertices();
  std::vector<std::uint8_t> used(nv, 0);
  for (const Triangle& t : mesh.triangles)
  {
    used[t[0]] = used[t[1]] = used[t[2]] = 1;
  }
  for (std::size_t v = 0; v < nv; ++v)
  {
    r.n_vertices += used[v];
  }
  r.n_unreferenced_vertices = nv - r.n_vertices;
  return used;
}

void count_degenerate_and_duplicate_faces(const TriangleMesh& mesh, TopologyReport& r)
{
  const std::size_t nf = mesh.n_faces();
  std::vector<std::array<std::uint32_t, 4>> sorted_faces(nf);
  for (std::size_t f = 0; f < nf; ++f)
  {
    r.n_degenerate_faces += detail::is_degenerate_face(mesh, f) ? 1 : 0;
    std::array<std::uint32_t, 3> s = mesh.triangles[f];
    std::sort(s.begin(), s.end());
    sorted_faces[f] = { s[0], s[1], s[2], static_cast<std::uint32_t>(f) };
  }
  detail::sort_by_low_vertex(
    sorted_faces,
    corner_bound(mesh.triangles),
    [](const std::array<std::uint32_t, 4>& s) { return s[0]; },
    [](const std::array<std::uint32_t, 4>& a, const std::array<std::uint32_t, 4>& b)
    { return a < b; });
  for (std::size_t i = 1; i < nf; ++i)
  {
    const auto& a = sorted_faces[i - 1];
    const auto& b = sorted_faces[i];
    r.n_duplicate_faces += (a[0] == b[0] && a[1] == b[1] && a[2] == b[2]) ? 1 : 0;
  }
}

// The edge classification's state: boundary loops as vertex sets, orientation as a
// 2-colouring (node 2f = f as is, 2f+1 = f flipped).
struct EdgeSets
{
  EdgeSets(std::size_t nv, std::size_t nf)
    : boundary(nv)
    , orient(2 * nf)
    , on_boundary(nv, 0)
  {
  }
  detail::UnionFind boundary, orient;
  std::vector<std::uint8_t> on_boundary;
};

// The two faces of a manifold edge: consistent when they traverse it both ways.
void join_orientations(const HalfEdge& h0, const HalfEdge& h1, TopologyReport& r, EdgeSets& S)
{
  const std::uint32_t f = h0.face, g = h1.face;
  const bool opposite = h0.forward != h1.forward;
  if (!opposite)
  {
    r.consistently_oriented = false;
  }
  if (opposite)
  {
    S.orient.unite(2 * f, 2 * g);
    S.orient.unite(2 * f + 1, 2 * g + 1);
  }
  else
  {
    S.orient.unite(2 * f, 2 * g + 1);
    S.orient.unite(2 * f + 1, 2 * g);
  }
}

// Edges by their number of faces: boundary (1), manifold (2, orientation), non-manifold.
void classify_edges(const std::vector<HalfEdge>& half, TopologyReport& r, EdgeSets& S)
{
  for (std::size_t i = 0; i < half.size();)
  {
    std::size_t j = i + 1;
    while (j < half.size() && same_edge(half[j], half[i]))
    {
      ++j;
    }
    const std::size_t valence = j - i;
    ++r.n_edges;
    if (valence == 1)
    {
      ++r.n_boundary_edges;
      S.boundary.unite(half[i].lo, half[i].hi);
      S.on_boundary[half[i].lo] = S.on_boundary[half[i].hi] = 1;
    }
    else if (valence == 2)
    {
      join_orientations(half[i], half[i + 1], r, S);
    }
    else
    {
      ++r.n_nonmanifold_edges;
      for (std::size_t h = i; h < j; ++h)
      {
        r.error_face[half[h].face] = 1;
      }
    }
    i = j;
  }
}

void check_orientability(std::size_t nf, TopologyReport& r, EdgeSets& S)
{
  for (std::size_t f = 0; f < nf; ++f)
  {
    if (S.orient.find(2 * f) == S.orient.find(2 * f + 1))
    {
      r.orientable = false;
      break;
    }
  }
  if (!r.orientable)
  {
    r.consistently_oriented = false;
  }
}

void count_components_and_loops(const TriangleMesh& mesh,
  const std::vector<std::uint8_t>& used,
  EdgeSets& S,
  TopologyReport& r)
{
  const std::size_t nv = mesh.n_vertices();
  detail::UnionFind vertex_sets(nv);
  for (const Triangle& t : mesh.triangles)
  {
    vertex_sets.unite(t[0], t[1]);
    vertex_sets.unite(t[1], t[2]);
  }
  for (std::size_t v = 0; v < nv; ++v)
  {
    if (used[v] && vertex_sets.find(v) == v)
    {
      ++r.n_components;
    }
    if (S.on_boundary[v] && S.boundary.find(v) == v)
    {
      ++r.n_boundary_loops;
    }
  }
}

// Whether the faces around v form one fan (vertex_fans() gives every face fan 0), without
// vertex_fans()' allocations: \p spokes and \p parent are scratch reused from vertex to
// vertex. The faces are joined through their spokes (other corner, face) with a
// union-find of path halving over the few faces of a fan.
bool single_fan(const TriangleMesh& mesh,
  const VertexFaces& vf,
  std::size_t v,
  std::vector<std::pair<std::uint32_t, std::uint32_t>>& spokes,
  std::vector<std::uint32_t>& parent)
{
  const std::uint32_t b = vf.offsets[v], e = vf.offsets[v + 1];
  spokes.clear();
  parent.resize(e - b);
  for (std::uint32_t i = b; i < e; ++i)
  {
    parent[i - b] = i - b;
    for (std::uint32_t w : mesh.triangles[vf.faces[i]])
    {
      if (w != v)
      {
        spokes.push_back({ w, i - b });
      }
    }
  }
  std::sort(spokes.begin(), spokes.end());
  const auto root = [&](std::uint32_t x)
  {
    while (parent[x] != x)
    {
      parent[x] = parent[parent[x]];
      x = parent[x];
    }
    return x;
  };
  std::uint32_t n_sets = e - b;
  for (std::size_t s = 1; s < spokes.size(); ++s)
  {
    if (spokes[s].first == spokes[s - 1].first)
    {
      const std::uint32_t x = root(spokes[s].second), y = root(spokes[s - 1].second);
      if (x != y)
      {
        parent[std::max(x, y)] = std::min(x, y);
        --n_sets;
      }
    }
  }
  return n_sets == 1;
}

// Vertices whose faces form more than one fan; their faces are error faces.
void find_nonmanifold_vertices(const TriangleMesh& mesh, TopologyReport& r)
{
  const VertexFaces vf = compute_vertex_faces(mesh);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> spokes;
  std::vector<std::uint32_t> parent;
  for (std::size_t v = 0; v < mesh.n_vertices(); ++v)
  {
    const std::uint32_t b = vf.offsets[v], e = vf.offsets[v + 1];
    if (e - b < 2 || single_fan(mesh, vf, v, spokes, parent))
    {
      continue;
    }
    ++r.n_nonmanifold_vertices;
    for (std::uint32_t i = b; i < e; ++i)
    {
      r.error_face[vf.faces[i]] = 1;
    }
  }
}

} // namespace

std::vector<std::uint32_t> vertex_fans(const TriangleMesh& mesh,
  const VertexFaces& vf,
  std::size_t v)
{
  const std::uint32_t b = vf.offsets[v], e = vf.offsets[v + 1];
  detail::UnionFind fans(e - b);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> spokes; // (other vertex, local face)
  for (std::uint32_t i = b; i < e; ++i)
  {
    const Triangle& t = mesh.triangles[vf.faces[i]];
    for (std::uint32_t w : t)
    {
      if (w != v)
      {
        spokes.push_back({ w, i - b });
      }
    }
  }
  std::sort(spokes.begin(), spokes.end());
  for (std::size_t s = 1; s < spokes.size(); ++s)
  {
    if (spokes[s].first == spokes[s - 1].first)
    {
      fans.unite(spokes[s].second, spokes[s - 1].second);
    }
  }
  std::vector<std::uint32_t> fan(e - b), id(e - b, kNone);
  std::uint32_t n = 0;
  for (std::uint32_t i = 0; i < e - b; ++i)
  {
    const std::size_t root = fans.find(i);
    if (id[root] == kNone)
    {
      id[root] = n++;
    }
    fan[i] = id[root];
  }
  return fan;
}

TopologyReport analyse_topology(const TriangleMesh& mesh)
{
  TopologyReport r;
  const std::size_t nv = mesh.n_vertices(), nf = mesh.n_faces();
  r.n_faces = nf;
  r.error_face.assign(nf, 0);
  for (const Vec3& p : mesh.points)
  {
    r.n_nonfinite_points += is_finite(p) ? 0 : 1;
  }
  for (const Triangle& t : mesh.triangles)
  {
    for (std::uint32_t v : t)
    {
      if (v >= nv)
      {
        // Out-of-range indices make every other count meaningless.
        r.n_degenerate_faces = nf;
        return r;
      }
    }
  }
  const std::vector<std::uint8_t> used = count_vertices(mesh, r);
  count_degenerate_and_duplicate_faces(mesh, r);
  EdgeSets sets(nv, nf);
  classify_edges(sorted_half_edges(mesh), r, sets);
  check_orientability(nf, r, sets);
  count_components_and_loops(mesh, used, sets, r);
  r.euler_characteristic = static_cast<long long>(r.n_vertices) -
    static_cast<long long>(r.n_edges) + static_cast<long long>(nf);
  find_nonmanifold_vertices(mesh, r);
  for (std::uint8_t e : r.error_face)
  {
    r.n_error_faces += e;
  }
  return r;
}

OrientResult orient_faces(const TriangleMesh& mesh)
{
  const std::size_t nf = mesh.n_faces();
  OrientResult o;
  o.mesh = mesh;
  TopologyReport r;
  r.error_face.assign(nf, 0);
  EdgeSets S(mesh.n_vertices(), nf);
  const std::vector<HalfEdge> half = sorted_half_edges(mesh);
  classify_edges(half, r, S);
  if (r.consistently_oriented)
  {
    return o;
  }
  // A patch is the pair of classes {2f, 2f+1} of its faces (one class when it is not
  // orientable), numbered by first appearance; flipped[f] says whether f disagrees with the
  // patch's lowest face (2: the patch is not orientable). Per patch: whether its faces
  // disagree, whether it has edges of one face (or of three or more), the signed volume and
  // the area of its faces as its lowest face (volume about the patch's first corner, so that
  // it stays accurate far from the origin).
  struct PatchSums
  {
    std::uint8_t first_side = 0;
    bool mixed = false, open = false, orientable = true;
    Vec3 origin;
    double volume = 0, area_as_first = 0, area_flipped = 0;
  };
  std::vector<PatchSums> sums;
  std::vector<std::uint32_t> patch(nf), patch_of_root(2 * nf, kNone);
  std::vector<std::uint8_t> flipped(nf, 0);
  for (std::size_t f = 0; f < nf; ++f)
  {
    const std::uint32_t a = S.orient.find(static_cast<std::uint32_t>(2 * f));
    const std::uint32_t b = S.orient.find(static_cast<std::uint32_t>(2 * f + 1));
    const std::uint32_t root = std::min(a, b);
    const std::uint8_t side = a != root ? 1 : 0;
    if (patch_of_root[root] == kNone)
    {
      patch_of_root[root] = static_cast<std::uint32_t>(sums.size());
      sums.emplace_back();
      sums.back().first_side = side;
      sums.back().origin = mesh.corner(f, 0);
    }
    patch[f] = patch_of_root[root];
    PatchSums& p = sums[patch[f]];
    if (a == b)
    {
      flipped[f] = 2;
      p.orientable = false;
      continue;
    }
    flipped[f] = side ^ p.first_side;
    const double v = dot(mesh.corner(f, 0) - p.origin,
                       cross(mesh.corner(f, 1) - p.origin, mesh.corner(f, 2) - p.origin)) /
      6.0;
    p.mixed = p.mixed || flipped[f] == 1;
    p.volume += flipped[f] ? -v : v;
    (flipped[f] ? p.area_flipped : p.area_as_first) += face_area(mesh, f);
  }
  for (std::size_t i = 0; i < half.size();)
  {
    std::size_t j = i + 1;
    while (j < half.size() && same_edge(half[j], half[i]))
    {
      ++j;
    }
    for (std::size_t h = i; h < j && j - i != 2; ++h)
    {
      sums[patch[half[h].face]].open = true;
    }
    i = j;
  }
  for (std::size_t f = 0; f < nf; ++f)
  {
    const PatchSums& p = sums[patch[f]];
    if (!p.mixed || !p.orientable)
    {
      continue;
    }
    // Which side reverses: closed, the one that makes the volume positive; open, the one
    // with less area (ties: the side of the patch's lowest face stays).
    const bool reverse_first = p.open ? p.area_flipped > p.area_as_first : p.volume < 0;
    if ((flipped[f] == 1) != reverse_first)
    {
      std::swap(o.mesh.triangles[f][1], o.mesh.triangles[f][2]);
      ++o.reversed_faces;
    }
  }
  for (const PatchSums& p : sums)
  {
    o.patches += p.mixed && p.orientable ? 1 : 0;
  }
  return o;
}

bool homeomorphic(const TopologyReport& w, const TopologyReport& s)
{
  return w.is_manifold() && w.orientable && w.n_components == s.n_components &&
    w.n_boundary_loops == s.n_boundary_loops && w.euler_characteristic == s.euler_characteristic;
}

std::vector<std::string> input_problems(const TriangleMesh& mesh)
{
  std::vector<std::string> problems;
  if (mesh.triangles.empty())
  {
    problems.push_back("the mesh has no triangles");
  }
  std::size_t nonfinite = 0;
  for (const Vec3& p : mesh.points)
  {
    nonfinite += is_finite(p) ? 0 : 1;
  }
  if (nonfinite > 0)
  {
    std::ostringstream s;
    s << nonfinite << " point(s) have NaN or infinite coordinates";
    problems.push_back(s.str());
  }
  for (std::size_t f = 0; f < mesh.n_faces(); ++f)
  {
    for (std::uint32_t v : mesh.triangles[f])
    {
      if (v >= mesh.n_vertices())
      {
        std::ostringstream s;
        s << "triangle " << f << " refers to point " << v << " but there are only "
          << mesh.n_vertices() << " points";
        problems.push_back(s.str());
        return problems;
      }
    }
  }
  return problems;
}

void require_valid_input(const TriangleMesh& mesh, const std::string& what)
{
  const auto problems = input_problems(mesh);
  if (!problems.empty())
  {
    throw InvalidInput(what + ": " + problems.front());
  }
}

} // namespace kcvt
