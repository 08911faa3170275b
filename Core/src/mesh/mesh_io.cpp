#include "kcvt/mesh_io.h"

#include "kcvt/errors.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

namespace kcvt
{

namespace
{

// Reads the next token, skipping '#' comments to the end of their line.
bool next_token(std::istream& in, std::string& tok)
{
  while (in >> tok)
  {
    if (tok[0] != '#')
    {
      return true;
    }
    in.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
  }
  return false;
}

template <typename T>
T parse(std::istream& in, const std::string& path, const char* what);

// Coordinates go through strtod, which accepts "nan" and "inf": the caller decides what a
// non-finite coordinate means (require_valid_input rejects it with a clear message).
template <>
double parse<double>(std::istream& in, const std::string& path, const char* what)
{
  std::string tok;
  if (!next_token(in, tok))
  {
    throw IOError(path + ": truncated OFF file (expected " + what + ")");
  }
  char* end = nullptr;
  const double value = std::strtod(tok.c_str(), &end);
  if (end == tok.c_str() || *end != '\0')
  {
    throw IOError(path + ": bad OFF file ('" + tok + "' is not a valid " + what + ")");
  }
  return value;
}

template <typename T>
T parse(std::istream& in, const std::string& path, const char* what)
{
  std::string tok;
  if (!next_token(in, tok))
  {
    throw IOError(path + ": truncated OFF file (expected " + what + ")");
  }
  std::istringstream s(tok);
  T value{};
  if (!(s >> value))
  {
    throw IOError(path + ": bad OFF file ('" + tok + "' is not a valid " + what + ")");
  }
  return value;
}

} // namespace

TriangleMesh read_off(const std::string& path, std::size_t* n_polygons_split)
{
  std::ifstream in(path);
  if (!in)
  {
    throw IOError(path + ": cannot open the file");
  }
  std::string header;
  if (!next_token(in, header))
  {
    throw IOError(path + ": empty file");
  }
  long long nv = 0, nf = 0;
  if (header == "OFF")
  {
    nv = parse<long long>(in, path, "vertex count");
  }
  else if (header.size() > 3 && header.compare(0, 3, "OFF") == 0)
  {
    // "OFF5000 ..." (no space) is seen in the wild.
    std::istringstream s(header.substr(3));
    if (!(s >> nv))
    {
      throw IOError(path + ": not an OFF file (header '" + header + "')");
    }
  }
  else
  {
    throw IOError(path + ": not an OFF file (header '" + header +
      "'; COFF, NOFF and binary OFF are not supported)");
  }
  nf = parse<long long>(in, path, "face count");
  (void)parse<long long>(in, path, "edge count");
  if (nv < 0 || nf < 0 || nv > std::numeric_limits<std::uint32_t>::max() / 2)
  {
    throw IOError(path + ": bad OFF header counts");
  }
  TriangleMesh mesh;
  mesh.points.resize(static_cast<std::size_t>(nv));
  for (auto& p : mesh.points)
  {
    p.x = parse<double>(in, path, "coordinate");
    p.y = parse<double>(in, path, "coordinate");
    p.z = parse<double>(in, path, "coordinate");
  }
  std::size_t split = 0;
  mesh.triangles.reserve(static_cast<std::size_t>(nf));
  std::string rest;
  for (long long f = 0; f < nf; ++f)
  {
    const long long k = parse<long long>(in, path, "face size");
    if (k < 3)
    {
      throw IOError(path + ": face " + std::to_string(f) + " has fewer than 3 corners");
    }
    std::vector<std::uint32_t> c(static_cast<std::size_t>(k));
    for (auto& v : c)
    {
      const long long idx = parse<long long>(in, path, "vertex index");
      if (idx < 0 || idx >= nv)
      {
        throw IOError(path + ": face " + std::to_string(f) + " refers to vertex " +
          std::to_string(idx) + " of " + std::to_string(nv));
      }
      v = static_cast<std::uint32_t>(idx);
    }
    // Optional per-face colour: rest of the line.
    std::getline(in, rest);
    for (std::size_t i = 1; i + 1 < c.size(); ++i)
    {
      mesh.triangles.push_back({ c[0], c[i], c[i + 1] });
    }
    split += k > 3 ? 1 : 0;
  }
  if (n_polygons_split)
  {
    *n_polygons_split = split;
  }
  return mesh;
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
