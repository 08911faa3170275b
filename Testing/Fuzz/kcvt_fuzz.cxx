// A deterministic mutation fuzzer of kcvt's readers (DESIGN §17).
//
// usage: kcvt_fuzz WORKDIR [--cases N] [--seed S] [--jobs J] [--timeout SECONDS]
//                          [--memory-mb MB] [--keep]
//
// Small valid surfaces in every format kcvt reads are written, then mutated (bit flips,
// truncations, huge, negative and NaN numbers, out-of-range indices, garbage headers, chunk
// deletions and copies) with a fixed seed. Each case runs `kcvt convert CASE OUT.off` — the
// kcvt code itself (kcvtcli::RunCommandLine), in a forked child, so a case costs no exec —
// under a CPU alarm and (without AddressSanitizer) an address-space limit. A case passes
// when the child exits with status 0 (only warning lines on stderr) or 1 (exactly one
// "kcvt: error: CASE: ..." line), within the time and memory limits. Failing cases are kept
// in WORKDIR/failures/ and the exit status is 1.
#include "kcvt_cli.h"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#if defined(__SANITIZE_ADDRESS__)
#define KCVT_FUZZ_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define KCVT_FUZZ_ASAN 1
#endif
#endif

namespace
{
using Bytes = std::string;

struct Seed
{
  std::string Name; // file name, with the extension that picks the reader
  Bytes Data;
  bool Binary;
};

// ------------------------------------------------------------------------ seed files
// An octahedron: closed, genus 0, 6 points and 8 triangles.
const double kPoints[6][3] = { { 1, 0, 0 },
  { -1, 0, 0 },
  { 0, 1, 0 },
  { 0, -1, 0 },
  { 0, 0, 1 },
  { 0, 0, -1 } };
const int kFaces[8][3] = { { 0, 2, 4 },
  { 2, 1, 4 },
  { 1, 3, 4 },
  { 3, 0, 4 },
  { 2, 0, 5 },
  { 1, 2, 5 },
  { 3, 1, 5 },
  { 0, 3, 5 } };

std::string Text(const char* head, const char* pointFormat, const char* faceFormat)
{
  std::string s = head;
  char line[256];
  for (const auto& p : kPoints)
  {
    std::snprintf(line, sizeof line, pointFormat, p[0], p[1], p[2]);
    s += line;
  }
  for (const auto& f : kFaces)
  {
    std::snprintf(line, sizeof line, faceFormat, f[0], f[1], f[2]);
    s += line;
  }
  return s;
}

void PutWord(Bytes& b, std::uint32_t w, bool big)
{
  for (int k = 0; k < 4; ++k)
  {
    b += static_cast<char>((w >> (8 * (big ? 3 - k : k))) & 0xff);
  }
}
void PutFloat(Bytes& b, float f, bool big)
{
  std::uint32_t w = 0;
  std::memcpy(&w, &f, 4);
  PutWord(b, w, big);
}

Bytes BinaryOff()
{
  Bytes b = "OFF BINARY\n";
  for (std::uint32_t n : { 6u, 8u, 0u })
  {
    PutWord(b, n, true);
  }
  for (const auto& p : kPoints)
  {
    for (double x : p)
    {
      PutFloat(b, static_cast<float>(x), true);
    }
  }
  for (const auto& f : kFaces)
  {
    for (std::uint32_t w :
      { 3u, std::uint32_t(f[0]), std::uint32_t(f[1]), std::uint32_t(f[2]), 0u })
    {
      PutWord(b, w, true);
    }
  }
  return b;
}

Bytes BinaryPly()
{
  Bytes b = "ply\nformat binary_little_endian 1.0\nelement vertex 6\nproperty float x\n"
            "property float y\nproperty float z\nelement face 8\n"
            "property list uchar int vertex_indices\nend_header\n";
  for (const auto& p : kPoints)
  {
    for (double x : p)
    {
      PutFloat(b, static_cast<float>(x), false);
    }
  }
  for (const auto& f : kFaces)
  {
    b += '\3';
    for (int k = 0; k < 3; ++k)
    {
      PutWord(b, static_cast<std::uint32_t>(f[k]), false);
    }
  }
  return b;
}

Bytes BinaryStl()
{
  Bytes b(80, ' ');
  PutWord(b, 8, false);
  for (const auto& f : kFaces)
  {
    for (int k = 0; k < 12; ++k)
    {
      PutFloat(b, k < 3 ? 0.f : static_cast<float>(kPoints[f[(k - 3) / 3]][(k - 3) % 3]), false);
    }
    b += std::string(2, '\0');
  }
  return b;
}

Bytes AsciiStl()
{
  std::string s = "solid octa\n";
  char line[256];
  for (const auto& f : kFaces)
  {
    s += " facet normal 0 0 0\n  outer loop\n";
    for (int k = 0; k < 3; ++k)
    {
      const double* p = kPoints[f[k]];
      std::snprintf(line, sizeof line, "   vertex %g %g %g\n", p[0], p[1], p[2]);
      s += line;
    }
    s += "  endloop\n endfacet\n";
  }
  return s + "endsolid octa\n";
}

Bytes BinaryLegacyVtk()
{
  Bytes b = "# vtk DataFile Version 3.0\noctahedron\nBINARY\nDATASET POLYDATA\nPOINTS 6 float\n";
  for (const auto& p : kPoints)
  {
    for (double x : p)
    {
      PutFloat(b, static_cast<float>(x), true);
    }
  }
  b += "\nPOLYGONS 8 32\n";
  for (const auto& f : kFaces)
  {
    for (std::uint32_t w : { 3u, std::uint32_t(f[0]), std::uint32_t(f[1]), std::uint32_t(f[2]) })
    {
      PutWord(b, w, true);
    }
  }
  return b + "\n";
}

std::vector<Seed> MakeSeeds()
{
  const char* v = "%g %g %g\n";
  const char* f = "3 %d %d %d\n";
  std::vector<Seed> seeds = {
    { "off", Text("OFF\n6 8 0\n", v, f), false },
    { "off", Text("COFF\n# colours\n6 8 0\n", "%g %g %g 255 128 0 255\n", f), false },
    { "off", Text("NOFF\n6 8 0\n", "%g %g %g 0 0 1\n", "3 %d %d %d 1 0 0\n"), false },
    { "off", Text("STC4nOFF\n3\n6 8 0\n", "%g %g %g 1 0.5 0.5 0.5 0 1\n", f), false },
    { "off", BinaryOff(), true },
    { "ply",
      Text("ply\nformat ascii 1.0\nelement vertex 6\nproperty float x\nproperty float y\n"
           "property float z\nelement face 8\nproperty list uchar int vertex_indices\n"
           "end_header\n",
        v,
        f),
      false },
    { "ply", BinaryPly(), true },
    { "obj", Text("# octahedron\n", "v %g %g %g\n", "f %d %d %d\n"), false },
    { "stl", AsciiStl(), false },
    { "stl", BinaryStl(), true },
    { "vtk",
      Text("# vtk DataFile Version 3.0\noctahedron\nASCII\nDATASET POLYDATA\nPOINTS 6 float\n",
        v,
        "") +
        Text("POLYGONS 8 32\n", "", f),
      false },
    { "vtk", BinaryLegacyVtk(), true },
  };
  seeds.push_back({ "vtp",
    "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" "
    "byte_order=\"LittleEndian\">\n<PolyData>\n<Piece NumberOfPoints=\"6\" NumberOfVerts=\"0\" "
    "NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"8\">\n<Points>\n"
    "<DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">\n" +
      Text("", v, "") +
      "</DataArray>\n</Points>\n<Polys>\n"
      "<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n" +
      Text("", "", "%d %d %d\n") +
      "</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n"
      "3 6 9 12 15 18 21 24\n</DataArray>\n</Polys>\n</Piece>\n</PolyData>\n</VTKFile>\n",
    false });
  // OBJ indices start at 1.
  std::string& obj = seeds[7].Data;
  for (std::size_t at = obj.find("\nf "); at != std::string::npos; at = obj.find("\nf ", at + 1))
  {
    std::istringstream s(obj.substr(at + 3, obj.find('\n', at + 1) - at - 3));
    int a = 0, b = 0, c = 0;
    s >> a >> b >> c;
    const std::string line =
      "f " + std::to_string(a + 1) + " " + std::to_string(b + 1) + " " + std::to_string(c + 1);
    obj.replace(at + 1, obj.find('\n', at + 1) - at - 1, line);
  }
  return seeds;
}

// ------------------------------------------------------------------------ mutations
struct Mutator
{
  std::mt19937_64 Random;
  std::uint64_t Below(std::uint64_t n) { return n == 0 ? 0 : Random() % n; }

