#ifndef KCVT_MESH_IO_H
#define KCVT_MESH_IO_H
//! \file mesh_io.h
//! \brief OFF reading and writing (the format of the CGAL and shared test meshes).
//!
//! The CLI reads the other formats through VTK's readers; OFF is simple enough to read
//! here, which lets Core's tests and benchmarks load meshes without VTK.

#include "kcvt/mesh.h"

#include <array>
#include <string>
#include <vector>

namespace kcvt
{

//! Everything read_off_contents() keeps from an OFF file.
struct OFFContents
{
  TriangleMesh mesh;
  //! Per-vertex colours (C prefix) as RGBA in [0, 1], one per point; empty without colours.
  //! Integer colours (0..255) are scaled to [0, 1]; a missing alpha is 1.
  std::vector<std::array<float, 4>> colors;
  //! 3 or 4: the most colour components a vertex of the file gave (0 without colours).
  int color_components = 0;
  //! Polygons with more than three corners (fan-triangulated).
  std::size_t polygons_split = 0;
  bool binary = false; //!< "OFF BINARY"
};

//! Reads an OFF file of the Geomview family (DESIGN §17): the header keyword
//! `[ST][C][N][4][n]OFF` (texture coordinates, vertex colours, normals, homogeneous
//! coordinates, dimension 2 or 3 after the keyword), ASCII or `BINARY` (big-endian, or
//! little-endian when only that reading fits the file), `#` comments anywhere in ASCII.
//! Normals and texture coordinates are skipped, colours kept, face colours skipped, polygons
//! fan-triangulated. No count is trusted beyond what the file size can hold: a header that
//! claims more fails at once. Throws IOError naming the file and the problem (missing, not
//! an OFF file, truncated, bad number, face with fewer than 3 corners, index out of range).
//! Coordinates "nan" and "inf" are read as such (require_valid_input rejects them).
OFFContents read_off_contents(const std::string& path);

//! The mesh of read_off_contents(); the number of polygons split in \p n_polygons_split.
TriangleMesh read_off(const std::string& path, std::size_t* n_polygons_split = nullptr);

//! Writes an OFF file (17 significant digits: doubles round-trip). Throws IOError on failure.
void write_off(const TriangleMesh& mesh, const std::string& path);

} // namespace kcvt

#endif
