// OFF writing, and read_off over the OFF family reader (off_reader.cpp).
#include "kcvt/mesh_io.h"

#include "kcvt/errors.h"

#include <fstream>
#include <iomanip>
#include <utility>

namespace kcvt
{

TriangleMesh read_off(const std::string& path, std::size_t* n_polygons_split)
{
  OFFContents contents = read_off_contents(path);
  if (n_polygons_split)
  {
    *n_polygons_split = contents.polygons_split;
  }
  return std::move(contents.mesh);
}

void write_off(const TriangleMesh& mesh, const std::string& path)
{
  std::ofstream out(path);
  if (!out)
  {
    throw IOError(path + ": cannot open the file for writing");
  }
  out << "OFF\n" << mesh.n_vertices() << ' ' << mesh.n_faces() << " 0\n";
  out << std::setprecision(17);
  for (const Vec3& p : mesh.points)
  {
    out << p.x << ' ' << p.y << ' ' << p.z << '\n';
  }
  for (const Triangle& t : mesh.triangles)
  {
    out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  }
  out.close();
  if (!out)
  {
    throw IOError(path + ": write failed");
  }
}

} // namespace kcvt