  // A number token of a text file replaced by a hostile value.
  void HostileNumber(Bytes& b)
  {
    static const char* const values[] = { "999999999",
      "-1",
      "2147483647",
      "2147483648",
      "4294967295",
      "-2147483648",
      "99999999999999999999",
      "nan",
      "-inf",
      "1e308",
      "1e-320",
      "0",
      "3.5",
      "-0",
      "65535",
      "7" };
    std::vector<std::size_t> starts;
    for (std::size_t i = 0; i < b.size(); ++i)
    {
      const bool digit = (b[i] >= '0' && b[i] <= '9') || b[i] == '-';
      if (digit && (i == 0 || std::isspace(static_cast<unsigned char>(b[i - 1]))))
      {
        starts.push_back(i);
      }
    }
    if (starts.empty())
    {
      return;
    }
    const std::size_t at = starts[Below(starts.size())];
    std::size_t end = at;
    while (end < b.size() && !std::isspace(static_cast<unsigned char>(b[end])))
    {
      ++end;
    }
    b.replace(at, end - at, values[Below(sizeof values / sizeof *values)]);
  }
  // A 32-bit word of a binary file replaced by a hostile value.
  void HostileWord(Bytes& b)
  {
    static const std::uint32_t words[] = { 0x7fffffffu,
      0xffffffffu,
      0x3b9ac9ffu,
      0x80000000u,
      0x7fc00000u /* NaN */,
      0x7f800000u /* inf */,
      0x00010000u,
      0xffff0000u,
      6u,
      0u };
    if (b.size() < 4)
    {
      return;
    }
    const std::size_t at = Below(b.size() - 3);
    PutWordAt(b, at, words[Below(sizeof words / sizeof *words)], Below(2) == 0);
  }
  static void PutWordAt(Bytes& b, std::size_t at, std::uint32_t w, bool big)
  {
    Bytes word;
    PutWord(word, w, big);
    b.replace(at, 4, word);
  }
  void Apply(Bytes& b, bool binary)
  {
    const int kind = static_cast<int>(Below(9));
    const std::size_t n = b.size();
    switch (kind)
    {
      case 0: // bit flips
        for (std::uint64_t k = 0, m = 1 + Below(8); k < m && n > 0; ++k)
        {
          b[Below(n)] ^= static_cast<char>(1u << Below(8));
        }
        break;
      case 1: // truncation
        b.resize(Below(n + 1));
        break;
      case 2: // huge, negative, NaN or out-of-range numbers
      case 3:
        binary&& Below(2) == 0 ? HostileWord(b) : HostileNumber(b);
        break;
      case 4: // garbage header
      {
        static const char* const heads[] = { "ply\n",
          "OFF\n",
          "COFF BINARY\n",
          "solid \n",
          "<?xml version=\"1.0\"?>\n",
          "# vtk DataFile Version 5.1\n",
          "\x89PNG\r\n",
          "" };
        const std::size_t cut = std::min<std::size_t>(n, Below(24));
        Bytes head = heads[Below(sizeof heads / sizeof *heads)];
        for (std::uint64_t k = 0, m = Below(12); k < m; ++k)
        {
          head += static_cast<char>(Below(256));
        }
        b.replace(0, cut, head);
        break;
      }
      case 5: // a chunk deleted
      {
        const std::size_t at = Below(n + 1);
        b.erase(at, Below(n - at + 1));
        break;
      }
      case 6: // a chunk copied elsewhere
      {
        const std::size_t at = Below(n + 1), len = Below(std::min<std::size_t>(n - at, 64) + 1);
        b.insert(Below(n + 1), b.substr(at, len));
        break;
      }
      case 7: // random bytes inserted
      {
        Bytes junk;
        for (std::uint64_t k = 0, m = 1 + Below(16); k < m; ++k)
        {
          junk += static_cast<char>(Below(256));
        }
        b.insert(Below(n + 1), junk);
        break;
      }
      default: // two mutations
        Apply(b, binary);
        Apply(b, binary);
        break;
    }
  }
};

// ------------------------------------------------------------------------ running
struct Options
{
  std::string Work;
  long Cases = 3000;
  std::uint64_t SeedValue = 1;
  int Jobs = 2;
  int Timeout = 5;
  long MemoryMB = 1024;
  bool Keep = false;
};

struct Outcome
{
  int Status = -1; // exit status; -1 when signalled
  int Signal = 0;
  std::vector<std::string> Lines;
  double Seconds = 0;
  long ExtraRssKB = 0;
};

long RssKB()
{
  struct rusage u;
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

long VmSizeBytes()
{
  std::ifstream status("/proc/self/statm");
  long pages = 0;
  status >> pages;
  return pages * sysconf(_SC_PAGESIZE);
}

// The child: limits, stderr to a file, then kcvt itself.
[[noreturn]] void RunChild(const Options& o, const std::string& file, const std::string& err)
{
  const int fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  ::dup2(fd, 2);
  ::close(fd);
  const int null = ::open("/dev/null", O_WRONLY);
  ::dup2(null, 1);
  ::close(null);
  struct rlimit cpu = { static_cast<rlim_t>(o.Timeout), static_cast<rlim_t>(o.Timeout + 1) };
  setrlimit(RLIMIT_CPU, &cpu);
  alarm(static_cast<unsigned>(o.Timeout)); // wall clock too
#ifndef KCVT_FUZZ_ASAN
  // ASan reserves terabytes of shadow address space: its builds use ASAN_OPTIONS
  // (max_allocation_size_mb, allocator_may_return_null) instead, and the RSS is checked.
  const rlim_t as = static_cast<rlim_t>(VmSizeBytes() + (o.MemoryMB << 20));
  struct rlimit mem = { as, as };
  setrlimit(RLIMIT_AS, &mem);
#endif
  const int status = kcvtcli::RunCommandLine({ "convert", file, file + ".out.off" });
  std::fflush(nullptr);
  _exit(status);
}

std::vector<std::string> ReadLines(const std::string& path)
{
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);)
  {
    lines.push_back(l);
  }
  return lines;
}

