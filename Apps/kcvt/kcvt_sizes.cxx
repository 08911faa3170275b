// Counts declared in PLY, binary STL, legacy VTK and .vtp headers, checked against the file before
// VTK's readers allocate from them or walk past the data (DESIGN §17).
#include "kcvt_cli.h"

#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>

namespace kcvtcli
{
namespace
{
[[noreturn]] void Fail(const std::string& path, const std::string& what)
{
  throw CliError(path + ": " + what);
}

std::string Plural(const std::string& element)
{
  return element == "vertex" ? "vertices"
    : element == "face"      ? "faces"
                             : "'" + element + "' elements";
}

bool ToCount(const std::string& word, long long& v)
{
  std::istringstream s(word);
  return (s >> v) && s.eof() && v >= 0 && v <= std::numeric_limits<std::int32_t>::max();
}

long long FileSize(std::ifstream& in)
{
  in.seekg(0, std::ios::end);
  const auto size = static_cast<long long>(in.tellg());
  in.seekg(0, std::ios::beg);
  return size;
}

// ---------------------------------------------------------------------------------- PLY
struct PlyProperty
{
  int Size = 0;      // bytes of a value (of an item, for a list)
  int CountSize = 0; // bytes of a list's count; 0 for a scalar
  bool CountSigned = false;
  bool ItemSigned = false, ItemFloat = false;
  bool Indices = false; // a list of vertex indices: each must name a vertex
  std::string Name;
};
struct PlyElement
{
  std::string Name;
  long long Count = 0;
  std::vector<PlyProperty> Properties;
};

int PlyTypeSize(const std::string& t, bool* isSigned = nullptr)
{
  if (isSigned)
  {
    *isSigned =
      t == "char" || t == "int8" || t == "short" || t == "int16" || t == "int" || t == "int32";
  }
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8")
  {
    return 1;
  }
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16")
  {
    return 2;
  }
  if (t == "int" || t == "uint" || t == "float" || t == "int32" || t == "uint32" || t == "float32")
  {
    return 4;
  }
  return t == "double" || t == "float64" ? 8 : 0;
}

struct PlyHeader
{
  std::string Format;
  std::vector<PlyElement> Elements;
  long long Vertices = 0;
};

void ParsePlyProperty(const std::string& path, std::istringstream& words, PlyHeader& h)
{
  std::string type, countType, itemType, name;
  words >> type;
  if (h.Elements.empty())
  {
    Fail(path, "bad PLY header (a property before any element)");
  }
  PlyProperty p;
  if (type == "list")
  {
    words >> countType >> itemType >> name;
    p.CountSize = PlyTypeSize(countType, &p.CountSigned);
    p.Size = PlyTypeSize(itemType, &p.ItemSigned);
    p.ItemFloat = itemType.find("float") == 0 || itemType == "double";
    p.Indices = name == "vertex_indices" || name == "vertex_index";
    if (p.CountSize == 0 || p.CountSize == 8 || p.Size == 0)
    {
      Fail(path, "bad PLY header (list of '" + countType + "' '" + itemType + "')");
    }
  }
  else if ((p.Size = PlyTypeSize(type)) == 0)
  {
    Fail(path, "bad PLY header (unknown property type '" + type + "')");
  }
  else
  {
    words >> name;
  }
  p.Name = name;
  h.Elements.back().Properties.push_back(p);
}

bool HasProperty(const PlyElement& e, const std::string& name, bool list)
{
  return std::any_of(e.Properties.begin(),
    e.Properties.end(),
    [&](const PlyProperty& p) { return p.Name == name && (p.CountSize > 0) == list; });
}

// What VTK's PLY reader needs and does not check: vertices with x, y, z, and faces (if any)
// with a vertex_indices list (without one it frees an unset pointer).
void CheckPlyElements(const std::string& path, const PlyHeader& h)
{
  bool vertex = false;
  for (const PlyElement& e : h.Elements)
  {
    if (e.Name == "vertex")
    {
      vertex =
        HasProperty(e, "x", false) && HasProperty(e, "y", false) && HasProperty(e, "z", false);
      if (!vertex)
      {
        Fail(path, "bad PLY header (the vertex element needs the properties x, y and z)");
      }
    }
    if (e.Name == "face" && !HasProperty(e, "vertex_indices", true))
    {
      Fail(path, "bad PLY header (the face element has no vertex_indices list)");
    }
  }
  if (!vertex)
  {
    Fail(path, "bad PLY header (no vertex element)");
  }
}

PlyHeader ReadPlyHeader(const std::string& path, std::ifstream& in)
{
  std::string line;
  std::getline(in, line);
  if (line.compare(0, 3, "ply") != 0 || line.find_first_not_of("\r", 3) != std::string::npos)
  {
    Fail(path, "not a PLY file (it does not start with 'ply')");
  }
  PlyHeader h;
  for (int n = 0; std::getline(in, line); ++n)
  {
    std::istringstream words(line);
    std::string key, a, b;
    words >> key;
    if (n > 100000 || line.size() > 4000)
    {
      Fail(path, "bad PLY header (too long)");
    }
    if (key == "end_header")
    {
      if (h.Format.empty())
      {
        Fail(path, "bad PLY header (no format line)");
      }
      CheckPlyElements(path, h);
      return h;
    }
    if (key == "format")
    {
      words >> h.Format;
    }
    else if (key == "element")
    {
      words >> a >> b;
      PlyElement e{ a, 0, {} };
      if (!ToCount(b, e.Count))
      {
        Fail(path, "bad PLY header (element '" + a + "' has count '" + b + "')");
      }
      h.Elements.push_back(e);
      h.Vertices = a == "vertex" ? e.Count : h.Vertices;
    }
    else if (key == "property")
    {
      ParsePlyProperty(path, words, h);
    }
    else if (key != "comment" && key != "obj_info" && !key.empty())
    {
      Fail(path,
        "bad PLY header (line " + std::to_string(n + 2) + " starts with '" + key.substr(0, 20) +
          "')");
    }
  }
  Fail(path, "truncated PLY file (no end_header)");
}

void CheckPlyIndex(const std::string& path,
  const PlyElement& e,
  long long i,
  double index,
  long long vertices)
{
  if (!(index >= 0 && index < static_cast<double>(vertices)))
  {
    Fail(path,
      "bad PLY file (" + e.Name + " " + std::to_string(i) + " refers to vertex " +
        std::to_string(static_cast<long long>(index)) + " of " + std::to_string(vertices) + ")");
  }
}

/// A binary value of \p size bytes.
double Decode(const unsigned char* b, int size, bool isSigned, bool isFloat, bool little)
{
  std::uint64_t u = 0;
  for (int k = 0; k < size; ++k)
  {
    u |= std::uint64_t(b[k]) << (8 * (little ? k : size - 1 - k));
  }
  if (isFloat)
  {
    if (size == 4)
    {
      float f = 0;
      const auto w = static_cast<std::uint32_t>(u);
      std::memcpy(&f, &w, 4);
      return f;
    }
    double d = 0;
    std::memcpy(&d, &u, 8);
    return d;
  }
  const int bits = 8 * size;
  if (isSigned && bits < 64 && ((u >> (bits - 1)) & 1) != 0)
  {
    return static_cast<double>(static_cast<long long>(u) - (1LL << bits));
  }
  return static_cast<double>(u);
}

void CheckPlyRoom(const std::string& path, const PlyElement& e, long long minBytes, long long room)
{
  if (minBytes > 0 && e.Count > room / minBytes)
  {
    Fail(path,
      "truncated PLY file (the header says " + std::to_string(e.Count) + " " + Plural(e.Name) +
        "; the file holds at most " + std::to_string(room / minBytes) + ")");
  }
}

// Binary: every list count read and checked against the bytes left.
void WalkBinaryPly(const std::string& path, std::ifstream& in, long long size, const PlyHeader& h)
{
  const bool little = h.Format == "binary_little_endian";
  long long left = size - static_cast<long long>(in.tellg());
  for (const PlyElement& e : h.Elements)
  {
    long long minBytes = 0;
    for (const PlyProperty& p : e.Properties)
    {
      minBytes += p.CountSize > 0 ? p.CountSize : p.Size;
    }
    CheckPlyRoom(path, e, minBytes, left);
    for (long long i = 0; i < e.Count; ++i)
    {
      for (const PlyProperty& p : e.Properties)
      {
        if (p.CountSize == 0)
        {
          if (left < p.Size)
          {
            Fail(path,
              "truncated PLY file (in " + e.Name.substr(0, 40) + " " + std::to_string(i) + ")");
          }
          in.seekg(p.Size, std::ios::cur);
          left -= p.Size;
          continue;
        }
        unsigned char b[8] = { 0, 0, 0, 0, 0, 0, 0, 0 };
        in.read(reinterpret_cast<char*>(b), p.CountSize);
        left -= p.CountSize;
        const auto count =
          static_cast<long long>(Decode(b, p.CountSize, p.CountSigned, false, little));
        if (!in || count < 0 || count > left / p.Size)
        {
          Fail(path,
            "truncated PLY file (" + e.Name.substr(0, 40) + " " + std::to_string(i) +
              " has a list of " + std::to_string(count) + " items)");
        }
        if (p.Indices)
        {
          for (long long k = 0; k < count; ++k)
          {
            in.read(reinterpret_cast<char*>(b), p.Size);
            CheckPlyIndex(
              path, e, i, Decode(b, p.Size, p.ItemSigned, p.ItemFloat, little), h.Vertices);
          }
          left -= count * p.Size;
          continue;
        }
        in.seekg(count * p.Size, std::ios::cur);
        left -= count * p.Size;
      }
    }
  }
}

// One ASCII element: the line holds every property's numbers (a list: its size, then as
// many items). VTK's reader reads lines of up to 4096 bytes and trusts both.
void CheckPlyLine(const std::string& path,
  const PlyElement& e,
  long long i,
  const std::string& line,
  long long vertices)
{
  std::vector<std::string> words;
  std::istringstream split(line);
  for (std::string w; words.size() < 4000 && split >> w;)
  {
    words.push_back(w);
  }
  std::size_t at = 0;
  for (const PlyProperty& p : e.Properties)
  {
    long long count = 0;
    if (p.CountSize > 0 && at < words.size() &&
      (!ToCount(words[at], count) || count > static_cast<long long>(words.size())))
    {
      Fail(path,
        "bad PLY file (" + e.Name + " " + std::to_string(i) + " has a list of '" + words[at] +
          "' items)");
    }
    for (long long k = 0; p.Indices && k < count && at + 1 + k < words.size(); ++k)
    {
      // As VTK reads them: atoi for integer types, atof for floating ones.
      const char* w = words[at + 1 + static_cast<std::size_t>(k)].c_str();
      CheckPlyIndex(path,
        e,
        i,
        p.ItemFloat ? std::trunc(std::strtod(w, nullptr)) : double(std::strtoll(w, nullptr, 10)),
        vertices);
    }
    at += p.CountSize > 0 ? static_cast<std::size_t>(count) + 1 : 1;
  }
  if (at > words.size() || line.size() > 4000)
  {
    Fail(path,
      "bad PLY file (" + e.Name + " " + std::to_string(i) + " needs " + std::to_string(at) +
        " numbers on its line; it has " + std::to_string(words.size()) + ")");
  }
}

// ASCII: VTK's PLY reader takes one line per element and reads as many words as the
// properties need, whatever the line holds; each line is checked to hold them.
void WalkAsciiPly(const std::string& path, std::ifstream& in, long long size, const PlyHeader& h)
{
  long long left = size - static_cast<long long>(in.tellg()) + 1;
  std::string line;
  for (const PlyElement& e : h.Elements)
  {
    CheckPlyRoom(path, e, 2 * static_cast<long long>(e.Properties.size()), left);
    for (long long i = 0; i < e.Count; ++i)
    {
      if (!std::getline(in, line))
      {
        Fail(path,
          "truncated PLY file (" + std::to_string(i) + " of the " + std::to_string(e.Count) + " " +
            Plural(e.Name) + ")");
      }
      left -= static_cast<long long>(line.size()) + 1;
      CheckPlyLine(path, e, i, line, h.Vertices);
    }
  }
}

void CheckPly(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  const long long size = FileSize(in);
  const PlyHeader h = ReadPlyHeader(path, in);
  if (h.Format == "ascii")
  {
    WalkAsciiPly(path, in, size, h);
  }
  else if (h.Format == "binary_little_endian" || h.Format == "binary_big_endian")
  {
    WalkBinaryPly(path, in, size, h);
  }
  else
  {
    Fail(path, "bad PLY header (format '" + h.Format + "')");
  }
}

// --------------------------------------------------------------------------- legacy VTK
// The size of a legacy VTK type, through the PLY names.
std::string VtkToPlyType(const std::string& t)
{
  return t == "float" || t == "double" || t == "char" || t == "short" || t == "int" ? t
    : t == "unsigned_char"                                                          ? "uchar"
    : t == "unsigned_short"                                                         ? "ushort"
    : t == "unsigned_int"                                                           ? "uint"
                                                                                    : "char";
}

// The numbers of a legacy VTK data section, ASCII or big-endian binary.
class LegacyValues
{
public:
  LegacyValues(std::ifstream& in, bool ascii, int size)
    : In(in)
    , Ascii(ascii)
    , Size(size)
  {
  }
  bool Next(long long& v)
  {
    if (this->Ascii)
    {
      std::string word;
      if (!(this->In >> word))
      {
        return false;
      }
      char* end = nullptr;
      v = std::strtoll(word.c_str(), &end, 10);
      return *end == '\0';
    }
    unsigned char b[8] = { 0, 0, 0, 0, 0, 0, 0, 0 };
    this->In.read(reinterpret_cast<char*>(b), this->Size);
    v = static_cast<long long>(Decode(b, this->Size, true, false, false));
    return static_cast<bool>(this->In);
  }

private:
  std::ifstream& In;
  bool Ascii;
  int Size;
};

// The legacy (version < 5) cell list "n id0 .. id(n-1)" of a cell section, walked: sizes and
// point ids must fit (vtkCellArray::ImportLegacyFormat trusts them).
void CheckLegacyCells(const std::string& path,
  const std::string& key,
  LegacyValues values,
  long long cells,
  long long size,
  long long points)
{
  long long used = 0, v = 0;
  for (long long c = 0; c < cells; ++c)
  {
    if (!values.Next(v) || v < 0 || v > size - used - 1) // no overflow for v near 2^63
    {
      Fail(path,
        "bad VTK file (cell " + std::to_string(c) + " of " + key + " does not fit its list of " +
          std::to_string(size) + " numbers)");
    }
    used += 1 + v;
    for (long long k = 0, n = v; k < n; ++k)
    {
      if (!values.Next(v) || v < 0 || v >= points)
      {
        Fail(path,
          "bad VTK file (cell " + std::to_string(c) + " of " + key + " refers to point " +
            std::to_string(v) + " of " + std::to_string(points) + ")");
      }
    }
  }
  if (used != size)
  {
    Fail(path,
      "bad VTK file (the " + key + " list holds " + std::to_string(used) + " numbers, not " +
        std::to_string(size) + ")");
  }
}

// Version 5 cells: OFFSETS (first 0, increasing, last = the connectivity size), then
// CONNECTIVITY (point ids).
void CheckLegacyOffsets(const std::string& path, LegacyValues values, long long n, long long size)
{
  long long previous = 0, v = 0;
  for (long long k = 0; k < n; ++k)
  {
    if (!values.Next(v) || v < previous || (k == 0 && v != 0) || v > size ||
      (k == n - 1 && v != size))
    {
      Fail(path, "bad VTK file (offset " + std::to_string(k) + " is " + std::to_string(v) + ")");
    }
    previous = v;
  }
}

void CheckLegacyConnectivity(const std::string& path,
  LegacyValues values,
  long long size,
  long long points)
{
  long long v = 0;
  for (long long k = 0; k < size; ++k)
  {
    if (!values.Next(v) || v < 0 || v >= points)
    {
      Fail(path,
        "bad VTK file (connectivity entry " + std::to_string(k) + " is point " + std::to_string(v) +
          " of " + std::to_string(points) + ")");
    }
  }
}

// Each declaration's count against the bytes after it: ASCII numbers take 2 bytes (a digit
// and a separator); binary ones their type's size (cell ids at least 4, data values 1);
// POINTS declares 3 numbers per point. Then the cell lists are walked.
void CheckLegacyVtk(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  const long long size = FileSize(in);
  std::string line;
  bool ascii = true, version5 = false;
  long long points = 0, cells = 0, connectivity = 0;
  for (int n = 0; std::getline(in, line); ++n)
  {
    version5 = n == 0 ? line.find("Version 5") != std::string::npos : version5;
    ascii = n == 2 ? line.compare(0, 5, "ASCII") == 0 : ascii;
    std::istringstream words(line);
    std::string key, count, type;
    words >> key >> count >> type;
    const bool cellKey =
      key == "POLYGONS" || key == "VERTICES" || key == "LINES" || key == "TRIANGLE_STRIPS";
    const int idBytes = count == "vtktypeint64" ? 8 : 4;
    if (key == "OFFSETS" && version5)
    {
      CheckLegacyOffsets(path, LegacyValues(in, ascii, idBytes), cells, connectivity);
      continue;
    }
    if (key == "CONNECTIVITY" && version5)
    {
      CheckLegacyConnectivity(path, LegacyValues(in, ascii, idBytes), connectivity, points);
      continue;
    }
    if (!cellKey && key != "POINTS" && key != "POINT_DATA" && key != "CELL_DATA")
    {
      continue;
    }
    const std::string counted = cellKey ? type : count; // cells: the size of the list
    long long declared = 0;
    const long long at = in.tellg() < 0 ? size : static_cast<long long>(in.tellg());
    const long long room = size - at + 1;
    const int valueBytes = key == "POINTS" ? std::max(1, PlyTypeSize(VtkToPlyType(type)))
      : cellKey                            ? 4
                                           : 1;
    const long long bytes = (key == "POINTS" ? 3 : 1) * (ascii ? 2 : valueBytes);
    if (!ToCount(counted, declared) || declared > room / bytes)
    {
      Fail(path,
        "truncated VTK file (the header says " + counted + " " +
          (key == "POINTS" ? "points"
              : cellKey    ? "cell ids"
                           : "values") +
          " in " + key + "; the file holds at most " + std::to_string(room / bytes) + ")");
    }
    if (key == "POINTS")
    {
      points = declared;
      if (!ascii)
      {
        in.seekg(3 * declared * valueBytes, std::ios::cur); // not scanned as lines
      }
    }
    else if (cellKey && ToCount(count, cells))
    {
      connectivity = declared;
      if (!version5)
      {
        CheckLegacyCells(path, key, LegacyValues(in, ascii, 4), cells, declared, points);
      }
    }
    else if (cellKey)
    {
      Fail(path, "bad VTK file (" + key + " " + count + ")");
    }
  }
}
}

namespace
{
// Binary STL (as vtkSTLReader tells it from ASCII): it allocates 3 points per triangle of
// the header's count.
void CheckStl(const std::string& path)
{
  if (vtksys::SystemTools::DetectFileType(path.c_str()) != vtksys::SystemTools::FileTypeBinary)
  {
    return;
  }
  std::ifstream in(path, std::ios::binary);
  const long long size = FileSize(in);
  unsigned char b[84];
  if (!in.read(reinterpret_cast<char*>(b), 84))
  {
    Fail(path,
      "truncated STL file (" + std::to_string(size) +
        " bytes; a binary STL has 84 before its triangles)");
  }
  const auto count = static_cast<long long>(Decode(b + 80, 4, false, false, true));
  if (count > (size - 84) / 50)
  {
    Fail(path,
      "truncated STL file (the header says " + std::to_string(count) +
        " triangles; the file holds at most " + std::to_string((size - 84) / 50) + ")");
  }
}
}

namespace
{
// The value of attribute \p name in the tag \p tag ("" when absent).
std::string Attribute(const std::string& tag, const std::string& name)
{
  const auto at = tag.find(" " + name + "=\"");
  if (at == std::string::npos)
  {
    return "";
  }
  const auto start = at + name.size() + 3;
  return tag.substr(start, tag.find('"', start) - start);
}

// .vtp: vtkXMLPolyDataReader reserves NumberOfPoints points and, for each cell section, as
// many ids as the last offset says, before reading them (and aborts when that fails). The
// data may be zlib-compressed (at most 1032:1), so a count is bounded by 1032 bytes per byte
// of the file (ASCII data: 2 bytes per number); ASCII offsets are read and checked.
void CheckVtp(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  const long long size = FileSize(in);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const long long compressedBound = 1032 * size;
  bool asciiConnectivity = false;
  for (auto at = text.find('<'); at != std::string::npos; at = text.find('<', at + 1))
  {
    const auto end = text.find('>', at);
    if (end == std::string::npos)
    {
      return; // the XML parser reports it
    }
    const std::string tag = text.substr(at, end - at);
    long long n = 0;
    const std::string points = Attribute(tag, "NumberOfPoints");
    if (tag.compare(0, 6, "<Piece") == 0 && !points.empty() &&
      (!ToCount(points, n) || n > compressedBound / 3))
    {
      Fail(path,
        "truncated VTP file (the header says " + points + " points; the file holds at most " +
          std::to_string(compressedBound / 3) + ")");
    }
    if (tag.compare(0, 10, "<DataArray") != 0)
    {
      continue;
    }
    const std::string name = Attribute(tag, "Name"), format = Attribute(tag, "format");
    asciiConnectivity = name == "connectivity" ? format == "ascii" : asciiConnectivity;
    if (name != "offsets" || format != "ascii")
    {
      continue;
    }
    const long long bound = asciiConnectivity ? (size + 1) / 2 : compressedBound;
    std::istringstream numbers(text.substr(end + 1, text.find('<', end) - end - 1));
    for (long long v = 0; numbers >> v;)
    {
      if (v < 0 || v > bound)
      {
        Fail(path,
          "truncated VTP file (an offset says " + std::to_string(v) +
            " cell ids; the file holds at most " + std::to_string(bound) + ")");
      }
    }
  }
}
}

void CheckDeclaredSizes(const std::string& path, const std::string& ext)
{
  if (ext == ".vtp")
  {
    CheckVtp(path);
  }
  if (ext == ".stl")
  {
    CheckStl(path);
  }
  if (ext == ".ply")
  {
    CheckPly(path);
  }
  else if (ext == ".vtk")
  {
    CheckLegacyVtk(path);
  }
}
}
