// kcvt eval REFERENCE RESULT: the paper's Table 1 metrics of a remesh.
#include "kcvt_cli.h"

#include "kcvt/names.h"
#include "vtkKappaCVTMeshAdapter.h"
#include "vtkRemeshQuality.h"

#include "kcvt/errors.h"
#include "kcvt/repair.h"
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
  FeatureDistance_mean FeatureDistance_max
                       distance from REFERENCE's sharp edges (see --feature-angle),
                       sampled along them, to RESULT / the same diagonal (mean
                       length-weighted; 0 when there is none); FeatureEdges counts them
  BorderDistance_max   largest distance from a border vertex of RESULT to REFERENCE's
                       border / the same diagonal; BorderVerticesOff counts those farther
                       than 1e-6 of it (all of RESULT's when REFERENCE is closed)
  Q_min Q_ave          triangle quality 6/sqrt(3) * inradius / longest edge
  theta_min(_ave)      smallest angle (degrees), overall and averaged over triangles
  Vertices Faces Components BoundaryEdges BoundaryLoops EulerCharacteristic ...
                       topology of RESULT, and with the prefix Reference of REFERENCE

options:
  --json               print one JSON object instead of a table
  --samples-per-face X distance samples per face of the larger mesh (default 10)
  --feature-angle A    an edge of REFERENCE is sharp when its two faces' normals are more
                       than A degrees apart (default 40; 0: no feature distance)
  --repair             measure against REFERENCE repaired as kcvt remesh --repair does
                       (the Repair... counts are printed first)
  --threads N          threads (default 0 = all cores); results do not depend on it
  --weld-tolerance T   merge the points of each file closer than T times its bounding-box
                       diagonal (default 0: equal coordinates, as in an STL soup)
  -h, --help           this help

Files: )";
}

/// The reference repaired by kcvt::repair_mesh (DESIGN §19), with the counts as rows.
vtkSmartPointer<vtkPolyData> Repaired(vtkPolyData* reference,
  const std::string& file,
  std::vector<std::pair<std::string, double>>& rows)
{
  kcvt::TriangleMesh mesh;
  const auto conversion = vtkKappaCVTMeshAdapter::ToTriangleMesh(reference, mesh);
  if (!conversion.Error.empty())
  {
    throw CliError(file + ": " + conversion.Error);
  }
  kcvt::Report report;
  auto out = vtkSmartPointer<vtkPolyData>::New();
  try
  {
    const kcvt::RepairResult r = kcvt::repair_mesh(mesh);
    kcvt::add_to_report(report, r.counts);
    vtkKappaCVTMeshAdapter::ToPolyData(r.mesh, out);
  }
  catch (const kcvt::InvalidInput& e)
  {
    throw CliError(file + ": cannot repair the mesh (" + e.what() + ")");
  }
  rows.insert(rows.end(), report.values.begin(), report.values.end());
  return out;
}

void PrintMetrics(vtkPolyData* reference,
  vtkPolyData* result,
  bool json,
  double samplesPerFace,
  double featureAngle,
  int threads,
  double weldTolerance,
  const std::string& referencePath,
  const std::string& resultPath,
  const std::vector<std::pair<std::string, double>>& prefix)
{
  vtkNew<vtkRemeshQuality> quality;
  quality->SetNumberOfThreads(threads);
  quality->SetInputData(0, result);
  quality->SetInputData(1, reference);
  quality->SetSamplesPerFace(samplesPerFace);
  quality->SetFeatureAngle(featureAngle);
  quality->SetNumberOfThreads(threads);
  quality->SetWeldTolerance(weldTolerance);
  // A repaired reference (prefix holds the repair counts: non-empty exactly then) keeps the
  // points the repair duplicated apart: welding them would undo the repair.
  quality->SetWeldPoints(prefix.empty());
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
  auto rows = prefix;
  for (const auto& row : FieldValues(fd))
  {
    rows.push_back(row);
  }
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
  bool json = false, repair = false;
  double samples = 10, featureAngle = 40, weldTolerance = 0;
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
    else if (o.Is("--feature-angle"))
    {
      featureAngle = o.Number(0, 180);
    }
    else if (o.Is("--threads"))
    {
      threads = o.Integer(0, 1024);
    }
    else if (o.Is("--weld-tolerance"))
    {
      weldTolerance = o.Number(0, 1);
    }
    else if (o.Is("--repair"))
    {
      repair = true;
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

  std::vector<std::pair<std::string, double>> rows;
  if (repair)
  {
    reference = Repaired(reference, files[0], rows);
  }
  PrintMetrics(reference,
    result,
    json,
    samples,
    featureAngle,
    threads,
    weldTolerance,
    files[0],
    files[1],
    rows);
  return 0;
}
}