// Empty when the outcome is right; else what is wrong.
std::string Judge(const Options& o, const std::string& file, const Outcome& r)
{
  if (r.Status < 0)
  {
    return r.Signal == SIGALRM || r.Signal == SIGXCPU
      ? "timed out"
      : "killed by signal " + std::to_string(r.Signal);
  }
  if (r.ExtraRssKB > (o.MemoryMB << 10))
  {
    return "used " + std::to_string(r.ExtraRssKB >> 10) + " MB";
  }
  if (r.Status == 0)
  {
    for (const std::string& l : r.Lines)
    {
      if (l.compare(0, 15, "kcvt: warning: ") != 0)
      {
        return "status 0 with a stderr line that is not a warning: " + l;
      }
    }
    return "";
  }
  if (r.Status != 1)
  {
    return "exit status " + std::to_string(r.Status);
  }
  if (r.Lines.size() != 1)
  {
    return "status 1 with " + std::to_string(r.Lines.size()) + " lines on stderr";
  }
  if (r.Lines[0].compare(0, 13 + file.size(), "kcvt: error: " + file) != 0)
  {
    return "the error line does not name the file: " + r.Lines[0];
  }
  return "";
}

struct Running
{
  std::string File, Format;
  std::chrono::steady_clock::time_point Start;
};

