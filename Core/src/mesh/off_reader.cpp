// The OFF family reader (DESIGN §17): the header keyword [ST][C][N][4][n]OFF, an ASCII or a
// binary body, and no count trusted beyond what the file size can hold.
#include "kcvt/errors.h"
#include "kcvt/mesh_io.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <string_view>

namespace kcvt
{

namespace
{

[[noreturn]] void fail(const std::string& path, const std::string& what)
{
  throw IOError(path + ": " + what);
}

// What the header keyword and the counts say.
struct OffHeader
{
  bool st = false, color = false, normal = false, homogeneous = false, ndim = false;
  bool binary = false, little_endian = false;
  long long dim = 3, nv = -1, nf = 0;
  // Numbers of a vertex before its colour (position, normal) and after it (texture).
  long long coords() const { return dim + (homogeneous ? 1 : 0); }
  long long before_color() const { return coords() + (normal ? dim : 0); }
  long long after_color() const { return st ? 2 : 0; }
};

// Parses "[ST][C][N][4][n]OFF" (prefixes in any order, each once); "OFF5000" (the vertex
// count glued to the keyword) is seen in the wild.
bool parse_keyword(std::string_view t, OffHeader& h)
{
  const std::size_t at = t.find("OFF");
  if (at == std::string_view::npos)
  {
    return false;
  }
  std::string_view prefix = t.substr(0, at);
  while (!prefix.empty())
  {
    bool* flag = prefix.substr(0, 2) == "ST" ? &h.st
      : prefix[0] == 'C'                     ? &h.color
      : prefix[0] == 'N'                     ? &h.normal
      : prefix[0] == '4'                     ? &h.homogeneous
      : prefix[0] == 'n'                     ? &h.ndim
                                             : nullptr;
    if (!flag || *flag)
    {
      return false;
    }
    *flag = true;
    prefix.remove_prefix(flag == &h.st ? 2 : 1);
  }
  const std::string_view glued = t.substr(at + 3);
  if (glued.empty())
  {
    return true;
  }
  const auto r = std::from_chars(glued.data(), glued.data() + glued.size(), h.nv);
  return r.ec == std::errc() && r.ptr == glued.data() + glued.size();
}

bool to_integer(std::string_view t, long long& v)
{
  if (!t.empty() && t[0] == '+')
  {
    t.remove_prefix(1);
  }
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  return r.ec == std::errc() && r.ptr == t.data() + t.size();
}

// Locale-independent (ParaView's GUI sets the user's locale, whose decimal separator may be
// a comma); "nan" and "inf" are numbers here: require_valid_input rejects them later.
bool to_double(std::string_view t, double& v)
{
  if (!t.empty() && t[0] == '+')
  {
    t.remove_prefix(1);
  }
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  if (r.ptr != t.data() + t.size() || r.ec == std::errc::invalid_argument)
  {
    return false;
  }
  if (r.ec == std::errc::result_out_of_range) // 1e400 is inf, 1e-400 is 0, as for strtod
  {
    v = std::strtod(std::string(t).c_str(), nullptr);
  }
  return true;
}

// Line-aware tokens of an ASCII OFF file: '#' starts a comment up to the end of its line,
// even glued to a number ("0#red").
class OffTokens
{
public:
  explicit OffTokens(std::istream& in)
    : in_(in)
  {
  }
  // The next token, across line ends; false at the end of the file.
  bool next(std::string_view& tok)
  {
    while (!this->on_line(tok))
    {
      if (!this->fill())
      {
        return false;
      }
    }
    return true;
  }
  // The next token if it is on the current line.
  bool on_line(std::string_view& tok)
  {
    while (pos_ < end_ && is_space(line_[pos_]))
    {
      ++pos_;
    }
    if (pos_ == end_)
    {
      return false;
    }
    const std::size_t b = pos_;
    while (pos_ < end_ && !is_space(line_[pos_]))
    {
      ++pos_;
    }
    tok = std::string_view(line_).substr(b, pos_ - b);
    return true;
  }
  bool peek_on_line(std::string_view& tok)
  {
    const std::size_t at = pos_;
    const bool found = this->on_line(tok);
    pos_ = at;
    return found;
  }
  void skip_line() { pos_ = end_; }
  // Bytes not read yet: the rest of the stream and of the current line.
  long long remaining(long long file_size) const
  {
    const auto at = static_cast<long long>(in_.tellg());
    return (at < 0 ? 0 : file_size - at) + static_cast<long long>(line_.size() - pos_);
  }

private:
  bool fill()
  {
    if (!std::getline(in_, line_))
    {
      return false;
    }
    end_ = std::min(line_.find('#'), line_.size());
    pos_ = 0;
    return true;
  }
  static bool is_space(char c) { return c == ' ' || (c >= '\t' && c <= '\r'); }
  std::istream& in_;
  std::string line_;
  std::size_t pos_ = 0, end_ = 0;
};

// ASCII numbers, each with the reader's messages.
struct AsciiBody
{
  OffTokens& tok;
  const std::string& path;

