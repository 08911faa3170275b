// kcvt eval REFERENCE RESULT: the paper's Table 1 metrics of a remesh.
#include "kcvt_cli.h"

#include "kcvt/names.h"
#include "vtkRemeshQuality.h"

#include "vtkFieldData.h"

#include "vtkNew.h"
#include "vtkPolyData.h"

#include <iostream>

namespace kcvtcli
{
namespace
{
const char* const kEvalHelp = R"(usage: kcvt eval REFERENCE RESULT [options]

Measures RESULT (a remesh) against REFERENCE (the surface it approximates), as the
paper's Table 1 does, and prints one metric per line (or one JSON object).

  errors               faces of RESULT touching a non-manifold edge or vertex
  Homeomorphic         1 if RESULT is manifold, orientable, and has the components,
                       boundary loops and Euler characteristic of REFERENCE
  H_mean H_RMS H_max   distance REFERENCE -> RESULT / diagonal of REFERENCE's bbox
  H_*_WS               the same, RESULT -> REFERENCE
  Q_min Q_ave          triangle quality 6/sqrt(3) * inradius / longest edge
  theta_min(_ave)      smallest angle (degrees), overall and averaged over triangles
  Vertices Faces Components BoundaryEdges BoundaryLoops EulerCharacteristic ...
                       topology of RESULT, and with the prefix Reference of REFERENCE

options:
  --json               print one JSON object instead of a table
  --samples-per-face X distance samples per face of the larger mesh (default 10)
  --threads N          threads (default 0 = all cores); results do not depend on it
  --weld-tolerance T   merge the points of each file closer than T times its bounding-box
                       diagonal (default 0: equal coordinates, as in an STL soup)
  -h, --help           this help

Files: )";
}

void PrintMetrics(vtkPolyData* reference,
  vtkPolyData* result,
  bool json,
  double samplesPerFace,
  int threads,
  double weldTolerance,
  const std::string& referencePath,
  const std::string& resultPath)
{
  vtkNew<vtkRemeshQuality> quality;
  quality->SetInputData(0, result);
  quality->SetInputData(1, reference);
  quality->SetSamplesPerFace(samplesPerFace);
  quality->SetNumberOfThreads(threads);
  quality->SetWeldTolerance(weldTolerance);
  quality->Update();
  const std::string err = TakeVTKError();
  if (!err.empty())
  {
    throw CliError(err);
  }
  vtkFieldData* fd = quality->GetOutput()->GetFieldData();
  if (!referencePath.empty())
  {
    PrintWeldInfo(fd, referencePath, kcvt::names::ReferencePrefix);
  }
  if (!resultPath.empty())
  {
    PrintWeldInfo(fd, resultPath);
  }
  const auto rows = FieldValues(fd);
  if (json)
  {
    PrintJson(rows);
  }
  else
  {
    PrintTable(rows);
  }
}

int RunEval(const std::vector<std::string>& args)
{
  std::vector<std::string> files;
  bool json = false;
  double samples = 10, weldTolerance = 0;
  int threads = 0;
  Options o(args, "eval");
  while (o.Next())
  {
    if (o.Is("-h", "--help"))
    {
      std::cout << kEvalHelp << kReadExtensions << "\n";
      return 0;
    }
    else if (o.Is("--json"))
    {
      json = true;
    }
    else if (o.Is("--samples-per-face"))
    {
      samples = o.Number(1, 1000);
    }
    else if (o.Is("--threads"))
    {
      threads = o.Integer(0, 1024);
    }
    else if (o.Is("--weld-tolerance"))
    {
      weldTolerance = o.Number(0, 1);
    }
    else if (o.IsPositional())
    {
      files.push_back(o.Arg());
    }
    else
    {
      o.Unknown();
    }
  }
  if (files.size() != 2)
  {
    throw UsageError("eval takes two files: REFERENCE RESULT");
  }
  vtkSmartPointer<vtkPolyData> reference = ReadSurface(files[0]);
  vtkSmartPointer<vtkPolyData> result = ReadSurface(files[1]);

  PrintMetrics(reference, result, json, samples, threads, weldTolerance, files[0], files[1]);
  return 0;
}
}
