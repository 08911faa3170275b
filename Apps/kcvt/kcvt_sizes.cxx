// Counts declared in PLY and legacy VTK headers, checked against the file before VTK's
// readers allocate from them or walk past the data (DESIGN §17).
#include "kcvt_cli.h"

#include <algorithm>
#include <cstdint>
#include <fstream>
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
};

void ParsePlyProperty(const std::string& path, std::istringstream& words, PlyHeader& h)
{
  std::string type, countType, itemType;
  words >> type;
  if (h.Elements.empty())
  {
    Fail(path, "bad PLY header (a property before any element)");
  }
  PlyProperty p;
  if (type == "list")
  {
    words >> countType >> itemType;
    p.CountSize = PlyTypeSize(countType, &p.CountSigned);
    p.Size = PlyTypeSize(itemType);
    if (p.CountSize == 0 || p.CountSize == 8 || p.Size == 0)
    {
      Fail(path, "bad PLY header (list of '" + countType + "' '" + itemType + "')");
    }
  }
  else if ((p.Size = PlyTypeSize(type)) == 0)
  {
    Fail(path, "bad PLY header (unknown property type '" + type + "')");
  }
  h.Elements.back().Properties.push_back(p);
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
    }
    else if (key == "property")
    {
      ParsePlyProperty(path, words, h);
    }
  }
  Fail(path, "truncated PLY file (no end_header)");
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
          in.seekg(p.Size, std::ios::cur);
          left -= p.Size;
          continue;
        }
        unsigned char b[4] = { 0, 0, 0, 0 };
        in.read(reinterpret_cast<char*>(b), p.CountSize);
        left -= p.CountSize;
        std::uint32_t u = 0;
        for (int k = 0; k < p.CountSize; ++k)
        {
          u |= std::uint32_t(b[k]) << (8 * (little ? k : p.CountSize - 1 - k));
        }
        const int bits = 8 * p.CountSize;
        long long count = u;
        if (p.CountSigned && bits < 64 && (u >> (bits - 1)) != 0)
        {
          count -= 1LL << bits;
        }
        if (!in || count < 0 || count > left / p.Size)
        {
          Fail(path,
            "truncated PLY file (" + Plural(e.Name).substr(0, 40) + " " + std::to_string(i) +
              " has a list of " + std::to_string(count) + " items)");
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
  const std::string& line)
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
      CheckPlyLine(path, e, i, line);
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

// Each declaration's count against the bytes after it: ASCII numbers take 2 bytes (a digit
// and a separator); binary ones their type's size (cell ids at least 4, data values 1);
// POINTS declares 3 numbers per point.
void CheckLegacyVtk(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  const long long size = FileSize(in);
  std::string line;
  bool ascii = true;
  for (int n = 0; std::getline(in, line); ++n)
  {
    if (n == 2)
    {
      ascii = line.compare(0, 5, "ASCII") == 0;
    }
    std::istringstream words(line);
    std::string key, count, type;
    words >> key >> count >> type;
    const bool cells =
      key == "POLYGONS" || key == "VERTICES" || key == "LINES" || key == "TRIANGLE_STRIPS";
    const int perItem = key == "POINTS" ? 3 : 1;
    if (!cells && key != "POINTS" && key != "POINT_DATA" && key != "CELL_DATA")
    {
      continue;
    }
    if (cells)
    {
      count = type; // the size of the connectivity list
    }
    long long declared = 0;
    const long long at = in.tellg() < 0 ? size : static_cast<long long>(in.tellg());
    const long long room = size - at + 1;
    const int binaryBytes = key == "POINTS" ? std::max(1, PlyTypeSize(VtkToPlyType(type)))
      : cells                               ? 4
                                            : 1;
    const long long bytes = perItem * (ascii ? 2 : binaryBytes);
    if (!ToCount(count, declared) || declared > room / bytes)
    {
      Fail(path,
        "truncated VTK file (the header says " + count + " " +
          (key == "POINTS"                                ? "points"
              : key == "POINT_DATA" || key == "CELL_DATA" ? "values"
                                                          : "cell ids") +
          " in " + key + "; the file holds at most " + std::to_string(room / bytes) + ")");
    }
  }
}
}

void CheckDeclaredSizes(const std::string& path, const std::string& ext)
{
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