  std::string_view token(const char* what)
  {
    std::string_view t;
    if (!tok.next(t))
    {
      fail(path, std::string("truncated OFF file (expected ") + what + ")");
    }
    return t;
  }
  long long integer(const char* what)
  {
    const std::string_view t = this->token(what);
    long long v = 0;
    if (!to_integer(t, v))
    {
      fail(path, "bad OFF file ('" + std::string(t) + "' is not a valid " + what + ")");
    }
    return v;
  }
  double real(std::string_view t, const char* what)
  {
    double v = 0;
    if (!to_double(t, v))
    {
      fail(path, "bad OFF file ('" + std::string(t) + "' is not a valid " + what + ")");
    }
    return v;
  }
  double real(const char* what) { return this->real(this->token(what), what); }
};

// Fails unless the counts fit in \p room bytes at \p vbytes per vertex and \p fbytes per
// face (DESIGN §17: nothing is reserved from a count the file cannot hold).
void check_counts(const std::string& path,
  const OffHeader& h,
  long long room,
  long long vbytes,
  long long fbytes)
{
  if (h.nv < 0 || h.nf < 0)
  {
    fail(path,
      "bad OFF file (negative " + std::string(h.nv < 0 ? "vertex" : "face") + " count " +
        std::to_string(h.nv < 0 ? h.nv : h.nf) + ")");
  }
  room = std::max(room, 0LL);
  if (h.nv > room / vbytes)
  {
    fail(path,
      "truncated OFF file (the header says " + std::to_string(h.nv) +
        " vertices; the file holds at most " + std::to_string(room / vbytes) + ")");
  }
  const long long left = room - h.nv * vbytes;
  if (h.nf > left / fbytes)
  {
    fail(path,
      "truncated OFF file (the header says " + std::to_string(h.nf) +
        " faces; the file holds at most " + std::to_string(left / fbytes) + ")");
  }
  if (h.nv > std::numeric_limits<std::int32_t>::max())
  {
    fail(path, "bad OFF file (" + std::to_string(h.nv) + " vertices; at most 2147483647 are read)");
  }
}

void check_dimension(const std::string& path, const OffHeader& h)
{
  if (h.dim != 2 && h.dim != 3)
  {
    fail(path, "bad OFF file (dimension " + std::to_string(h.dim) + "; only 2 and 3 are read)");
  }
}

// The position of vertex \p v from its dim (+1 homogeneous) coordinates.
Vec3 to_point(const std::string& path, const OffHeader& h, const double* c, long long v)
{
  Vec3 p{ c[0], c[1], h.dim == 3 ? c[2] : 0.0 };
  if (h.homogeneous)
  {
    const double w = c[h.dim];
    if (w == 0)
    {
      fail(path, "bad OFF file (vertex " + std::to_string(v) + " has homogeneous coordinate 0)");
    }
    p = p * (1.0 / w);
  }
  return p;
}

// Colours as read (0..1 or 0..255; alpha NaN when absent) to RGBA in [0, 1]: integer
// colours are those of a file where some component exceeds 1.
void normalize_colors(std::vector<std::array<float, 4>>& colors)
{
  float top = 0;
  for (const auto& c : colors)
  {
    top = std::max({ top, c[0], c[1], c[2], std::isnan(c[3]) ? 0.f : c[3] });
  }
  const float scale = top > 1 ? 1.f / 255 : 1.f;
  for (auto& c : colors)
  {
    c[3] = std::isnan(c[3]) ? 1.f / scale : c[3];
    for (float& x : c)
    {
      x = std::isnan(x) ? 0.f : std::clamp(x * scale, 0.f, 1.f);
    }
  }
}

// Appends the fan of a polygon's corners (first, prev, next) to the mesh.
struct FanBuilder
{
  const std::string& path;
  long long nv;
  long long f = 0, corner = 0;
  std::uint32_t first = 0, prev = 0;
  void add(long long idx, std::vector<Triangle>& out)
  {
    if (idx < 0 || idx >= nv)
    {
      fail(path,
        "face " + std::to_string(f) + " refers to vertex " + std::to_string(idx) + " of " +
          std::to_string(nv));
    }
    const auto v = static_cast<std::uint32_t>(idx);
    if (corner >= 2)
    {
      out.push_back({ first, prev, v });
    }
    first = corner == 0 ? v : first;
    prev = v;
    ++corner;
  }
};

void read_ascii_vertex(AsciiBody& in, const OffHeader& h, long long v, OFFContents& out)
{
  double c[4] = { 0, 0, 0, 1 };
  for (long long k = 0; k < h.coords(); ++k)
  {
    c[k] = in.real("coordinate");
  }
  for (long long k = 0; k < (h.normal ? h.dim : 0); ++k)
  {
    (void)in.real("normal component");
  }
  out.mesh.points.push_back(to_point(in.path, h, c, v));
  if (!h.color && !h.st)
  {
    return;
  }
  // The colour has 3 or 4 components (or none): what the line holds before the texture.
  std::string_view rest[8];
  std::size_t n = 0;
  while (n < 8 && in.tok.on_line(rest[n]))
  {
    ++n;
  }
  in.tok.skip_line();
  const std::size_t ncolor = n - std::min<std::size_t>(n, h.after_color());
  if (n < static_cast<std::size_t>(h.after_color()) ||
    (h.color ? ncolor != 3 && ncolor != 4 : ncolor != 0))
  {
    fail(in.path,
      "bad OFF file (vertex " + std::to_string(v) + " has " + std::to_string(n) +
        " numbers after its position; the header '" + std::string(h.color ? "C" : "") +
        (h.st ? "ST" : "") + "OFF' needs " + (h.color ? "a colour (3 or 4)" : "") +
        (h.color && h.st ? " then " : "") + (h.st ? "2 texture coordinates" : "") + ")");
  }
  if (h.color)
  {
    std::array<float, 4> rgba{ 0, 0, 0, std::numeric_limits<float>::quiet_NaN() };
    for (std::size_t k = 0; k < ncolor; ++k)
    {
      rgba[k] = static_cast<float>(in.real(rest[k], "colour component"));
    }
    out.color_components = std::max(out.color_components, static_cast<int>(ncolor));
    out.colors.push_back(rgba);
  }
}

void read_ascii_body(OffTokens& tok,
  const std::string& path,
  long long size,
  OffHeader& h,
  OFFContents& out)
{
  AsciiBody in{ tok, path };
  if (h.ndim)
  {
    h.dim = in.integer("dimension");
    check_dimension(path, h);
  }
  h.nv = h.nv >= 0 ? h.nv : in.integer("vertex count");
  h.nf = in.integer("face count");
  (void)in.integer("edge count");
  // Each number takes a digit and a separator (the last one none): 2 bytes.
  const long long per_vertex = h.before_color() + (h.color ? 3 : 0) + h.after_color();
  check_counts(path, h, tok.remaining(size) + 1, 2 * per_vertex, 8);
  out.mesh.points.reserve(static_cast<std::size_t>(h.nv));
  for (long long v = 0; v < h.nv; ++v)
  {
    read_ascii_vertex(in, h, v, out);
  }
  out.mesh.triangles.reserve(static_cast<std::size_t>(h.nf));
  for (long long f = 0; f < h.nf; ++f)
  {
    const long long k = in.integer("face size");
    if (k < 3)
    {
      fail(path, "face " + std::to_string(f) + " has fewer than 3 corners");
    }
    FanBuilder fan{ path, h.nv, f };
    for (long long c = 0; c < k; ++c)
    {
      fan.add(in.integer("vertex index"), out.mesh.triangles);
    }
    tok.skip_line(); // a face colour
    out.polygons_split += k > 3 ? 1 : 0;
  }
}

// Binary OFF: 32-bit integers and floats, big-endian as Geomview and CGAL write them.
class BinaryBody
{
public:
  BinaryBody(std::vector<unsigned char> bytes, const std::string& path)
    : bytes_(std::move(bytes))
    , path_(path)
  {
  }
  bool little_endian = false;
  std::uint32_t word(std::size_t at) const
  {
    std::uint32_t w = 0;
    for (int k = 0; k < 4; ++k)
    {
      const std::uint32_t b = bytes_[at + static_cast<std::size_t>(k)];
      w |= little_endian ? b << (8 * k) : b << (8 * (3 - k));
    }
    return w;
  }
  std::uint32_t next_word(const char* what)
  {
    if (bytes_.size() - at_ < 4)
    {
      fail(path_, std::string("truncated OFF file (expected ") + what + ")");
    }
    at_ += 4;
    return this->word(at_ - 4);
  }
  long long integer(const char* what) { return static_cast<std::int32_t>(this->next_word(what)); }
  double real(const char* what)
  {
    const std::uint32_t w = this->next_word(what);
    float f = 0;
    std::memcpy(&f, &w, 4);
    return f;
  }
  long long left() const { return static_cast<long long>(bytes_.size() - at_); }
  std::size_t at() const { return at_; }
  void skip(std::size_t n) { at_ += n; }

private:
  std::vector<unsigned char> bytes_;
  std::size_t at_ = 0;
  const std::string& path_;
};

// Reads the counts with the byte order that fits the file (big-endian unless only
// little-endian does), then checks them.
void read_binary_counts(BinaryBody& in, const std::string& path, OffHeader& h)
{
  const auto vertex_bytes = [](const OffHeader& g)
  { return 4 * (g.before_color() + (g.color ? 4 : 0) + g.after_color()); };
  const std::size_t first = h.ndim ? 4 : 0;
  if (in.left() < static_cast<long long>(first + 12))
  {
    fail(path, "truncated OFF file (expected the binary counts)");
  }
  const auto fits = [&](OffHeader& g)
  {
    g.dim = h.ndim ? static_cast<std::int32_t>(in.word(0)) : 3;
    g.nv = static_cast<std::int32_t>(in.word(first));
    g.nf = static_cast<std::int32_t>(in.word(first + 4));
    const long long room = in.left() - static_cast<long long>(first) - 12;
    const long long vbytes = vertex_bytes(g);
    return (g.dim == 2 || g.dim == 3) && g.nv >= 0 && g.nf >= 0 && g.nv <= room / vbytes &&
      g.nf <= (room - g.nv * vbytes) / 20;
  };
  OffHeader little = h;
  in.little_endian = true;
  const bool little_fits = fits(little);
  in.little_endian = false;
  if (!fits(h) && little_fits)
  {
    h = little;
    in.little_endian = true;
  }
  check_dimension(path, h);
  in.skip(first + 12);
  check_counts(path, h, in.left(), vertex_bytes(h), 20);
}

void read_binary_body(std::istream& stream,
  const std::string& path,
  long long size,
  OffHeader& h,
  OFFContents& out)
{
  const auto at = static_cast<long long>(stream.tellg());
  std::vector<unsigned char> bytes(static_cast<std::size_t>(at < 0 ? 0 : size - at));
  stream.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  BinaryBody in(std::move(bytes), path);
  read_binary_counts(in, path, h);
  out.mesh.points.reserve(static_cast<std::size_t>(h.nv));
  for (long long v = 0; v < h.nv; ++v)
  {
    double c[4] = { 0, 0, 0, 1 };
    for (long long k = 0; k < h.coords(); ++k)
    {
      c[k] = in.real("coordinate");
    }
    in.skip(static_cast<std::size_t>(4 * (h.normal ? h.dim : 0)));
    out.mesh.points.push_back(to_point(path, h, c, v));
    if (h.color)
    {
      std::array<float, 4> rgba{};
      for (float& x : rgba)
      {
        x = static_cast<float>(in.real("colour component"));
      }
      out.colors.push_back(rgba);
      out.color_components = 4;
    }
    in.skip(static_cast<std::size_t>(4 * h.after_color()));
  }
  out.mesh.triangles.reserve(static_cast<std::size_t>(h.nf));
  for (long long f = 0; f < h.nf; ++f)
  {
    const long long k = in.integer("face size");
    if (k < 3)
    {
      fail(path, "face " + std::to_string(f) + " has fewer than 3 corners");
    }
    if (k > in.left() / 4)
    {
      fail(path,
        "truncated OFF file (face " + std::to_string(f) + " says " + std::to_string(k) +
          " corners)");
    }
    FanBuilder fan{ path, h.nv, f };
    for (long long c = 0; c < k; ++c)
    {
      fan.add(in.integer("vertex index"), out.mesh.triangles);
    }
    const long long ncolor = in.integer("face colour size");
    if (ncolor < 0 || ncolor > 4 || 4 * ncolor > in.left())
    {
      fail(path,
        "bad OFF file (face " + std::to_string(f) + " has " + std::to_string(ncolor) +
          " colour components)");
    }
    in.skip(static_cast<std::size_t>(4 * ncolor));
    out.polygons_split += k > 3 ? 1 : 0;
  }
}

} // namespace

OFFContents read_off_contents(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    throw IOError(path + ": cannot open the file");
  }
  in.seekg(0, std::ios::end);
  const auto size = static_cast<long long>(in.tellg());
  in.seekg(0, std::ios::beg);
  OffTokens tok(in);
  std::string_view keyword;
  if (size <= 0 || !tok.next(keyword))
  {
    throw IOError(path + ": empty file");
  }
  OffHeader h;
  if (!parse_keyword(keyword, h))
  {
    const std::string shown(keyword.substr(0, 40));
    throw IOError(path + ": not an OFF file (header '" + shown + "')");
  }
  std::string_view word;
  OFFContents out;
  if (h.nv < 0 && tok.peek_on_line(word) && word == "BINARY")
  {
    h.binary = out.binary = true;
    tok.skip_line();
    read_binary_body(in, path, size, h, out);
  }
  else
  {
    read_ascii_body(tok, path, size, h, out);
  }
  normalize_colors(out.colors);
  return out;
}

} // namespace kcvt
