// Private to Core: the border of the surface S inside a mesh (S itself, or one piece of it)
// as chains of border edges, which the seeds of border cells are held on (DESIGN §22).
#ifndef KCVT_SRC_CVT_BORDER_CHAINS_H
#define KCVT_SRC_CVT_BORDER_CHAINS_H

#include "kcvt/mesh.h"

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace kcvt::detail
{

//! A point of a chain: the chain and the arc length from its first vertex.
struct ChainPosition
{
  std::uint32_t chain = kNone;
  double s = 0;
  bool valid() const { return chain != kNone; }
};

//! What a mesh's chains are made of (DESIGN §22, §23).
struct ChainInput
{
  //! Border edges (mesh vertex pairs, either order) that are not S's border: a border
  //! between two pieces of S. They are on no chain (unless they are feature edges).
  std::vector<std::array<std::uint32_t, 2>> free_edges;
  //! Feature edges held by this mesh: sharp creases of S, inside the mesh (two faces) or
  //! on its border with another piece. They are chained into lines that end at corners,
  //! at vertices where other than two of them meet, or where the mesh's part of a line ends.
  std::vector<std::array<std::uint32_t, 2>> feature_edges;
  //! Vertices that hold a fixed seed (corners of S's feature lines): each is a chain of
  //! length 0.
  std::vector<std::uint32_t> corners;
  //! The mesh's border edges but the free ones are chains. Default true.
  bool border = true;
};

//! The chains a mesh holds seeds on: its border edges (edges of one face), but the free
//! ones, joined head to tail as the faces run them (closed loops, or open chains that end
//! where a free edge, a border between two pieces of S, takes over); the feature lines it
//! holds; and its corners, each a chain of length 0 (chains 0 .. n_corners() - 1).
//! Positions are arc lengths, so a point of a chain is exactly on the mesh's border or on
//! a feature line (a linear interpolation of one edge).
class BorderChains
{
public:
  enum class Kind : std::uint8_t
  {
    Corner = 0,
    Border = 1,
    Feature = 2
  };
  BorderChains();
  //! \p free_edges: mesh vertex pairs (either order) that are not S's border.
  BorderChains(const TriangleMesh& mesh,
    const std::vector<std::array<std::uint32_t, 2>>& free_edges);
  BorderChains(const TriangleMesh& mesh, const ChainInput& input);
  ~BorderChains();
  BorderChains(BorderChains&&) noexcept;
  BorderChains& operator=(BorderChains&&) noexcept;

  bool empty() const { return chains_.empty(); }
  std::size_t n_chains() const { return chains_.size(); }
  bool closed(std::uint32_t c) const { return chains_[c].closed; }
  Kind kind(std::uint32_t c) const { return chains_[c].kind; }
  //! The ends of chain c that are corners (0, 1 or 2; a feature line's only).
  int corner_ends(std::uint32_t c) const { return chains_[c].corner_ends; }
  double length(std::uint32_t c) const { return chains_[c].s.back(); }
  //! The mesh vertices of chain c in order (a closed chain repeats its first at the end).
  const std::vector<std::uint32_t>& vertices(std::uint32_t c) const { return chains_[c].vertices; }
  //! The bounding-box diagonal of the mesh (the scale of the tolerances).
  double diagonal() const { return diagonal_; }

  Vec3 point(const ChainPosition& p) const;
  //! The mesh vertices of the chain edge that holds p (a corner's vertex twice).
  std::array<std::uint32_t, 2> edge_vertices(const ChainPosition& p) const;
  //! The unit direction of the chain's edge at p (the one that starts there at a vertex).
  Vec3 tangent(const ChainPosition& p) const;
  //! The position at parameter t (0 at corner k, 1 at corner k + 1) of local edge k of
  //! facet f; invalid when that edge is on no chain.
  ChainPosition on_facet_edge(std::uint32_t f, int k, double t) const;
  //! The position of x when it lies within tol of a chain, else invalid.
  ChainPosition locate(const Vec3& x, double tol) const;
  //! The closest point of all chains to x (invalid when there are none).
  ChainPosition closest(const Vec3& x) const;
  //! The closest point to \p target of chain p.chain within arc distance \p window of p.
  ChainPosition closest_near(const ChainPosition& p, const Vec3& target, double window) const;
  //! p moved by ds along its chain (wrapping on a closed chain, clamped on an open one).
  ChainPosition moved(ChainPosition p, double ds) const;
  //! Positions this mesh hands out on an open chain (on_facet_edge(), closest_near(),
  //! moved()) stay this far from its ends (at most half its length): an open chain ends
  //! where another piece's chain starts, whose seeds must not meet these at the end.
  //! Default 0.
  void set_end_margin(double margin) { end_margin_ = margin; }

private:
  struct Chain
  {
    std::vector<std::uint32_t> vertices;
    std::vector<Vec3> points;
    std::vector<double> s; // cumulative arc length per vertex
    bool closed = false;
    Kind kind = Kind::Border;
    int corner_ends = 0;
  };
  struct Slot // a facet edge on a chain: the chain, its edge, and whether it runs backwards
  {
    std::uint32_t chain = kNone, edge = kNone;
    bool reversed = false;
  };
  void add_corners(const TriangleMesh& mesh, const std::vector<std::uint32_t>& corners);
  void add_border(const TriangleMesh& mesh, const ChainInput& input);
  void add_features(const TriangleMesh& mesh, const ChainInput& input);
  void build_index();
  std::size_t edge_at(const Chain& c, double s) const;
  ChainPosition clamped(ChainPosition p) const;
  // The closest point of edge e of chain c to x: (squared distance, arc length).
  std::pair<double, double> closest_on_edge(const Chain& c, std::size_t e, const Vec3& x) const;
  // Global edge ids (chain, edge) within radius r of x, by their midpoints.
  void edges_near(const Vec3& x, double r, std::vector<std::uint32_t>& out) const;

  std::vector<Chain> chains_;
  std::vector<Slot> facet_edge_slot_;                  // per 3 f + k
  std::vector<std::array<std::uint32_t, 2>> edge_ids_; // per global edge: (chain, edge)
  double half_max_edge_ = 0;
  double end_margin_ = 0;
  double diagonal_ = 0;
  struct Index;
  std::unique_ptr<Index> index_;
};

//! The border edges of \p piece that are not S's border (a piece meets another piece
//! there), as vertex pairs of the piece. \p s_border_keys: S's border edges as sorted
//! edge_key()s of S's vertices (border_edge_keys()).
std::vector<std::array<std::uint32_t, 2>> free_border_edges(const TriangleMesh& piece_mesh,
  const std::vector<std::uint32_t>& vertex_to_parent,
  const std::vector<std::uint64_t>& s_border_keys);

//! The sorted edge_key()s of the border edges (one face) of \p mesh.
std::vector<std::uint64_t> border_edge_keys(const TriangleMesh& mesh);

} // namespace kcvt::detail

#endif
