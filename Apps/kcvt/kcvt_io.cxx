// Reading and writing surfaces for the kcvt command.
#include "kcvt_cli.h"

#include "vtkKappaCVTOFFReader.h"
#include "vtkKappaCVTOFFWriter.h"

#include "vtkCellArray.h"
#include "vtkLogger.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkOBJWriter.h"
#include "vtkOutputWindow.h"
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
#include <sys/stat.h>

namespace kcvtcli
{
const char* const kReadExtensions = ".vtp .vtk .ply .stl .obj .off";
const char* const kWriteExtensions = ".vtp .vtk .ply .obj .off .stl";

namespace
{
/// Keeps the last error text and prints warnings as "kcvt: warning: ...".
class CliOutputWindow : public vtkOutputWindow
{
public:
  static CliOutputWindow* New();
  vtkTypeMacro(CliOutputWindow, vtkOutputWindow);
  void DisplayText(const char* text) override { std::cerr << text; }
  // The first error is the cause; the executive's "returned failure for request" only
  // echoes a failure that its algorithm has already explained.
  void DisplayErrorText(const char* text) override
  {
    const std::string message = Clean(text);
    if (message.find("returned failure for request") != std::string::npos)
    {
      this->EchoedFailure = message;
      return;
    }
    if (this->LastError.empty())
    {
      this->LastError = message;
    }
  }
  std::string EchoedFailure;
  void DisplayWarningText(const char* text) override
  {
    std::cerr << "kcvt: warning: " << Clean(text) << "\n";
  }
  void DisplayGenericWarningText(const char* text) override { this->DisplayWarningText(text); }
  void DisplayDebugText(const char*) override {}
  std::string LastError;

private:
  // VTK messages are "ERROR: In file, line N\nclass (0x..): message\n\n": keep the message.
  static std::string Clean(const char* text)
  {
    std::string s = text ? text : "";
    const auto colon = s.find("): ");
    if (colon != std::string::npos)
    {
      s = s.substr(colon + 3);
    }
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back())))
    {
      s.pop_back();
    }
    std::replace(s.begin(), s.end(), '\n', ' ');
    return s;
  }
};
vtkStandardNewMacro(CliOutputWindow);

CliOutputWindow* Window()
{
  static vtkSmartPointer<CliOutputWindow> window = vtkSmartPointer<CliOutputWindow>::New();
  return window;
}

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

template <typename Reader>
vtkSmartPointer<vtkPolyData> RunReader(const std::string& path)
{
  vtkNew<Reader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  const std::string err = TakeVTKError();
  if (!err.empty() || reader->GetErrorCode() != 0)
  {
    throw CliError(path + ": cannot read the file" + (err.empty() ? "" : " (" + err + ")"));
  }
  vtkSmartPointer<vtkPolyData> out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(reader->GetOutput());
  return out;
}
}

void InstallOutputWindow()
{
  // VTK also logs every error to stderr through vtkLogger: kcvt prints its own one line.
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  vtkOutputWindow::SetInstance(Window());
}

std::string TakeVTKError()
{
  std::string e;
  std::swap(e, Window()->LastError);
  if (e.empty())
  {
    // A failure nobody explained: better the echo than nothing.
    std::swap(e, Window()->EchoedFailure);
  }
  Window()->EchoedFailure.clear();
  return e;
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
  vtkSmartPointer<vtkPolyData> surface;
  if (ext == ".vtp")
  {
    surface = RunReader<vtkXMLPolyDataReader>(path);
  }
  else if (ext == ".vtk")
  {
    vtkNew<vtkPolyDataReader> probe;
    probe->SetFileName(path.c_str());
    if (!probe->IsFilePolyData())
    {
      throw CliError(path + ": not a legacy VTK polydata file (extract its surface first)");
    }
    surface = RunReader<vtkPolyDataReader>(path);
  }
  else if (ext == ".ply")
  {
    surface = RunReader<vtkPLYReader>(path);
  }
  else if (ext == ".stl")
  {
    surface = RunReader<vtkSTLReader>(path);
  }
  else if (ext == ".obj")
  {
    surface = RunReader<vtkOBJReader>(path);
  }
  else
  {
    surface = RunReader<vtkKappaCVTOFFReader>(path);
  }

  if (surface->GetNumberOfPoints() == 0)
  {
    throw CliError(path + ": the mesh is empty (no points)");
  }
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
    std::cerr << "kcvt: warning: " << path << ": dropped " << verts << " vertex and " << lines
              << " line cells (only triangles are remeshed)\n";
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
    std::cerr << "kcvt: warning: " << path << ": triangulated " << nonTriangles << " polygons"
              << (surface->GetNumberOfStrips() > 0 ? " and the triangle strips" : "") << "\n";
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
  return surface;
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
