// Reading and writing surfaces for the kcvt command.
#include "kcvt_cli.h"

#include "vtkKappaCVTOFFReader.h"
#include "vtkKappaCVTOFFWriter.h"

#include "vtkCellArray.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkOBJWriter.h"
#include "vtkPLYReader.h"
#include "vtkPLYWriter.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataReader.h"
#include "vtkPolyDataWriter.h"
#include "vtkSTLReader.h"
#include "vtkSTLWriter.h"
#include "vtkTriangleFilter.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <new>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace kcvtcli
{
const char* const kReadExtensions = ".vtp .vtk .ply .stl .obj .off";
const char* const kWriteExtensions = ".vtp .vtk .ply .obj .off .stl";

namespace
{
/// True when \p ext is one of the space-separated extensions of \p list.
bool Listed(const char* list, const std::string& ext)
{
  return !ext.empty() && (" " + std::string(list) + " ").find(" " + ext + " ") != std::string::npos;
}

bool IsRegularFile(const std::string& path)
{
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

/// Sends what is written to stderr's file descriptor (VTK's PLY code writes there with
/// fprintf) to a temporary file while it lives; Take() returns the lines.
class StderrCapture
{
public:
  StderrCapture()
  {
    std::fflush(stderr);
    this->File = std::tmpfile();
    this->Saved = this->File ? ::dup(2) : -1;
    if (this->Saved >= 0)
    {
      ::dup2(::fileno(this->File), 2);
    }
  }
  ~StderrCapture() { this->Take(); }
  std::vector<std::string> Take()
  {
    std::vector<std::string> lines;
    if (this->Saved < 0)
    {
      return lines;
    }
    std::fflush(stderr);
    ::dup2(this->Saved, 2);
    ::close(this->Saved);
    this->Saved = -1;
    std::rewind(this->File);
    char buffer[512];
    while (lines.size() < 20 && std::fgets(buffer, sizeof buffer, this->File))
    {
      std::string line = buffer;
      line.erase(line.find_last_not_of(" \r\n") + 1);
      line.erase(0, std::min(line.size(), line.find_first_not_of(" ")));
      if (!line.empty() && std::find(lines.begin(), lines.end(), line) == lines.end())
      {
        lines.push_back(line);
      }
    }
    std::fclose(this->File);
    return lines;
  }

private:
  std::FILE* File = nullptr;
  int Saved = -1;
};

/// Messages of a reader's warnings that mean the data is wrong, not just unusual.
bool IsReadFailure(const std::string& warning)
{
  for (const char* sign : { "rror reading", "Premature EOF", "mismatch", "nable to", "Cannot" })
  {
    if (warning.find(sign) != std::string::npos)
    {
      return true;
    }
  }
  return false;
}

/// Runs a VTK reader. Its warnings (and what it prints on stderr) are kept while it runs:
/// when it fails, the first error (or else the first warning) is the reason, in one line;
/// when it succeeds they are added to \p warnings (DESIGN §17).
template <typename Reader>
vtkSmartPointer<vtkPolyData> RunReader(const std::string& path, std::vector<std::string>& warnings)
{
  vtkNew<Reader> reader;
  reader->SetFileName(path.c_str());
  CaptureVTKWarnings();
  StderrCapture printed;
  try
  {
    reader->Update();
  }
  catch (const std::bad_alloc&)
  {
    printed.Take();
    TakeVTKWarnings();
    TakeVTKError();
    throw CliError(path + ": cannot read the file (out of memory)");
  }
  std::vector<std::string> said = TakeVTKWarnings();
  for (const std::string& line : printed.Take())
  {
    said.push_back(
      line.compare(0, 8, "Warning:") == 0 ? line.substr(line.find_first_not_of(" ", 8)) : line);
  }
  std::string err = TakeVTKError();
  const auto failure = std::find_if(said.begin(), said.end(), IsReadFailure);
  if (!err.empty() || reader->GetErrorCode() != 0 || failure != said.end())
  {
    if (err.compare(0, path.size() + 2, path + ": ") == 0)
    {
      throw CliError(err); // KappaCVT's own reader names the file and the problem
    }
    if (!said.empty() && (err.empty() || err.find(" failed") != std::string::npos))
    {
      err = failure != said.end() ? *failure : said.front(); // more than the executive's echo
    }
    throw CliError(path + ": cannot read the file" + (err.empty() ? "" : " (" + err + ")"));
  }
  for (const std::string& w : said)
  {
    warnings.push_back(w.compare(0, path.size() + 2, path + ": ") == 0 ? w : path + ": " + w);
  }
  vtkSmartPointer<vtkPolyData> out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(reader->GetOutput());
  return out;
}

/// Every cell's point ids are points of the surface (VTK's readers do not all check).
void CheckPointIds(const std::string& path, vtkPolyData* surface)
{
  const vtkIdType n = surface->GetNumberOfPoints();
  vtkCellArray* arrays[4] = {
    surface->GetVerts(), surface->GetLines(), surface->GetPolys(), surface->GetStrips()
  };
  for (vtkCellArray* cells : arrays)
  {
    const vtkIdType count = cells ? cells->GetNumberOfCells() : 0;
    for (vtkIdType c = 0; c < count; ++c)
    {
      vtkIdType size = 0;
      const vtkIdType* ids = nullptr;
      cells->GetCellAtId(c, size, ids);
      for (vtkIdType k = 0; k < size; ++k)
      {
        if (ids[k] < 0 || ids[k] >= n)
        {
          throw CliError(path + ": cell " + std::to_string(c) + " refers to point " +
            std::to_string(ids[k]) + " of " + std::to_string(n));
        }
      }
    }
  }
}
}

std::string Extension(const std::string& path)
{
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
  {
    return "";
  }
  std::string e = path.substr(dot);
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

vtkSmartPointer<vtkPolyData> ReadSurface(const std::string& path)
{
  const std::string ext = Extension(path);
  if (!Listed(kReadExtensions, ext))
  {
    throw CliError(path + ": unknown extension '" + ext + "' (kcvt reads " + kReadExtensions + ")");
  }
  if (!IsRegularFile(path))
  {
    throw CliError(path + ": no such file");
  }
  CheckDeclaredSizes(path, ext);
  // Warnings are printed once the surface is read: a file that fails gets one line only.
  std::vector<std::string> warnings;
  vtkSmartPointer<vtkPolyData> surface;
  if (ext == ".vtp")
  {
    surface = RunReader<vtkXMLPolyDataReader>(path, warnings);
  }
  else if (ext == ".vtk")
  {
    vtkNew<vtkPolyDataReader> probe;
    probe->SetFileName(path.c_str());
    CaptureVTKWarnings(); // the reader below says the same
    const bool polydata = probe->IsFilePolyData() != 0;
    TakeVTKWarnings();
    TakeVTKError();
    if (!polydata)
    {
      throw CliError(path + ": not a legacy VTK polydata file (extract its surface first)");
    }
    surface = RunReader<vtkPolyDataReader>(path, warnings);
  }
  else if (ext == ".ply")
  {
    surface = RunReader<vtkPLYReader>(path, warnings);
  }
  else if (ext == ".stl")
  {
    surface = RunReader<vtkSTLReader>(path, warnings);
  }
  else if (ext == ".obj")
  {
    surface = RunReader<vtkOBJReader>(path, warnings);
  }
  else
  {
    surface = RunReader<vtkKappaCVTOFFReader>(path, warnings);
  }

  if (surface->GetNumberOfPoints() == 0)
  {
    throw CliError(path + ": the mesh is empty (no points)");
  }
  CheckPointIds(path, surface);
  vtkPoints* points = surface->GetPoints();
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      throw CliError(path + ": point " + std::to_string(i) + " has a NaN or infinite coordinate");
    }
  }
  const vtkIdType verts = surface->GetNumberOfVerts(), lines = surface->GetNumberOfLines();
  if (verts > 0 || lines > 0)
  {
    warnings.push_back(path + ": dropped " + std::to_string(verts) + " vertex and " +
      std::to_string(lines) + " line cells (only triangles are remeshed)");
    surface->SetVerts(nullptr);
    surface->SetLines(nullptr);
  }
  bool needsTriangulation = surface->GetNumberOfStrips() > 0;
  vtkIdType nonTriangles = 0;
  if (vtkCellArray* polys = surface->GetPolys())
  {
    const vtkIdType n = polys->GetNumberOfCells();
    for (vtkIdType c = 0; c < n; ++c)
    {
      nonTriangles += polys->GetCellSize(c) != 3 ? 1 : 0;
    }
  }
  needsTriangulation = needsTriangulation || nonTriangles > 0;
  if (needsTriangulation)
  {
    warnings.push_back(path + ": triangulated " + std::to_string(nonTriangles) + " polygons" +
      (surface->GetNumberOfStrips() > 0 ? " and the triangle strips" : ""));
    vtkNew<vtkTriangleFilter> tri;
    tri->SetInputData(surface);
    tri->PassVertsOff();
    tri->PassLinesOff();
    tri->Update();
    surface = vtkSmartPointer<vtkPolyData>::New();
    surface->ShallowCopy(tri->GetOutput());
  }
  if (surface->GetNumberOfPolys() == 0)
  {
    throw CliError(path + ": the mesh has no triangles");
  }
  for (const std::string& w : warnings)
  {
    std::cerr << "kcvt: warning: " << w << "\n";
  }
  return surface;
}

vtkSmartPointer<vtkPolyData> ReadLines(const std::string& path)
{
  const std::string ext = Extension(path);
  if (ext != ".vtp" && ext != ".vtk")
  {
    throw CliError(
      path + ": feature lines are read from .vtp or .vtk files (line cells), not '" + ext + "'");
  }
  if (!IsRegularFile(path))
  {
    throw CliError(path + ": no such file");
  }
  CheckDeclaredSizes(path, ext);
  std::vector<std::string> warnings;
  vtkSmartPointer<vtkPolyData> lines = ext == ".vtp"
    ? RunReader<vtkXMLPolyDataReader>(path, warnings)
    : RunReader<vtkPolyDataReader>(path, warnings);
  if (lines->GetNumberOfLines() == 0)
  {
    throw CliError(path +
      ": no line cells (feature lines are polylines, such as ParaView's "
      "Feature Edges of the input)");
  }
  CheckPointIds(path, lines);
  return lines;
}

void WriteSurface(vtkPolyData* surface, const std::string& path)
{
  const std::string ext = Extension(path);
  if (!Listed(kWriteExtensions, ext))
  {
    throw CliError(
      path + ": unknown output extension '" + ext + "' (kcvt writes " + kWriteExtensions + ")");
  }
  // Write next to the target and rename: no half-written file on failure. The temporary
  // keeps the extension, since some writers (OBJ) derive companion names from it.
  const auto slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  const std::string tmp = dir + ".kcvt-partial-" + path.substr(dir.size());
  int ok = 0;
  if (ext == ".vtp")
  {
    vtkNew<vtkXMLPolyDataWriter> w;
    w->SetDataModeToBinary(); // appended mode cannot be read back with Debian 12's expat
    w->SetInputData(surface);
    w->SetFileName(tmp.c_str());
    ok = w->Write();
  }
  else if (ext == ".vtk")
  {
    vtkNew<vtkPolyDataWriter> w; // legacy VTK: keeps every array, as .vtp does
    w->SetFileTypeToBinary();
    w->SetInputData(surface);
    w->SetFileName(tmp.c_str());
    ok = w->Write();
  }
  else if (ext == ".ply")
  {
    vtkNew<vtkPLYWriter> w;
    w->SetFileTypeToBinary();
    w->SetInputData(surface);
    w->SetFileName(tmp.c_str());
    ok = w->Write();
  }
  else if (ext == ".obj")
  {
    vtkNew<vtkOBJWriter> w;
    w->SetInputData(surface);
    w->SetFileName(tmp.c_str());
    ok = w->Write();
  }
  else if (ext == ".stl")
  {
    vtkNew<vtkSTLWriter> w;
    w->SetFileTypeToBinary();
    w->SetInputData(surface);
    w->SetFileName(tmp.c_str());
    ok = w->Write();
  }
  else
  {
    vtkNew<vtkKappaCVTOFFWriter> w;
    w->SetInputData(surface);
    w->SetFileName(tmp.c_str());
    ok = w->Write();
  }
  const std::string err = TakeVTKError();
  if (!ok || !err.empty())
  {
    std::remove(tmp.c_str());
    throw CliError(path + ": cannot write the file" + (err.empty() ? "" : " (" + err + ")"));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
  {
    std::remove(tmp.c_str());
    throw CliError(path + ": cannot move the written file into place");
  }
}
}
