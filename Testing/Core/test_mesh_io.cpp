// The OFF family reader (DESIGN §17): every header variant, binary OFF, colours, comments,
// and headers whose counts the file cannot hold.
#include "kcvt/errors.h"
#include "kcvt/mesh_io.h"
#include "kcvt/primitives.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

using namespace kcvt;

namespace
{
// An octahedron: 6 points on the axes, 8 triangles.
const double kP[6][3] = { { 1, 0, 0 },
  { -1, 0, 0 },
  { 0, 1, 0 },
  { 0, -1, 0 },
  { 0, 0, 1 },
  { 0, 0, -1 } };
const int kF[8][3] = { { 0, 2, 4 },
  { 2, 1, 4 },
  { 1, 3, 4 },
  { 3, 0, 4 },
  { 2, 0, 5 },
  { 1, 2, 5 },
  { 3, 1, 5 },
  { 0, 3, 5 } };

std::string Write(const std::string& name, const std::string& bytes)
{
  const std::string path = ::testing::TempDir() + "kcvt_io_" + name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

// "HEADER\n6 8 0\n" then each vertex as "x y z" + vertex_extra(i), each face + face_extra.
std::string Octahedron(const std::string& header,
  const std::string& vertexExtra,
  const std::string& faceExtra = "",
  double scale = 1)
{
  std::string s = header + "\n6 8 0\n";
  for (const auto& p : kP)
  {
    for (double x : p)
    {
      s += std::to_string(scale * x) + " ";
    }
    s += vertexExtra + "\n";
  }
  for (const auto& f : kF)
  {
    s += "3 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) +
      faceExtra + "\n";
  }
  return s;
}

void ExpectOctahedron(const TriangleMesh& m)
{
  ASSERT_EQ(m.n_vertices(), 6u);
  ASSERT_EQ(m.n_faces(), 8u);
  for (std::size_t v = 0; v < 6; ++v)
  {
    EXPECT_EQ(m.points[v], (Vec3{ kP[v][0], kP[v][1], kP[v][2] })) << "vertex " << v;
  }
  for (std::size_t f = 0; f < 8; ++f)
  {
    EXPECT_EQ(m.triangles[f],
      (Triangle{ std::uint32_t(kF[f][0]), std::uint32_t(kF[f][1]), std::uint32_t(kF[f][2]) }));
  }
}

std::string What(const std::string& path)
{
  try
  {
    (void)read_off_contents(path);
  }
  catch (const IOError& e)
  {
    return e.what();
  }
  return "no error";
}

void PutWord(std::string& b, std::uint32_t w, bool big)
{
  for (int k = 0; k < 4; ++k)
  {
    b += static_cast<char>((w >> (8 * (big ? 3 - k : k))) & 0xff);
  }
}
void PutFloat(std::string& b, float f, bool big)
{
  std::uint32_t w = 0;
  std::memcpy(&w, &f, 4);
  PutWord(b, w, big);
}

// Binary OFF of the octahedron; \p color adds RGBA floats to each vertex.
std::string BinaryOctahedron(const std::string& header, bool big, bool color)
{
  std::string b = header + " BINARY\n";
  for (std::uint32_t n : { 6u, 8u, 0u })
  {
    PutWord(b, n, big);
  }
  for (const auto& p : kP)
  {
    for (double x : p)
    {
      PutFloat(b, static_cast<float>(x), big);
    }
    for (float c : { 0.25f, 0.5f, 0.75f, 1.f })
    {
      color ? PutFloat(b, c, big) : void();
    }
  }
  for (const auto& f : kF)
  {
    PutWord(b, 3, big);
    for (int k = 0; k < 3; ++k)
    {
      PutWord(b, static_cast<std::uint32_t>(f[k]), big);
    }
    PutWord(b, 0, big);
  }
  return b;
}
} // namespace

TEST(OffFamily, PlainOffHasNoColours)
{
  const OFFContents c = read_off_contents(Write("plain.off", Octahedron("OFF", "")));
  ExpectOctahedron(c.mesh);
  EXPECT_TRUE(c.colors.empty());
  EXPECT_EQ(c.color_components, 0);
  EXPECT_FALSE(c.binary);
}

TEST(OffFamily, CoffKeepsIntegerColoursScaledToOne)
{
  const OFFContents c = read_off_contents(Write("coff.off", Octahedron("COFF", "255 51 0 102")));
  ExpectOctahedron(c.mesh);
  ASSERT_EQ(c.colors.size(), 6u);
  EXPECT_EQ(c.color_components, 4);
  for (const auto& rgba : c.colors)
  {
    EXPECT_FLOAT_EQ(rgba[0], 1.f);
    EXPECT_FLOAT_EQ(rgba[1], 0.2f);
    EXPECT_FLOAT_EQ(rgba[2], 0.f);
    EXPECT_FLOAT_EQ(rgba[3], 0.4f);
  }
}

TEST(OffFamily, CoffFloatRgbGetsAlphaOne)
{
  const OFFContents c = read_off_contents(Write("coff3.off", Octahedron("COFF", "0.5 0 1")));
  ExpectOctahedron(c.mesh);
  ASSERT_EQ(c.colors.size(), 6u);
  EXPECT_EQ(c.color_components, 3);
  EXPECT_FLOAT_EQ(c.colors[0][0], 0.5f);
  EXPECT_FLOAT_EQ(c.colors[0][2], 1.f);
  EXPECT_FLOAT_EQ(c.colors[0][3], 1.f);
}

TEST(OffFamily, NormalsTextureAndFaceColoursAreSkipped)
{
  ExpectOctahedron(read_off(Write("noff.off", Octahedron("NOFF", "0 0 1"))));
  ExpectOctahedron(read_off(Write("stoff.off", Octahedron("STOFF", "0.5 0.25"))));
  ExpectOctahedron(read_off(Write("facecol.off", Octahedron("OFF", "", " 1 0 0 1"))));
  const OFFContents c =
    read_off_contents(Write("stcnoff.off", Octahedron("STCNOFF", "0 0 1  9 9 9  0.5 0.25")));
  ExpectOctahedron(c.mesh);
  ASSERT_EQ(c.colors.size(), 6u);
  EXPECT_EQ(c.color_components, 3);
  EXPECT_FLOAT_EQ(c.colors[0][0], 9.f / 255);
}

TEST(OffFamily, HomogeneousCoordinatesAreDivided)
{
  // Every coordinate doubled with w = 2: the same octahedron.
  ExpectOctahedron(read_off(Write("4off.off", Octahedron("4OFF", "2", "", 2))));
  const std::string zero = Write("4off0.off", Octahedron("4OFF", "0"));
  EXPECT_NE(What(zero).find("vertex 0 has homogeneous coordinate 0"), std::string::npos)
    << What(zero);
}

TEST(OffFamily, DimensionAfterTheKeyword)
{
  std::string s = Octahedron("nOFF", "");
  s.insert(5, "3\n"); // "nOFF\n3\n6 8 0"
  ExpectOctahedron(read_off(Write("noff3.off", s)));
  // Dimension 2: z = 0.
  const TriangleMesh flat =
    read_off(Write("noff2.off", "nOFF 2\n4 2 0\n0 0\n1 0\n1 1\n0 1\n3 0 1 2\n3 0 2 3\n"));
  ASSERT_EQ(flat.n_vertices(), 4u);
  EXPECT_EQ(flat.points[2], (Vec3{ 1, 1, 0 }));
  const std::string four = Write("noff4.off", "nOFF 4\n1 0 0\n0 0 0 0\n");
  EXPECT_NE(What(four).find("dimension 4; only 2 and 3 are read"), std::string::npos);
}

TEST(OffFamily, CommentsAnywhere)
{
  const std::string s = "# leading comment\n\n  OFF # keyword\n# between\n6 8 0 #counts\n" +
    Octahedron("", "#after a vertex").substr(7);
  ExpectOctahedron(read_off(Write("comments.off", s)));
  // A comment glued to a number, as in CGAL's mesh_with_colors.off ("0 0#red").
  const OFFContents c = read_off_contents(Write("glued.off", Octahedron("COFF", "0.9 0 0#red")));
  ASSERT_EQ(c.colors.size(), 6u);
  EXPECT_FLOAT_EQ(c.colors[5][0], 0.9f);
}

TEST(OffFamily, BinaryBigAndLittleEndian)
{
  const OFFContents big = read_off_contents(Write("bin.off", BinaryOctahedron("OFF", true, false)));
  EXPECT_TRUE(big.binary);
  ExpectOctahedron(big.mesh);
  ExpectOctahedron(read_off(Write("binle.off", BinaryOctahedron("OFF", false, false))));
  const OFFContents color =
    read_off_contents(Write("cbin.off", BinaryOctahedron("COFF", true, true)));
  ExpectOctahedron(color.mesh);
  ASSERT_EQ(color.colors.size(), 6u);
  EXPECT_FLOAT_EQ(color.colors[3][1], 0.5f);
  EXPECT_FLOAT_EQ(color.colors[3][3], 1.f);
}

TEST(OffFamily, BinaryTruncatedOrLying)
{
  const std::string b = BinaryOctahedron("OFF", true, false);
  const std::string cut = Write("bincut.off", b.substr(0, b.size() - 10));
  EXPECT_NE(What(cut).find("truncated OFF file"), std::string::npos) << What(cut);
  std::string lie = b.substr(0, 11);
  PutWord(lie, 999999999, true);
  PutWord(lie, 1, true);
  PutWord(lie, 0, true);
  const std::string path = Write("binlie.off", lie);
  EXPECT_EQ(What(path),
    path + ": truncated OFF file (the header says 999999999 vertices; the file holds at most 0)");
}

TEST(OffFamily, LyingHeaderFailsBeforeAllocating)
{
  // The case: 999,999,999 vertices announced in a 31-byte file.
  const std::string path = Write("lie.off", "OFF\n999999999 1 0\n0 0 0\n1 0 0\n\n");
  EXPECT_EQ(What(path),
    path + ": truncated OFF file (the header says 999999999 vertices; the file holds at most 2)");
  const std::string faces = Write("lief.off", "OFF\n3 99999999 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ(What(faces),
    faces + ": truncated OFF file (the header says 99999999 faces; the file holds at most 1)");
}

TEST(OffFamily, BadCountsAndKeywords)
{
  const std::string neg = Write("neg.off", "OFF\n-3 1 0\n");
  EXPECT_EQ(What(neg), neg + ": bad OFF file (negative vertex count -3)");
  const std::string coff = Write("coff.off", "XOFF\n3 1 0\n");
  EXPECT_EQ(What(coff), coff + ": not an OFF file (header 'XOFF')");
  const std::string twice = Write("cc.off", "CCOFF\n3 1 0\n");
  EXPECT_NE(What(twice).find("not an OFF file"), std::string::npos);
  const std::string missing = Write("nocolor.off", Octahedron("COFF", ""));
  EXPECT_NE(What(missing).find("vertex 0 has 0 numbers after its position"), std::string::npos)
    << What(missing);
  const std::string big =
    Write("bigface.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n999999999999 0 1 2\n");
  EXPECT_NE(What(big).find("truncated OFF file (expected vertex index)"), std::string::npos);
}

TEST(OffFamily, GluedCountAndCountsOnTheKeywordLine)
{
  ExpectOctahedron(read_off(Write("glued6.off", "OFF6" + Octahedron("", "").substr(2))));
  std::string oneLine = Octahedron("OFF", "");
  oneLine[3] = ' ';
  ExpectOctahedron(read_off(Write("oneline.off", oneLine)));
}

TEST(OffFamily, CgalStyleCoff)
{
  // What CGAL's COFF writer gives: "x y z r g b a " with integer colours.
  const std::string path = Write("cactus_like.off",
    "COFF\n4 4 0\n0 0 0 192 192 192 255 \n1 0 0 192 192 192 255 \n0 1 0 192 192 192 255 \n"
    "0 0 1 192 192 192 255 \n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  const OFFContents c = read_off_contents(path);
  EXPECT_EQ(c.mesh.n_faces(), 4u);
  ASSERT_EQ(c.colors.size(), 4u);
  EXPECT_FLOAT_EQ(c.colors[0][0], 192.f / 255);
  EXPECT_FLOAT_EQ(c.colors[0][3], 1.f);
}

TEST(OffFamily, WriteReadRoundTripOfAGeneratedMesh)
{
  const TriangleMesh m = make_icosphere(2);
  const std::string path = ::testing::TempDir() + "kcvt_io_ico.off";
  write_off(m, path);
  const TriangleMesh r = read_off(path);
  EXPECT_EQ(r.points, m.points);
  EXPECT_EQ(r.triangles, m.triangles);
  std::remove(path.c_str());
}

TEST(OffFamily, EveryCgalDemoMeshReads)
{
  // Debian's libcgal-demo meshes: every OFF variant they use (OFF, COFF with integer or float
  // colours, comments before the keyword and after numbers, polygons).
  const std::string tarball = KCVT_CGAL_DATA;
  if (!std::ifstream(tarball))
  {
    GTEST_SKIP() << tarball << " not found";
  }
  const std::string dir = ::testing::TempDir() + "kcvt_cgal_data";
  const std::string command =
    "mkdir -p '" + dir + "' && tar -xzf '" + tarball + "' -C '" + dir + "' data/meshes";
  ASSERT_EQ(std::system(command.c_str()), 0);
  std::size_t files = 0, colored = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir + "/data/meshes"))
  {
    if (entry.path().extension() != ".off")
    {
      continue;
    }
    ++files;
    OFFContents c;
    ASSERT_NO_THROW(c = read_off_contents(entry.path().string())) << entry.path();
    EXPECT_GT(c.mesh.n_faces(), 0u) << entry.path();
    EXPECT_TRUE(c.colors.empty() || c.colors.size() == c.mesh.n_vertices());
    colored += c.colors.empty() ? 0 : 1;
  }
  EXPECT_GT(files, 100u);
  EXPECT_EQ(colored, 4u); // cactus, dino, mesh_with_colors, plane
  std::filesystem::remove_all(dir);
}