int Run(const Options& o)
{
  ::mkdir(o.Work.c_str(), 0755);
  ::mkdir((o.Work + "/failures").c_str(), 0755);
  std::vector<Seed> seeds = MakeSeeds();
  // kcvt's own binary (zlib-compressed) .vtp, written from the OFF seed.
  const std::string off = o.Work + "/seed.off", vtp = o.Work + "/seed.vtp";
  std::ofstream(off, std::ios::binary) << seeds[0].Data;
  if (kcvtcli::RunCommandLine({ "convert", off, vtp }) != 0)
  {
    std::cerr << "kcvt_fuzz: cannot write the .vtp seed\n";
    return 1;
  }
  std::ifstream in(vtp, std::ios::binary);
  seeds.push_back({ "vtp", Bytes(std::istreambuf_iterator<char>(in), {}), true });
  Mutator m{ std::mt19937_64(o.SeedValue) };
  const long baseRss = RssKB();
  std::map<pid_t, Running> running;
  std::map<std::string, long> cases, ok, rejected;
  long failures = 0;
  double slowest = 0;
  long mostRss = 0;
  std::string slowestCase;
  const auto reap = [&]()
  {
    int status = 0;
    struct rusage usage;
    const pid_t pid = wait4(-1, &status, 0, &usage);
    if (running.count(pid) == 0)
    {
      return;
    }
    const Running job = running.at(pid);
    running.erase(pid);
    Outcome r;
    r.Status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.Signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
    r.Lines = ReadLines(job.File + ".err");
    r.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - job.Start).count();
    r.ExtraRssKB = std::max(0L, usage.ru_maxrss - baseRss);
    mostRss = std::max(mostRss, r.ExtraRssKB);
    if (r.Seconds > slowest)
    {
      slowest = r.Seconds;
      slowestCase = job.File;
    }
    const std::string wrong = Judge(o, job.File, r);
    if (!wrong.empty())
    {
      ++failures;
      const std::string kept = o.Work + "/failures/" + job.File.substr(job.File.rfind('/') + 1);
      std::rename(job.File.c_str(), kept.c_str());
      std::cout << "FAILED " << kept << ": " << wrong << "\n";
      for (const std::string& l : r.Lines)
      {
        std::cout << "  | " << l.substr(0, 300) << "\n";
      }
    }
    else
    {
      (r.Status == 0 ? ok : rejected)[job.Format]++;
      if (!o.Keep)
      {
        std::remove(job.File.c_str());
      }
    }
    std::remove((job.File + ".err").c_str());
    std::remove((job.File + ".out.off").c_str());
  };
  for (long i = 0; i < o.Cases; ++i)
  {
    const Seed& s = seeds[static_cast<std::size_t>(i) % seeds.size()];
    Bytes data = s.Data;
    m.Apply(data, s.Binary);
    const std::string file = o.Work + "/case" + std::to_string(i) + "." + s.Name;
    std::ofstream(file, std::ios::binary) << data;
    cases[s.Name]++;
    while (static_cast<int>(running.size()) >= o.Jobs)
    {
      reap();
    }
    std::cout.flush();
    std::fflush(nullptr);
    const pid_t pid = fork();
    if (pid == 0)
    {
      RunChild(o, file, file + ".err");
    }
    running[pid] = { file, s.Name, std::chrono::steady_clock::now() };
  }
  while (!running.empty())
  {
    reap();
  }
  for (const auto& [format, n] : cases)
  {
    std::cout << "fuzz: ." << format << ": " << n << " cases, " << ok[format] << " read, "
              << rejected[format] << " rejected with one line\n";
  }
  std::cout << "fuzz: " << o.Cases << " cases (seed " << o.SeedValue << "), " << failures
            << " failures; slowest case " << slowest << " s (" << slowestCase
            << "), largest extra RSS " << (mostRss >> 10) << " MB\n";
  return failures == 0 ? 0 : 1;
}
}

int main(int argc, char* argv[])
{
  kcvtcli::InstallOutputWindow();
  Options o;
  std::vector<std::string> args(argv + 1, argv + argc);
  for (std::size_t i = 0; i < args.size(); ++i)
  {
    const std::string& a = args[i];
    const auto value = [&]() { return i + 1 < args.size() ? args[++i] : std::string("0"); };
    if (a == "--cases")
      o.Cases = std::stol(value());
    else if (a == "--seed")
      o.SeedValue = std::stoull(value());
    else if (a == "--jobs")
      o.Jobs = std::max(1, std::stoi(value()));
    else if (a == "--timeout")
      o.Timeout = std::stoi(value());
    else if (a == "--memory-mb")
      o.MemoryMB = std::stol(value());
    else if (a == "--keep")
      o.Keep = true;
    else
      o.Work = a;
  }
  if (o.Work.empty())
  {
    std::cerr << "usage: kcvt_fuzz WORKDIR [--cases N] [--seed S] [--jobs J] [--timeout S] "
                 "[--memory-mb MB] [--keep]\n";
    return 2;
  }
  return Run(o);
}
