#ifndef KCVT_MESH_IO_H
#define KCVT_MESH_IO_H
//! \file mesh_io.h
//! \brief OFF reading and writing (the format of the CGAL and shared test meshes).
//!
//! The CLI reads the other formats through VTK's readers; OFF is simple enough to read
//! here, which lets Core's tests and benchmarks load meshes without VTK.

#include "kcvt/mesh.h"

#include <string>

namespace kcvt
{

//! Reads an OFF file. Polygons with more than three corners are fan-triangulated and
//! counted in \p n_polygons_split (if non-null); per-face colours are skipped. Throws
//! IOError naming the file and the problem (missing, bad header (COFF, NOFF and binary OFF
//! are not supported), truncated, bad number, face with fewer than 3 corners, index out of
//! range). Coordinates "nan" and "inf" are read as such (require_valid_input rejects them).
TriangleMesh read_off(const std::string& path, std::size_t* n_polygons_split = nullptr);

//! Writes an OFF file (17 significant digits: doubles round-trip). Throws IOError on failure.
void write_off(const TriangleMesh& mesh, const std::string& path);

} // namespace kcvt

#endif
